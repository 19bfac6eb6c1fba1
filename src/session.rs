//! The page's state machine, natively tested: the current params and their state, the notices of
//! the last change, the theory curves and the unloading branch (cached by key), and the mesh to
//! draw. `src/web/` only converts between JS and these calls and hands the mesh to the renderer.
//!
//! Every change goes through [`Session::update`] or [`Session::set_query`], which parse with
//! [`params`]: a change the laws refuse keeps the last good state and says so in a notice; a
//! camera-only change recomputes nothing.

use crate::contact::Shape;
use crate::export;
use crate::i18n::Catalogue;
use crate::import::{self, Imported, Outcome};
use crate::mesh::TriangleMesh;
use crate::model::{self, Curves, ModelError, State};
use crate::params::{self, Notice, Params};
use crate::pde::SolidGrid;
use crate::shape::TabletShape;
use crate::text::{Arg, NoticeCode};
use crate::views::state::IMPORTED_CHOICE_KEY;
use crate::views::{Hide, StateView};

/// Where the tablet sits in the scene and how big the frame around it is (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    pub center_z_mm: f64,
    pub half_height_mm: f64,
    /// Size of the undeformed tablet: the camera distance and the platens' size.
    pub radius_mm: f64,
    /// Loaded across a diameter (the diametral test): the tablet stands on its edge, its load
    /// axis x vertical; `half_height_mm` is then half its extent along x.
    pub diametral: bool,
}

/// How far apart the halves of a broken tablet are drawn, per diameter: enough to see the cut
/// faces and the gap between them from the default view.
pub const BROKEN_GAP_PER_DIAMETER: f64 = 0.2;

pub struct Session {
    params: Params,
    notices: Vec<Notice>,
    state: State,
    shape: TabletShape,
    mesh: TriangleMesh,
    /// Counts the meshes made: the renderer uploads when it changes.
    mesh_revision: u64,
    /// The curves of the current params; `None` until first asked for, so the page's first
    /// frame does not wait for them.
    curves: Option<Curves>,
    /// The hysteresis branch of the current `unload`, computed when first asked for.
    unloading: Option<Curves>,
    /// Why the curves are empty, if they are.
    curves_notice: Option<Notice>,
    /// What the opening link hides (`hide=`): fixed for the session, left out of its exports.
    hide: Hide,
    /// Boundary curves opened from a file and shown as a shape only (issue 22 §4), with the
    /// state that reads their solid (volume, height, coefficients). `params` stay the last
    /// link-able ones: the share link cannot hold a file.
    imported: Option<(Box<Imported>, State)>,
}

/// The keys whose change leaves an imported shape for the params' own tablet.
fn shape_changed(a: &Params, b: &Params) -> bool {
    a.shape != b.shape
        || a.radius_mm != b.radius_mm
        || a.height_mm != b.height_mm
        || a.band_mm != b.band_mm
        || a.length_mm != b.length_mm
}

/// The state of an imported shape: the params' state (its material, its force) with the
/// solid's own read-outs, no contact law's warnings, nothing broken, no batch.
fn imported_state(base: &State, shape: &TabletShape, params: &Params) -> State {
    let grid = model::grid(params);
    let volume_mm3 = shape.volume_mm3();
    State {
        height_mm: shape.full_height_mm(),
        volume_mm3,
        initial_volume_mm3: volume_mm3,
        coefficients: shape.solution().coefficients(),
        cells: shape.patches.len() * grid.u_divisions * grid.w_divisions * grid.v_divisions,
        warnings: Vec::new(),
        broken: false,
        batch: None,
        ..base.clone()
    }
}

impl Session {
    /// Opens on a URL query; a combination the laws refuse opens on the defaults, with a notice.
    pub fn open(query: &str) -> Session {
        let (params, mut notices) = params::parse_query(query);
        let (params, (state, shape)) = match model::compute_state(&params) {
            Ok(c) => (params, c),
            Err(e) => {
                notices.push(Notice::new(
                    "query",
                    NoticeCode::OpenFailed,
                    vec![("error", Arg::text(e.to_string()))],
                ));
                let p = Params::default();
                let c =
                    model::compute_state(&p).expect("the default params compute (tested natively)");
                (p, c)
            }
        };
        let mut session = Session {
            mesh: TriangleMesh::default(),
            mesh_revision: 0,
            params,
            notices,
            state,
            shape,
            curves: None,
            unloading: None,
            curves_notice: None,
            hide: Hide::from_query(query),
            imported: None,
        };
        session.remesh();
        session
    }

    /// What the opening link hides (`hide=`, [`Hide`]).
    pub fn hide(&self) -> &Hide {
        &self.hide
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The state shown: an imported shape's while there is one.
    pub fn state(&self) -> &State {
        self.imported.as_ref().map_or(&self.state, |(_, s)| s)
    }

    /// The shape opened from a file and shown as a shape only, if any.
    pub fn imported(&self) -> Option<&Imported> {
        self.imported.as_ref().map(|(i, _)| &**i)
    }

    /// What the page shows of this session, in `catalogue`'s language: the state's view with
    /// the link's `hide=` applied and, for a shape from a file, only what applies to it.
    pub fn view<'a>(&'a self, catalogue: &'a Catalogue) -> StateView<'a> {
        let view = StateView::new(
            self.params(),
            self.state(),
            self.notices(),
            self.curves_key(),
            self.unloading_key(),
            catalogue,
        )
        .hiding(self.hide());
        match self.imported() {
            Some(i) => view.with_import(&i.file, i.curves.len(), i.shape.patches.len(), catalogue),
            None => view,
        }
    }

    /// Opens boundary curves (the text of a file named `file`): a round tablet's set its
    /// params, any other shape is shown as a shape only, a bad file changes nothing; the
    /// notices say which ([`import::open`]).
    /// `declared_bytes`: the file's size as the shell knows it (it reads no file over the limit).
    pub fn open_curves(&mut self, text: &str, file: &str, declared_bytes: usize) {
        match import::open(text, file, declared_bytes, &self.params) {
            Err(notice) => self.notices = vec![notice],
            Ok(Outcome::Recognised { pairs, notice }) => {
                let left_import = self.imported.take().is_some();
                self.update(&pairs, Vec::new());
                if left_import {
                    self.remesh();
                }
                self.notices.insert(0, notice);
            }
            Ok(Outcome::ShapeOnly(imported, notice)) => {
                let state = imported_state(&self.state, &imported.shape, &self.params);
                self.imported = Some((imported, state));
                self.remesh();
                self.notices = vec![notice];
            }
        }
    }

    /// The shape drawn and exported: the imported one, else the params' tablet.
    fn active_shape(&self) -> &TabletShape {
        self.imported
            .as_ref()
            .map_or(&self.shape, |(i, _)| &i.shape)
    }

    /// The notices of the last change (the curves' own, if they fail, is [`Self::curves_notice`]).
    pub fn notices(&self) -> &[Notice] {
        &self.notices
    }

    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }

    pub fn mesh_revision(&self) -> u64 {
        self.mesh_revision
    }

    pub fn scene(&self) -> Scene {
        if let Some((imported, _)) = &self.imported {
            // Framed on its curves: their z range and largest distance from the axis.
            let points = || imported.curves.iter().flat_map(|c| c.points.iter());
            let (z0, z1) = points().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.z), b.max(p.z))
            });
            let radius_mm = points().map(|p| p.truncate().length()).fold(0.0, f64::max);
            let half_height_mm = (z1 - z0) / 2.0;
            return Scene {
                center_z_mm: (z0 + z1) / 2.0,
                half_height_mm,
                radius_mm: radius_mm.max(half_height_mm),
                diametral: false,
            };
        }
        let (p, s) = (&self.params, &self.state);
        if p.is_diametral() {
            // On its edge: the tablet's axis (z) lies between the platens, which load it across
            // the diameter along x; the mesh stays in the tablet's own frame (axis z, base z = 0).
            let center_z_mm = match p.shape {
                // Their patches are centred on the mid-plane z = 0.
                Shape::Biconvex | Shape::Capsule | Shape::Oval => 0.0,
                _ => p.height_mm / 2.0,
            };
            // An elongated tablet's size is its length (its long axis y lies along the platens).
            let length_mm = if p.shape.is_elongated() {
                p.length_mm / 2.0
            } else {
                0.0
            };
            return Scene {
                center_z_mm,
                half_height_mm: s.height_mm / 2.0,
                radius_mm: p.radius_mm.max(p.height_mm / 2.0).max(length_mm),
                diametral: true,
            };
        }
        match p.shape {
            Shape::Sphere | Shape::Biconvex => Scene {
                center_z_mm: 0.0,
                half_height_mm: s.height_mm / 2.0,
                radius_mm: p.radius_mm,
                diametral: false,
            },
            // Never axial (Shape::has_axial_law): drawn as a cylinder would be.
            Shape::Cylinder | Shape::Capsule | Shape::Oval => Scene {
                center_z_mm: s.height_mm / 2.0,
                half_height_mm: s.height_mm / 2.0,
                radius_mm: p.radius_mm.max(p.height_mm / 2.0),
                diametral: false,
            },
        }
    }

    /// Replaces the whole state from a URL query.
    pub fn set_query(&mut self, query: &str) {
        let (params, notices) = params::parse_query(query);
        let left_import = self.imported.take().is_some();
        self.apply(params, notices);
        if left_import {
            self.remesh();
        }
    }

    /// Applies a partial update over the current state; `notices` are the caller's own (e.g. a
    /// value of the wrong type), shown with those of the update.
    pub fn update(&mut self, partial: &[(String, String)], mut notices: Vec<Notice>) {
        let (params, mut more) = params::update(&self.params, partial);
        notices.append(&mut more);
        // A shape chosen in the menu that shows the file's leaves it, even the params' own.
        let left_import =
            partial.iter().any(|(k, _)| k == IMPORTED_CHOICE_KEY) && self.imported.take().is_some();
        self.apply(params, notices);
        if left_import {
            self.remesh();
        }
    }

    /// The key of the current curves, computed or not.
    pub fn curves_key(&self) -> String {
        match &self.curves {
            Some(c) => c.key.clone(),
            None => Curves::key_of(&self.params),
        }
    }

    /// The theory curves of the current params, computed if not yet there. The state computed,
    /// so the curves do too (the same laws over 0..F_max, tested natively); should they not,
    /// they are empty and a notice says why, instead of a panic.
    pub fn curves(&mut self) -> &Curves {
        if self.curves.is_none() {
            let curves = match model::compute_curves(&self.params) {
                Ok(c) => c,
                Err(e) => {
                    let notice = Notice::new(
                        "model",
                        NoticeCode::CurvesFailed,
                        vec![("error", Arg::text(e.to_string()))],
                    );
                    self.curves_notice = Some(notice);
                    Curves {
                        key: Curves::key_of(&self.params),
                        ..Curves::default()
                    }
                }
            };
            self.curves = Some(curves);
        }
        self.curves.get_or_insert_with(Curves::default)
    }

    /// The params, their curves (computed if need be) and what the link hides, borrowed
    /// together: what a view of the curves reads (no copies of the params or of the hidden).
    pub fn curves_with_hide(&mut self) -> (&Params, &Curves, &Hide) {
        self.curves();
        let curves = self.curves.get_or_insert_with(Curves::default);
        (&self.params, curves, &self.hide)
    }

    /// The unloading branch ([`Self::unloading_curves`]) and what the link hides, together.
    pub fn unloading_with_hide(&mut self) -> (Option<&Curves>, &Hide) {
        let branch = self.unloading_curves().is_some();
        (self.unloading.as_ref().filter(|_| branch), &self.hide)
    }

    /// Why the current curves are empty, if they are.
    pub fn curves_notice(&self) -> Option<&Notice> {
        self.curves_notice.as_ref()
    }

    /// The key the unloading branch of the current params has, or `None` where there is none.
    pub fn unloading_key(&self) -> Option<String> {
        let p = &self.params;
        (p.shape == Shape::Sphere && p.unload_from_n > 0.0)
            .then(|| model::unloading_key(&self.curves_key(), p.unload_from_n))
    }

    /// The sphere's unloading branch from `unload` = F_max (science.md §3.7), or `None` on the
    /// loading curve and for a cylinder (Eq. 1 retraces loading).
    pub fn unloading_curves(&mut self) -> Option<&Curves> {
        let key = self.unloading_key()?;
        if self.unloading.as_ref().map(|c| c.key.as_str()) != Some(key.as_str()) {
            self.curves();
            let loading = self.curves.as_ref()?;
            self.unloading = model::compute_unloading_curves(&self.params, loading)
                .ok()
                .flatten();
        }
        self.unloading.as_ref()
    }

    /// The whole tablet, closed, as Wavefront OBJ (mm).
    pub fn export_obj(&self) -> String {
        export::mesh_to_obj(&export::export_mesh(self.active_shape(), &self.params))
    }

    /// The whole tablet, closed, as binary STL (mm).
    pub fn export_stl(&self) -> Vec<u8> {
        export::mesh_to_stl(&export::export_mesh(self.active_shape(), &self.params))
    }

    /// The four boundary curves of the PDE solution as OBJ polylines.
    /// An imported shape's are the file's own.
    pub fn export_curves_obj(&self) -> String {
        match &self.imported {
            Some((imported, _)) => crate::pde::write_obj(&imported.curves),
            None => export::boundary_curves_obj(&self.shape, model::CURVE_SAMPLES),
        }
    }

    /// The curves and the state as CSV.
    pub fn export_csv(&mut self) -> String {
        self.export_csv_styled(export::CsvStyle::default())
    }

    /// The CSV in a locale's style (`;` and decimal commas where the locale writes commas).
    pub fn export_csv_styled(&mut self, style: export::CsvStyle) -> String {
        let unloading = self.unloading_curves().cloned();
        let curves = self.curves().clone();
        export::curves_to_csv_hiding(
            &self.params,
            &self.state,
            &curves,
            unloading.as_ref(),
            style,
            &self.hide,
        )
    }

    /// The batch of the breaking-force test as CSV, `None` without a batch.
    pub fn export_batch_csv(&self) -> Option<String> {
        self.export_batch_csv_styled(export::CsvStyle::default())
    }

    /// The batch CSV in a locale's style (as [`Self::export_csv_styled`]).
    pub fn export_batch_csv_styled(&self, style: export::CsvStyle) -> Option<String> {
        let batch = self.state.batch.as_ref()?;
        Some(export::batch_to_csv_hiding(
            &self.params,
            batch,
            style,
            &self.hide,
        ))
    }

    /// Computes the new params; on a refusal keeps the last good state and adds a notice.
    fn apply(&mut self, params: Params, mut notices: Vec<Notice>) {
        if self.params.same_but_view(&params) {
            self.params = params;
            self.notices = notices;
            return;
        }
        let curves_stale = Curves::key_of(&params) != self.curves_key();
        match self.compute(&params, curves_stale) {
            Ok((state, shape, curves)) => {
                // A new tablet shape leaves an imported one; any other change keeps it.
                if self.imported.is_some() && shape_changed(&self.params, &params) {
                    self.imported = None;
                }
                if let Some((imported, shown)) = &mut self.imported {
                    *shown = imported_state(&state, &imported.shape, &params);
                }
                self.params = params;
                self.state = state;
                self.shape = shape;
                if curves_stale {
                    self.curves = curves;
                    self.curves_notice = None;
                }
                self.remesh();
            }
            Err(e) => notices.push(Notice::new(
                "model",
                NoticeCode::UpdateFailed,
                vec![("error", Arg::text(e.to_string()))],
            )),
        }
        self.notices = notices;
    }

    /// The state, the shape and (when stale) the curves of `params`, all or nothing.
    fn compute(
        &self,
        params: &Params,
        curves_stale: bool,
    ) -> Result<(State, TabletShape, Option<Curves>), ModelError> {
        let (state, shape) = model::compute_state(params)?;
        let curves = if curves_stale {
            Some(model::compute_curves(params)?)
        } else {
            None
        };
        Ok((state, shape, curves))
    }

    fn remesh(&mut self) {
        let grid = model::grid(&self.params);
        // Broken in a diametral test: split on the loaded diametral plane, the halves apart.
        // Their cut faces show the interior cells, so the cut-away is not applied on top.
        self.mesh = if let Some((imported, _)) = &self.imported {
            imported.shape.mesh(&grid)
        } else if self.state.broken && self.params.is_diametral() {
            let gap_mm = BROKEN_GAP_PER_DIAMETER * 2.0 * self.params.radius_mm;
            let whole = SolidGrid {
                v_start: 0.0,
                v_end: std::f64::consts::TAU,
                ..grid
            };
            self.shape.broken_mesh(&whole, gap_mm)
        } else {
            self.shape.mesh(&grid)
        };
        self.state.triangles = self.mesh.triangle_count();
        if let Some((_, shown)) = &mut self.imported {
            shown.triangles = self.state.triangles;
        }
        self.mesh_revision += 1;
    }
}
