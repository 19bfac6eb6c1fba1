//! Exports of the current state: the deformed solid as Wavefront OBJ and as binary STL, the
//! boundary curves as OBJ polylines (readable back by [`crate::pde::read_obj`]), and the curves
//! and state as CSV with units and every parameter in a header.
//!
//! ```text
//! OBJ mesh:  v x y z (mm) · vn nx ny nz · f a//a b//b c//c   (1-based, CCW seen from outside)
//! STL:       80-byte header · u32 triangle count · per triangle: normal, 3 vertices (f32 LE),
//!            u16 attribute 0                                   (the binary STL of 3D Systems)
//! solid:     the whole tablet (no cut-away, even when the view shows one), closed, so it encloses
//!            the volume the readout reports (Eq. 14 solid, mirrored for the sphere); u and v get at
//!            least 16 and 48 divisions, so the inscribed polyhedron is within ~1 % of the volume
//! curves:    the four curves χ(u_k, v_j, 1) at u_k = 0, 1/3, 2/3, 1 the solver interpolates
//!            (science.md §5.2 option A): the sphere's upper hemisphere, the cylinder's whole side;
//!            four per patch, bottom to top, for a tablet of several patches (biconvex: 12)
//! batch CSV: '#' header lines (query, the summary of Ph. Eur. 2.9.8), then
//!            `tablet,breaking_force_N,tensile_strength_MPa`, one row per tablet
//! CSV:       '#' header lines (query, parameters with units, outputs with units), then a column
//!            header whose names carry the units, then one row per force sample
//! ```
//!
//! References: Wavefront OBJ specification; 3D Systems StereoLithography Interface Specification
//! (1988); paper.md §3 (curves kept in .OBJ files).

use crate::params::key;
use std::f64::consts::TAU;
use std::fmt::Write as _;

use glam::{DVec3, Vec3};

use crate::contact::{stress, Batch};
use crate::i18n::ENGLISH;
use crate::mesh::TriangleMesh;
use crate::model::{batch_of, Curves, State};
use crate::params::{parse_keep, Params, Value, PARAMS};
use crate::pde::{BoundaryCurve, SolidGrid};
use crate::report::{Out, OUTPUTS};
use crate::shape::TabletShape;
use crate::views::{Hide, NOTHING_HIDDEN};

/// Fewest v divisions of an exported solid: the 48-gon has 99.7 % of the circle's area.
pub const EXPORT_MIN_V_DIVISIONS: usize = 48;
/// Fewest u divisions (along the axis): the profile's chords stay within ~0.5 % of the volume.
pub const EXPORT_MIN_U_DIVISIONS: usize = 16;

/// The grid of an exported solid: the view's resolution, the whole turn, u and v at least
/// [`EXPORT_MIN_U_DIVISIONS`] and [`EXPORT_MIN_V_DIVISIONS`].
pub fn export_grid(params: &Params) -> SolidGrid {
    let res = params.resolution.max(1);
    SolidGrid {
        u_divisions: res.max(EXPORT_MIN_U_DIVISIONS),
        w_divisions: res,
        v_divisions: (2 * res).max(EXPORT_MIN_V_DIVISIONS),
        v_start: 0.0,
        v_end: TAU,
    }
}

/// The closed solid of the whole tablet, for OBJ/STL.
pub fn export_mesh(shape: &TabletShape, params: &Params) -> TriangleMesh {
    shape.mesh(&export_grid(params))
}

/// The mesh as Wavefront OBJ text (positions in mm, vertex normals, triangles).
pub fn mesh_to_obj(mesh: &TriangleMesh) -> String {
    let mut s = String::with_capacity(mesh.positions.len() * 60 + mesh.indices.len() * 8);
    let _ = writeln!(
        s,
        "# Tablet Crushing Lab: deformed tablet, {} triangles, units mm",
        mesh.triangle_count()
    );
    let _ = writeln!(s, "o tablet");
    for p in &mesh.positions {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    for n in &mesh.normals {
        let _ = writeln!(s, "vn {} {} {}", n[0], n[1], n[2]);
    }
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0] + 1, t[1] + 1, t[2] + 1];
        let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
    }
    s
}

/// The mesh as binary STL (mm), facet normals from the winding.
pub fn mesh_to_stl(mesh: &TriangleMesh) -> Vec<u8> {
    let n = mesh.triangle_count();
    let mut out = Vec::with_capacity(84 + 50 * n);
    let mut header = [b' '; 80];
    let title = b"Tablet Crushing Lab: deformed tablet, binary STL, units mm";
    header[..title.len()].copy_from_slice(title);
    out.extend_from_slice(&header);
    out.extend_from_slice(&(n as u32).to_le_bytes());
    let p = |i: u32| Vec3::from(mesh.positions[i as usize]);
    for t in mesh.indices.chunks_exact(3) {
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let normal = (b - a).cross(c - a).normalize_or_zero();
        for v in [normal, a, b, c] {
            for x in v.to_array() {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

/// The four boundary curves each of the shape's patches interpolates, bottom to top, M =
/// `samples` each: 4 curves for one patch, 4 per patch for several (a join's curve appears as the
/// last of one patch and the first of the next).
pub fn boundary_curves(shape: &TabletShape, samples: usize) -> Vec<BoundaryCurve> {
    let m = samples.max(3);
    shape
        .patches
        .iter()
        .flat_map(|patch| {
            (0..4).map(move |k| BoundaryCurve {
                points: (0..m)
                    .map(|j| {
                        let v = TAU * j as f64 / m as f64;
                        let q: DVec3 = patch.point(k as f64 / 3.0, v, 1.0);
                        q
                    })
                    .collect(),
            })
        })
        .collect()
}

/// The boundary curves as OBJ polylines ([`crate::pde::write_obj`]).
pub fn boundary_curves_obj(shape: &TabletShape, samples: usize) -> String {
    crate::pde::write_obj(&boundary_curves(shape, samples))
}

/// How a CSV writes its fields: the separator and the decimal mark. Spreadsheet programs in
/// locales that write a decimal comma (de, es, fr) expect `;` between fields; the file says
/// which it uses in its header (`# format,separator=…,decimal=…`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CsvStyle {
    pub separator: char,
    pub decimal_comma: bool,
}

impl Default for CsvStyle {
    fn default() -> Self {
        CsvStyle {
            separator: ',',
            decimal_comma: false,
        }
    }
}

impl CsvStyle {
    /// The style of a locale that writes a decimal comma: `;` and `,`; else `,` and `.`.
    pub fn for_decimal_comma(decimal_comma: bool) -> CsvStyle {
        if decimal_comma {
            CsvStyle {
                separator: ';',
                decimal_comma: true,
            }
        } else {
            CsvStyle::default()
        }
    }

    /// A text field, quoted when it holds the separator, a quote or a line break.
    fn field(&self, s: &str) -> String {
        if s.contains([self.separator, '"', '\n']) {
            format!("\"{}\"", s.replace('"', "\"\""))
        } else {
            s.to_string()
        }
    }

    /// A number in shortest round-trip form, with the style's decimal mark.
    fn number(&self, v: f64) -> String {
        let text = v.to_string();
        if self.decimal_comma {
            text.replace('.', ",")
        } else {
            text
        }
    }

    /// The `# query` line (the share link's, canonical) and the `# format` line that says this
    /// style's separator and decimal mark: the head of every CSV the page exports.
    /// The query leaves out the pairs of the parameters `hide` hides.
    fn query_and_format(&self, s: &mut String, params: &Params, hide: &Hide) {
        let query = hide.strip_query(&params.to_query());
        self.line(s, &["# query".into(), self.field(&query)]);
        self.format_line(s);
    }

    /// The `# format` line: the separator and the decimal mark.
    fn format_line(&self, s: &mut String) {
        self.line(
            s,
            &[
                "# format".into(),
                self.field(&format!("separator={}", self.separator)),
                self.field(&format!(
                    "decimal={}",
                    if self.decimal_comma { ',' } else { '.' }
                )),
            ],
        );
    }

    /// Fields joined by the separator, as one line.
    fn line(&self, s: &mut String, fields: &[String]) {
        self.line_kept(s, fields, &[]);
    }

    /// A line of the `fields` that `keep` keeps (`false`: a hidden output's column; a field past
    /// its end stays).
    fn line_kept(&self, s: &mut String, fields: &[String], keep: &[bool]) {
        let mut first = true;
        for (i, f) in fields.iter().enumerate() {
            if keep.get(i) != Some(&false) {
                if !first {
                    s.push(self.separator);
                }
                s.push_str(f);
                first = false;
            }
        }
        s.push('\n');
    }
}

/// The curves and the current state as CSV, comma-separated with dot decimals
/// ([`curves_to_csv_styled`]).
pub fn curves_to_csv(
    params: &Params,
    state: &State,
    curves: &Curves,
    unloading: Option<&Curves>,
) -> String {
    curves_to_csv_styled(params, state, curves, unloading, CsvStyle::default())
}

/// The curves and the current state as CSV ([`curves_to_csv_hiding`], nothing hidden).
pub fn curves_to_csv_styled(
    params: &Params,
    state: &State,
    curves: &Curves,
    unloading: Option<&Curves>,
    style: CsvStyle,
) -> String {
    curves_to_csv_hiding(params, state, curves, unloading, style, &NOTHING_HIDDEN)
}

/// The curves and the current state as CSV.
///
/// Header lines start with `#`: the share-link query (canonical, dot decimals), the format
/// (separator and decimal mark), every parameter of the table (`# param,key,value,unit,label`),
/// the state (`# output,key,value,unit`), then one column header
/// (`force_N,displacement_mm,…`) and a row per force sample of the loading curves. With
/// `unloading` (the hysteresis branch) its columns follow, empty above its F_max. What `hide`
/// hides (the link's `hide=`) is left out: its parameters' pairs of the query and their rows,
/// its outputs' rows and curve columns; a warning that could say a hidden value says `?`.
pub fn curves_to_csv_hiding(
    params: &Params,
    state: &State,
    curves: &Curves,
    unloading: Option<&Curves>,
    style: CsvStyle,
    hide: &Hide,
) -> String {
    let st = style;
    let text = |t: &str| st.field(t);
    let mut s = String::new();
    let _ = writeln!(s, "# Tablet Crushing Lab export");
    st.query_and_format(&mut s, params, hide);
    st.line(
        &mut s,
        &["# param", "key", "value", "unit", "label"].map(String::from),
    );
    for spec in PARAMS.iter().filter(|p| !hide.param(p.key)) {
        let value = match spec.get(params) {
            Value::Number(v) => st.number(v),
            _ => text(&spec.text(params)),
        };
        st.line(
            &mut s,
            &[
                "# param".into(),
                spec.key.into(),
                value,
                text(spec.unit),
                text(spec.label),
            ],
        );
    }
    st.line(
        &mut s,
        &["# output", "key", "value", "unit"].map(String::from),
    );
    for o in OUTPUTS.iter().filter(|o| o.csv && !hide.output(o.key())) {
        let value = match (o.value)(state) {
            Out::Number(v) => st.number(v),
            Out::Text { id, .. } => text(id),
            Out::Flag { value, .. } => value.to_string(),
            Out::Missing => String::new(),
        };
        st.line(
            &mut s,
            &[
                "# output".into(),
                o.name.into(),
                value,
                o.unit.ascii().into(),
            ],
        );
    }
    for w in &state.warnings {
        let (message, _) = hide.said(w);
        st.line(&mut s, &["# warning".into(), w.id().into(), text(&message)]);
    }
    field_on_loaded_diameter(&mut s, st, params, state, hide);
    // The columns are the curve tables' own ([`Curves::columns`]): the loading branch's, then the
    // unloading branch's that it fills, named `unloading_…`. A hidden output's columns are
    // left out (the force, every curve's x, stays).
    let loading = curves.columns();
    let branch: Vec<(&str, &[f64])> = unloading.map_or_else(Vec::new, |u| {
        u.columns()
            .into_iter()
            .skip(1)
            .filter(|(_, v)| !v.is_empty())
            .collect()
    });
    let mut columns: Vec<String> = loading.iter().map(|(name, _)| csv_column(name)).collect();
    columns.extend(branch.iter().map(|(name, _)| format!("unloading_{name}")));
    let keep: Vec<bool> = loading
        .iter()
        .chain(&branch)
        .map(|(name, _)| hide.shows_column(name))
        .collect();
    st.line_kept(&mut s, &columns, &keep);
    let at = |v: &[f64], i: usize| v.get(i).map_or(String::new(), |&x| st.number(x));
    for (i, f) in curves.force_n.iter().enumerate() {
        let mut row: Vec<String> = loading.iter().map(|(_, v)| at(v, i)).collect();
        // The unloading branch is sampled at the same forces below its F_max.
        let j = unloading.and_then(|u| u.force_n.iter().position(|&g| g == *f));
        row.extend(
            branch
                .iter()
                .map(|(_, v)| j.map_or(String::new(), |j| at(v, j))),
        );
        st.line_kept(&mut s, &row, &keep);
    }
    if let Some(u) = unloading {
        // Forces of the branch that are no loading sample (its F_max, usually) get rows of
        // their own, so the loop's top is in the file.
        for (j, g) in u.force_n.iter().enumerate() {
            if !curves.force_n.contains(g) {
                let mut row = vec![st.number(*g)];
                row.extend(std::iter::repeat_n(String::new(), loading.len() - 1));
                row.extend(branch.iter().map(|(_, v)| at(v, j)));
                st.line_kept(&mut s, &row, &keep);
            }
        }
    }
    s
}

/// The stress map's field on the loaded diameter (issue 34), where the state has Hondros' disc
/// and does not hide it: `# field,y_over_R,sigma_x_MPa,sigma_y_MPa` and a line per tenth of the
/// radius from the centre to the contact, scaled by the state's centre tension.
fn field_on_loaded_diameter(
    s: &mut String,
    st: CsvStyle,
    params: &Params,
    state: &State,
    hide: &Hide,
) {
    let Some(centre_mpa) = state.stress.centre_tension_mpa else {
        return;
    };
    if hide.output("centre_tension_mpa") {
        return;
    }
    let arcs = stress::Arcs::from_half_width(state.contact_radius_mm, params.radius_mm);
    let p_mpa = centre_mpa / arcs.stress(0.0, 0.0).sigma_x;
    let header = ["# field", "y_over_R", "sigma_x_MPa", "sigma_y_MPa"];
    st.line(s, &header.map(String::from));
    for i in 0..=10 {
        let y = f64::from(i) / 10.0;
        let f = arcs.stress(0.0, y);
        let values = [y, f.sigma_x * p_mpa, f.sigma_y * p_mpa].map(|v| st.number(v));
        st.line(s, &[["# field".to_string()].as_slice(), &values].concat());
    }
}

/// A curve column's CSV name: its key, the force's unit in its SI case (`force_N`, as every
/// file this lab wrote since the first).
fn csv_column(name: &str) -> String {
    match name {
        "force_n" => "force_N".to_string(),
        other => other.to_string(),
    }
}

/// The batch of the breaking-force test as CSV, comma-separated with dot decimals
/// ([`batch_to_csv_styled`]).
pub fn batch_to_csv(params: &Params, batch: &Batch) -> String {
    batch_to_csv_styled(params, batch, CsvStyle::default())
}

/// A kept batch (the text of `keep=`, issue 23) as CSV, as [`batch_to_csv_styled`]; `None` when
/// the text holds no batch; what `hide` hides left out ([`batch_to_csv_hiding`]).
pub fn kept_batch_to_csv(text: &str, style: CsvStyle, hide: &Hide) -> Option<String> {
    let params = parse_keep(text).ok()?;
    let batch = batch_of(&params)?;
    // A kept batch is recomputed from its link, which holds no batch number.
    Some(batch_to_csv_hiding(&params, &batch, style, hide, ""))
}

/// The batch of the breaking-force test as CSV: the share-link query, the format, the material and the
/// summary (mean, minimum, maximum, SD and RSD of the breaking force, tensile strength mean and
/// SD), the specification and its verdict as `#` lines, then a row per tablet.
pub fn batch_to_csv_styled(params: &Params, batch: &Batch, style: CsvStyle) -> String {
    batch_to_csv_hiding(params, batch, style, &NOTHING_HIDDEN, "")
}

/// [`batch_to_csv_styled`] without what `hide` hides: its parameters' query pairs; with the
/// breaking force (or the tensile strength) hidden, its summary lines and its column. `lot`:
/// the batch number (`# lot`, none where empty).
pub fn batch_to_csv_hiding(
    params: &Params,
    batch: &Batch,
    style: CsvStyle,
    hide: &Hide,
    lot: &str,
) -> String {
    // Each quantity of the batch under the output it is a value of: hidden with it.
    const FORCE: &str = "breaking_force_n";
    const STRENGTH: &str = "tensile_stress_mpa";
    let st = style;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Tablet Crushing Lab batch export (breaking-force test)"
    );
    st.query_and_format(&mut s, params, hide);
    if !lot.is_empty() {
        st.line(&mut s, &["# lot".into(), st.field(lot)]);
    }
    // Which material the batch is (two batches kept side by side are told apart by it).
    let mut material = crate::views::applies::material(params, &ENGLISH);
    hide.mask_material(&mut material);
    let material = material.render();
    st.line(&mut s, &["# material".into(), st.field(&material)]);
    // Which tablets: the shape and its size, and the seed of the strengths (issue 31: the
    // file says what it is of without its query).
    let mut tablet = vec!["# tablet".into(), params.shape.id().to_string()];
    for (key, label, value) in [
        (key::R, "D (mm)", 2.0 * params.radius_mm),
        (key::H, "t (mm)", params.height_mm),
        (key::BAND, "W (mm)", params.band_mm),
        (key::L, "L (mm)", params.length_mm),
    ] {
        let applies = crate::params::spec(key).is_some_and(|s| s.shapes.contains(&params.shape));
        if applies && !hide.param(key) {
            tablet.extend([label.to_string(), st.number(value)]);
        }
    }
    st.line(&mut s, &tablet);
    let orientation = crate::contact::Orientation::recorded(params.shape);
    st.line(&mut s, &["# orientation".into(), orientation.into()]);
    if !hide.param(key::SEED) {
        st.line(&mut s, &["# seed".into(), params.seed.to_string()]);
    }
    st.line(
        &mut s,
        &["# tablets".into(), batch.forces_n.len().to_string()],
    );
    // The specification (issue 33): its values where set, and the verdict by its rule (every
    // tablet within the limits), unless the link hides it.
    let spec = params.specification();
    let verdict = batch
        .verdict(&spec)
        .filter(|_| !hide.output("batch_within"));
    // The Weibull plot's fit of the shown strengths (issue 33 §7).
    let fit = crate::contact::WeibullFit::of(&batch.tensile_mpa).filter(|_| !hide.output(STRENGTH));
    for (output, key, value, unit) in [
        (
            "batch_mean_n",
            "mean_breaking_force",
            Some(batch.mean_n),
            "N",
        ),
        (FORCE, "min_breaking_force", Some(batch.min_n), "N"),
        (FORCE, "max_breaking_force", Some(batch.max_n), "N"),
        (
            STRENGTH,
            "tensile_strength_mean",
            Some(batch.tensile_mean_mpa),
            "MPa",
        ),
        (
            STRENGTH,
            "tensile_strength_sd",
            Some(batch.tensile_sd_mpa),
            "MPa",
        ),
        // The force's SD and RSD hide with the forces too (hide.rs DERIVED).
        ("batch_sd_n", "sd_breaking_force", Some(batch.sd_n), "N"),
        (
            "batch_rsd_pct",
            "rsd_breaking_force",
            Some(batch.rsd_pct),
            "%",
        ),
        // A hidden parameter takes its estimate along.
        (
            key::M,
            "weibull_modulus_fit",
            fit.as_ref().map(|f| f.modulus),
            "",
        ),
        (
            key::TS,
            "weibull_scale_fit",
            fit.as_ref().map(|f| f.scale_mpa),
            "MPa",
        ),
        (key::NOM, "nominal_breaking_force", spec.nominal_n, "N"),
        (key::LO, "lower_limit", spec.lower_n, "N"),
        (key::HI, "upper_limit", spec.upper_n, "N"),
        (
            "batch_within",
            "tablets_within_limits",
            verdict.map(|v| v.within as f64),
            "",
        ),
    ] {
        let Some(value) = value.filter(|_| !hide.output(output) && !hide.param(output)) else {
            continue;
        };
        st.line(
            &mut s,
            &[
                "# summary".into(),
                key.into(),
                st.number(value),
                unit.into(),
            ],
        );
    }
    if let Some(v) = verdict {
        let meets = crate::report::VERDICT_LABELS[usize::from(v.meets())];
        st.line(&mut s, &["# verdict".into(), meets.into()]);
    }
    // The rows' columns: the tablet, its breaking force, its tensile strength, and against a
    // specification its standing (below, within, above).
    let keep = [
        true,
        !hide.output(FORCE),
        !hide.output(STRENGTH),
        verdict.is_some(),
    ];
    st.line_kept(
        &mut s,
        &[
            "tablet",
            "breaking_force_N",
            "tensile_strength_MPa",
            "standing",
        ]
        .map(String::from),
        &keep,
    );
    let standings = batch.standings(&spec);
    for (i, (f, t)) in batch.forces_n.iter().zip(&batch.tensile_mpa).enumerate() {
        st.line_kept(
            &mut s,
            &[
                (i + 1).to_string(),
                st.number(*f),
                st.number(*t),
                standings[i].id().to_string(),
            ],
            &keep,
        );
    }
    s
}

/// A shape from a file as CSV (issue 31: its own, not the last tablet's): the file, its curves
/// and patches, and the outputs of its solid (`state`: height, volume, cells, triangles,
/// coefficients); no curves, as no contact law covers it, and no query, as no link holds a file.
pub fn imported_to_csv(
    file: &str,
    curves: usize,
    patches: usize,
    state: &State,
    style: CsvStyle,
) -> String {
    use crate::report::Section;
    use crate::views::state::IMPORTED_READOUTS;
    let st = style;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Tablet Crushing Lab export (a shape from a file, no contact law)"
    );
    st.line(&mut s, &["# file".into(), st.field(file)]);
    let counts = [("# curves", curves), ("patches", patches)];
    st.line(
        &mut s,
        &counts.map(|(k, n)| [k.to_string(), n.to_string()]).concat(),
    );
    st.format_line(&mut s);
    st.line(
        &mut s,
        &["# output", "key", "value", "unit"].map(String::from),
    );
    for o in OUTPUTS
        .iter()
        .filter(|o| o.section == Section::Coefficients || IMPORTED_READOUTS.contains(&o.name))
    {
        if let Out::Number(v) = (o.value)(state) {
            st.line(
                &mut s,
                &[
                    "# output".into(),
                    o.name.into(),
                    st.number(v),
                    o.unit.ascii().into(),
                ],
            );
        }
    }
    s
}

/// A file name stem for the exports of `kind` (`batch`, or anything else: the state's), named
/// after what makes it and without what the link hides: the state's by its material (or
/// `custom`) and force (`tablet-mcc-typical-F12N`); a batch's by its size, shape, dimensions,
/// material and seed (`tablet-batch10-cylinder-D10mm-t3mm-mcc-typical-seed7`).
pub fn file_stem(params: &Params, hide: &Hide, kind: &str) -> String {
    let p = params;
    // (key, prefix, value, suffix): a number is left out where its key is hidden.
    fn name(s: &str) -> (Option<&'static str>, &str, Option<f64>, &'static str) {
        (None, s, None, "")
    }
    let material = p
        .preset
        .filter(|_| !hide.param(key::PRESET))
        .unwrap_or("custom");
    let parts = if kind == "batch" {
        [
            (Some(key::BATCH), "batch", Some(p.batch as f64), ""),
            name(p.shape.id()),
            (Some(key::R), "D", Some(2.0 * p.radius_mm), "mm"),
            (
                Some(key::H),
                "t",
                Some(p.height_mm).filter(|_| p.shape.stands_on_edge()),
                "mm",
            ),
            name(material),
            (Some(key::SEED), "seed", Some(p.seed as f64), ""),
        ]
    } else {
        let unload = Some(p.unload_from_n).filter(|u| *u > 0.0);
        [
            name(material),
            (Some(key::F), "F", Some(p.force_n), "N"),
            (Some(key::UNLOAD), "unloading-from-", unload, "N"),
            name(""),
            name(""),
            name(""),
        ]
    };
    let mut out = String::from("tablet");
    for (key, prefix, value, suffix) in parts {
        let number = match (key, value) {
            (Some(k), Some(v)) if !hide.param(k) => crate::text::typed_number(v),
            (Some(_), _) => continue,
            (None, _) if prefix.is_empty() => continue,
            (None, _) => String::new(),
        };
        for s in ["-", prefix, &number, suffix] {
            out.push_str(s);
        }
    }
    out.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}
