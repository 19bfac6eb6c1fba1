//! A render-agnostic triangle mesh of the PDE solid, and its enclosed volume.
//!
//! ```text
//! boundary of the parameter box [0,1]_u × [v_0,v_1] × [0,1]_w under χ(u, v, w) (Eq. 14):
//!   w = 1            outer surface (Eq. 9)
//!   u = 0, u = 1     end faces: discs (sectors for a cut-away) through w
//!   v = v_0, v = v_1 cut planes, only for a cut-away: the u × w cell faces (paper Fig. 5)
//!   w = 0            the spine: degenerate, left out
//! each face is wound with its parameter-space outward normal; the image is outward when
//! det ∂χ/∂(u,v,w) > 0, so the whole mesh is flipped once if its signed volume is negative
//! mirror_z: z' = 2 A_0z(0) − z (the hemisphere's equator), winding reversed, u = 0 faces omitted;
//!   closed only when the u = 0 curve lies in that plane (true for the sphere's equator circle)
//! enclosed volume (divergence theorem): V = Σ_t p_0·(p_1 × p_2) / 6
//! broken (diametral test): the solid split on the plane y = 0, which holds the spine (z) and
//!   the load axis (x, where v = 0 and v = π): the halves v ∈ [0, π] (y ≥ 0) and v ∈ [π, 2π]
//!   (y ≤ 0), each a cut-away with its two cut faces, which together are the section
//! several patches (crate::pde::PatchChain): their u ranges stacked, patch p's u ∈ [0, 1] at rows
//!   p·n_u … (p + 1)·n_u; a join is one row of shared vertices; the end faces are the first
//!   patch's u = 0 and the last's u = 1
//! ```
//!
//! Triangles with two vertices closer than 1e-6 of the bounding-box diagonal (the spine at w = 0,
//! a pole with ρ(1) = 0) are dropped, so every triangle has a proper normal. Vertices are shared
//! within one face (across the patches' joins too) and not across faces, so normals stay sharp at
//! the rims. The scalar is w.
//!
//! References: paper.md Eq. (14), Fig. 5; science.md §5.5.

use crate::pde::{PdeSolution, SolidGrid};
use glam::{DVec3, Vec3};
use std::f64::consts::{PI, TAU};

/// Positions (mm), unit normals, a per-vertex scalar in [0, 1] (here w), the cell-edge
/// coordinates and CCW triangles.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub scalars: Vec<f32>,
    /// Per vertex, the parity (0 or 1) of its node index along its face's two grid directions.
    /// Linearly interpolated over a triangle, a component equal to 0 or 1 lies on a cell edge,
    /// so a renderer draws the grid lines of Fig. 5/6 from it without line geometry; the
    /// quad diagonals stay unmarked. A wrapping direction with an odd node count cannot be
    /// two-coloured: it gets 0.5 throughout (no lines across it). Empty if not made by
    /// [`solid_mesh`].
    pub cell_parity: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
}

/// Relative degeneracy tolerance (of the bounding-box diagonal); above f32 resolution.
const REL_TOL: f64 = 1e-6;

impl TriangleMesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// All positions, normals and scalars finite, arrays consistent, indices in range.
    pub fn check_finite(&self) -> bool {
        let n = self.positions.len();
        self.normals.len() == n
            && self.scalars.len() == n
            && self.indices.len().is_multiple_of(3)
            && self.positions.iter().flatten().all(|x| x.is_finite())
            && self.normals.iter().flatten().all(|x| x.is_finite())
            && self.scalars.iter().all(|x| x.is_finite())
            && self.indices.iter().all(|&i| (i as usize) < n)
    }

    /// (min, max) corners; zeros for an empty mesh.
    pub fn bounding_box(&self) -> ([f32; 3], [f32; 3]) {
        if self.positions.is_empty() {
            return ([0.0; 3], [0.0; 3]);
        }
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in &self.positions {
            for a in 0..3 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        (lo, hi)
    }

    /// The same mesh moved by `offset_mm`.
    pub fn translated(mut self, offset_mm: [f32; 3]) -> Self {
        for p in &mut self.positions {
            for a in 0..3 {
                p[a] += offset_mm[a];
            }
        }
        self
    }

    /// Adds `other`'s vertices and triangles (its indices moved past ours): two bodies, one mesh.
    pub fn append(&mut self, other: &TriangleMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.normals.extend_from_slice(&other.normals);
        self.scalars.extend_from_slice(&other.scalars);
        self.cell_parity.extend_from_slice(&other.cell_parity);
        self.indices.extend(other.indices.iter().map(|&i| base + i));
    }

    /// Signed enclosed volume by the divergence theorem (mm³); positive for outward winding.
    pub fn enclosed_volume_mm3(&self) -> f64 {
        let p = |i: u32| Vec3::from(self.positions[i as usize]).as_dvec3();
        self.indices
            .chunks_exact(3)
            .filter(|t| t.iter().all(|&i| (i as usize) < self.positions.len()))
            .map(|t| p(t[0]).dot(p(t[1]).cross(p(t[2]))) / 6.0)
            .sum()
    }
}

/// One face of the parameter box, as a grid of f64 nodes before triangulation.
struct Patch {
    nodes: Vec<(DVec3, f64)>,
    /// Node counts along the two grid directions (a, b); node (i, k) is at i·nb + k.
    na: usize,
    nb: usize,
    /// Whether the b direction wraps (a full turn in v): column nb−1 joins column 0.
    wrap_b: bool,
    /// Parameter-space orientation: triangles wound a × b (true) or b × a (false).
    forward: bool,
}

fn grid_patch(
    na: usize,
    nb: usize,
    wrap_b: bool,
    forward: bool,
    f: impl Fn(usize, usize) -> (DVec3, f64),
) -> Patch {
    let mut nodes = Vec::with_capacity(na * nb);
    for i in 0..na {
        for k in 0..nb {
            nodes.push(f(i, k));
        }
    }
    Patch {
        nodes,
        na,
        nb,
        wrap_b,
        forward,
    }
}

/// The faces of the solid of `chain` (patches joined end to start, [`crate::pde::PatchChain`]) on
/// `grid` (sanitized first) as node grids: outer surface, end faces and, for a cut-away v range,
/// the two cut planes; with `mirror_z` the solid reflected in z = A_0z(0) is added and the u = 0
/// faces are left out, so the mirrored solid is closed. Each patch gets `grid`'s u divisions; the
/// patches' rows are stacked along u, and a join's row is the earlier patch's last row, used once
/// (the later patch's first row is the same curve, [`crate::pde::PatchChain`] checks it), so the
/// outer surface and the cut planes share their vertices across the joins. The joins' inner
/// faces (u = 1 of one patch against u = 0 of the next) are inside the solid and not drawn.
fn patches(chain: &[PdeSolution], grid: &SolidGrid, mirror_z: bool) -> Vec<Patch> {
    let g = grid.sanitized();
    let full = g.is_full_turn();
    let (nu, nw, nv) = (g.u_divisions, g.w_divisions, g.v_divisions);
    // With a full turn the last v column is column 0 (shared vertices, no seam).
    let v_nodes = if full { nv } else { nv + 1 };
    // χ at the nodes from one evaluation of its u and v factors per grid line (not per node).
    let us: Vec<f64> = (0..=nu).map(|i| g.node(i, 0, 0).0).collect();
    let vs: Vec<f64> = (0..=nv).map(|k| g.node(0, 0, k).1).collect();
    let points: Vec<_> = chain.iter().map(|s| s.point_grid(&us, &vs)).collect();
    let rows = nu * chain.len().max(1);
    // Row r of the chain: patch p's row i, r = p·nu + i; a join row (r = p·nu, 0 < p) is patch
    // p − 1's last row.
    let at = |r: usize, j: usize, k: usize| {
        let p = if r == 0 { 0 } else { (r - 1) / nu };
        let w = g.node(0, j, k).2;
        (points[p].point(r - p * nu, k, w), w)
    };

    let mut patches = Vec::new();
    if chain.is_empty() {
        return patches;
    }
    // w = 1, outer normal +w = ∂u × ∂v: grid (a = u, b = v), forward.
    patches.push(grid_patch(rows + 1, v_nodes, full, true, |r, k| {
        at(r, nw, k)
    }));
    // u = 1, outward +u = ∂v × ∂w: grid (a = w, b = v) wound b × a.
    patches.push(grid_patch(nw + 1, v_nodes, full, false, |j, k| {
        at(rows, j, k)
    }));
    if !mirror_z {
        // u = 0, outward −u: the opposite winding.
        patches.push(grid_patch(nw + 1, v_nodes, full, true, |j, k| at(0, j, k)));
    }
    if !full {
        // v = v_1, outward +v = ∂w × ∂u: grid (a = u, b = w) wound b × a; v = v_0 opposite.
        patches.push(grid_patch(rows + 1, nw + 1, false, false, |r, j| {
            at(r, j, nv)
        }));
        patches.push(grid_patch(rows + 1, nw + 1, false, true, |r, j| {
            at(r, j, 0)
        }));
    }
    if mirror_z {
        let z0 = chain[0].spine(0.0).z;
        let mirrored: Vec<Patch> = patches
            .iter()
            .map(|p| Patch {
                nodes: p
                    .nodes
                    .iter()
                    .map(|&(q, s)| (DVec3::new(q.x, q.y, 2.0 * z0 - q.z), s))
                    .collect(),
                na: p.na,
                nb: p.nb,
                wrap_b: p.wrap_b,
                forward: !p.forward,
            })
            .collect();
        patches.extend(mirrored);
    }
    patches
}

/// The two halves of the solid on `grid`, split on the loaded diametral plane y = 0 (the plane
/// of the spine and the load axis x): v ∈ [0, π] (y ≥ 0) and v ∈ [π, 2π] (y ≤ 0), each intersected
/// with the grid's own v range (a cut-away stays cut away). Each half is closed, with the cut
/// faces of a cut-away (Fig. 5): the two u × w faces at v = 0 and v = π make up the section. The
/// halves keep the grid's cell size in v. A half outside the grid's v range is empty.
pub fn split_halves(chain: &[PdeSolution], grid: &SolidGrid, mirror_z: bool) -> [TriangleMesh; 2] {
    let g = grid.sanitized();
    let span = g.v_end - g.v_start;
    [(0.0, PI), (PI, TAU)].map(|(a, b)| {
        let (v_start, v_end) = (a.max(g.v_start), b.min(g.v_end));
        if v_end - v_start < 1e-9 {
            return TriangleMesh::default();
        }
        let v_divisions = ((g.v_divisions as f64 * (v_end - v_start) / span).round() as usize)
            .max(crate::pde::solid::MIN_V_DIVISIONS);
        let half = SolidGrid {
            v_start,
            v_end,
            v_divisions,
            ..g.clone()
        };
        chain_mesh(chain, &half, mirror_z)
    })
}

/// The broken tablet of a diametral test: both [`split_halves`], each moved `gap_mm / 2` away
/// from the split plane (along ±y), in one mesh (the renderer draws it as one object).
pub fn broken_mesh(
    chain: &[PdeSolution],
    grid: &SolidGrid,
    mirror_z: bool,
    gap_mm: f64,
) -> TriangleMesh {
    let [upper, lower] = split_halves(chain, grid, mirror_z);
    let shift = (0.5 * gap_mm.max(0.0)) as f32;
    let mut mesh = upper.translated([0.0, shift, 0.0]);
    mesh.append(&lower.translated([0.0, -shift, 0.0]));
    mesh
}

/// The mesh of the solid χ(u, v, w) on `grid` (sanitized first): outer surface, end faces and,
/// for a cut-away v range, the two cut planes; with `mirror_z` the solid reflected in
/// z = A_0z(0) is added and the u = 0 faces are left out, so the mirrored solid is closed.
pub fn solid_mesh(solution: &PdeSolution, grid: &SolidGrid, mirror_z: bool) -> TriangleMesh {
    chain_mesh(std::slice::from_ref(solution), grid, mirror_z)
}

/// The mesh of the solid of several patches joined end to start ([`crate::pde::PatchChain`]), as
/// [`solid_mesh`] for one: closed across the joins, whose curves' vertices both patches share.
pub fn chain_mesh(chain: &[PdeSolution], grid: &SolidGrid, mirror_z: bool) -> TriangleMesh {
    let patches = patches(chain, grid, mirror_z);

    // Degeneracy tolerance from the bounding box of all nodes.
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for p in &patches {
        for (q, _) in &p.nodes {
            lo = lo.min(*q);
            hi = hi.max(*q);
        }
    }
    let diag = if lo.is_finite() && hi.is_finite() {
        lo.distance(hi)
    } else {
        0.0
    };
    let tol = REL_TOL * diag;

    let mut mesh = TriangleMesh::default();
    let mut tri: Vec<[u32; 3]> = Vec::new();
    for p in &patches {
        let base = mesh.positions.len() as u32;
        let two_colourable_b = !p.wrap_b || p.nb % 2 == 0;
        for (n, (q, s)) in p.nodes.iter().enumerate() {
            let q = if q.is_finite() { *q } else { DVec3::ZERO };
            mesh.positions.push(q.as_vec3().to_array());
            mesh.scalars.push(s.clamp(0.0, 1.0) as f32);
            let (i, k) = (n / p.nb, n % p.nb);
            let b = if two_colourable_b {
                (k % 2) as f32
            } else {
                0.5
            };
            mesh.cell_parity.push([(i % 2) as f32, b]);
        }
        let b_cells = if p.wrap_b { p.nb } else { p.nb - 1 };
        let id = |i: usize, k: usize| i * p.nb + (k % p.nb);
        for i in 0..p.na - 1 {
            for k in 0..b_cells {
                let quad = [id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k + 1)];
                for t in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                    let t = if p.forward { t } else { [t[0], t[2], t[1]] };
                    let [a, b, c] = t.map(|n| p.nodes[n].0);
                    if a.distance(b) <= tol || b.distance(c) <= tol || a.distance(c) <= tol {
                        continue;
                    }
                    tri.push(t.map(|n| base + n as u32));
                }
            }
        }
    }
    mesh.indices = tri.iter().flatten().copied().collect();
    if mesh.enclosed_volume_mm3() < 0.0 {
        for t in mesh.indices.chunks_exact_mut(3) {
            t.swap(1, 2);
        }
    }
    // Area-weighted vertex normals from the (now outward) winding.
    let mut acc = vec![DVec3::ZERO; mesh.positions.len()];
    for t in mesh.indices.chunks_exact(3) {
        let p = |i: u32| Vec3::from(mesh.positions[i as usize]).as_dvec3();
        let n = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
        for &i in t {
            acc[i as usize] += n;
        }
    }
    mesh.normals = acc
        .iter()
        .map(|n| {
            let u = n.normalize_or_zero();
            if u == DVec3::ZERO {
                [0.0, 0.0, 1.0]
            } else {
                u.as_vec3().to_array()
            }
        })
        .collect();
    mesh
}
