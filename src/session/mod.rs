//! The page's state machine, natively tested: the current params and their state, the notices of
//! the last change, the theory curves and the unloading branch (cached by key), and the mesh to
//! draw. `src/web/` only converts between JS and these calls and hands the mesh to the renderer.
//!
//! Every change goes through [`Session::update_from`] (or [`Session::reset`]), which parse with
//! [`params`] behind the link's [`Guard`]: a locked key is refused, a change the laws refuse
//! keeps the last good state and says so in a notice; a camera-only change recomputes nothing.

mod changes;
mod drive;
mod guard;

use crate::params::key;
use changes::{imported_state, shape_changed, stale_batch};
pub use guard::{Guard, Source};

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
use crate::views::{Hide, Lock, StateView};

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
    /// What the opening link locks and hides, and the values it holds (`lock=`, `hide=`).
    guard: Guard,
    /// The query the session opened on (Reset returns to it).
    opening: String,
    /// Boundary curves opened from a file and shown as a shape only (issue 22 §4), with the
    /// state that reads their solid (volume, height, coefficients). `params` stay the last
    /// link-able ones: the share link cannot hold a file.
    imported: Option<(Box<Imported>, State)>,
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
        let params_for_guard = params.clone();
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
            guard: Guard::new(query, &params_for_guard),
            opening: query.to_string(),
            imported: None,
        };
        session.remesh();
        session
    }

    /// What the opening link hides (`hide=`, [`Hide`]).
    pub fn hide(&self) -> &Hide {
        &self.guard.hide
    }

    /// What the opening link locks (`lock=` and the hidden parameters, [`Lock`]).
    pub fn lock(&self) -> &Lock {
        &self.guard.lock
    }

    /// The guard of the link's promises ([`Guard`]).
    pub fn guard(&self) -> &Guard {
        &self.guard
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
    /// A file is a change of the page's: where the lock holds a key a file sets, none is opened,
    /// and a recognised tablet that would change a locked value is refused whole.
    pub fn open_curves(&mut self, text: &str, file: &str, declared_bytes: usize) {
        // Any change of the page's ends a crush that moved a locked force.
        self.update_from(Source::Page, &[], Vec::new());
        if let Some(key) = self.guard.file_blocked_by() {
            self.notices = vec![guard::file_notice(file, key)];
            return;
        }
        match import::open(text, file, declared_bytes, &self.params) {
            Err(notice) => self.notices = vec![notice],
            Ok(Outcome::Recognised { pairs, notice }) => {
                if let Some((key, _)) = pairs.iter().find(|(k, v)| self.guard.would_change(k, v)) {
                    self.notices = vec![guard::file_notice(file, key)];
                    return;
                }
                let imported = self.imported.take();
                if !self.update_from(Source::Page, &pairs, Vec::new()) {
                    // Refused whole (it would move a locked key): nothing changed.
                    self.imported = imported;
                    return;
                }
                if imported.is_some() {
                    self.remesh();
                }
                self.notices.insert(0, notice);
            }
            Ok(Outcome::ShapeOnly(imported, notice)) => {
                let state = imported_state(&self.state, &imported, &self.params);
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

    /// Replaces the whole state from a URL query, as the host (not held by the lock, which then
    /// holds the new values).
    pub fn set_query(&mut self, query: &str) {
        let (params, notices) = params::parse_query(query);
        let left_import = self.imported.take().is_some();
        self.apply(params, notices);
        self.guard.hold(&self.params);
        if left_import {
            self.remesh();
        }
    }

    /// Back to the state the author set (Reset): the opening link's, or the one the host set
    /// last (the host is the author: a course page that set the hidden values by message).
    pub fn reset(&mut self) {
        let (params, notices) = match self.guard.host_state() {
            Some(p) => (p.clone(), Vec::new()),
            None => params::parse_query(&self.opening),
        };
        let left_import = self.imported.take().is_some();
        self.apply(params, notices);
        if left_import {
            self.remesh();
        }
    }

    /// Applies a partial update of the page's own ([`Source::Page`]), as [`Self::update_from`].
    pub fn update(&mut self, partial: &[(String, String)], notices: Vec<Notice>) {
        self.update_from(Source::Page, partial, notices);
    }

    /// Applies a partial update from `source` over the current state; `notices` are the caller's
    /// own (e.g. a value of the wrong type), shown with those of the update. The guard refuses
    /// what `source` may not change ([`Guard`]): a locked key with a notice, and a change that
    /// would still move one, whole. Returns false when it was refused whole.
    pub fn update_from(
        &mut self,
        source: Source,
        partial: &[(String, String)],
        mut notices: Vec<Notice>,
    ) -> bool {
        // A change of the page's ends a crush that moved a locked force: the force back first,
        // whatever becomes of the change.
        if source == Source::Page && self.guard.moved(&self.params, Source::Page).is_some() {
            let (params, _) = params::update(&self.params, &self.guard.held_pairs(Source::Page));
            if self.guard.moved(&params, Source::Page).is_none() {
                self.apply(params, Vec::new());
            }
        }
        let (mut pairs, mut refused) = self.guard.admit(partial, source);
        notices.append(&mut refused);
        let asked: Vec<String> = pairs.iter().map(|(k, _)| k.clone()).collect();
        pairs.extend(self.guard.held_pairs(source));
        let (mut params, mut more) = params::update(&self.params, &pairs);
        if let Some(notice) = stale_batch(&self.params, &params, &asked) {
            // Through the parser, as any change: the limits follow the tablet under the platens.
            pairs
                .extend([(key::BATCH, "0"), (key::TABLET, "0")].map(|(k, v)| (k.into(), v.into())));
            (params, more) = params::update(&self.params, &pairs);
            more.push(notice);
        }
        if let Some(by) = self.guard.moved(&params, source) {
            let key = asked.first().map_or(by, String::as_str);
            notices.push(guard::moved_notice(key, by));
            self.notices = notices;
            return false;
        }
        notices.append(&mut more);
        // A shape chosen in the menu that shows the file's leaves it, even the params' own.
        let left_import =
            asked.iter().any(|k| k == IMPORTED_CHOICE_KEY) && self.imported.take().is_some();
        self.apply(params, notices);
        if source == Source::Host {
            self.guard.hold(&self.params);
        }
        if left_import {
            self.remesh();
        }
        true
    }

    /// Plays a crush to `position` of `steps` (load to the maximum at half, unload to 0 at the
    /// end; a diametral test only loads). `max_force_n`: the page's maximum, within the force
    /// limit; a locked force crushes to the author's instead (the larger of its F and unload),
    /// which the page need not know (it may be hidden). Returns false when there is no crush to
    /// play (a maximum of 0).
    pub fn crush(&mut self, position: f64, steps: f64, max_force_n: f64) -> bool {
        let limit = self.state.force_limit_n;
        let fmax = if [key::F, key::UNLOAD]
            .iter()
            .any(|k| self.guard.lock.locks(k))
        {
            let held = self.guard.held();
            held.force_n.max(held.unload_from_n)
        } else {
            max_force_n
        }
        .min(limit);
        if !(fmax.is_finite() && fmax > 0.0 && steps > 0.0 && position.is_finite()) {
            return false;
        }
        let (force, unload) = drive::crush_forces(position, steps, fmax);
        let pairs =
            [(key::F, force), (key::UNLOAD, unload)].map(|(k, v)| (k.to_string(), v.to_string()));
        self.update_from(Source::Crush, &pairs, Vec::new())
    }

    /// Play's maximum force as typed, validated as a field is ([`drive::play_max`]): the force
    /// to use and the notice of a value not used as typed. `default`: the state's
    /// (`ui.play.default_max_force_n`, as the page has it).
    pub fn play_max(&self, text: &str, default: f64) -> (f64, Option<Notice>) {
        let limit = self.state.force_limit_n;
        let default = if default > 0.0 && default <= limit {
            default
        } else {
            limit
        };
        drive::play_max(text, default, limit)
    }

    /// Tests tablet `tablet` of a batch of `batch`: the force at fraction `t` of its ramp to its
    /// breaking force (t ≥ 1: broken). Returns false where the tablet has no breaking force.
    pub fn test_tablet(&mut self, batch: usize, tablet: usize, t: f64) -> bool {
        let text = |v: usize| v.to_string();
        let select = [(key::BATCH, text(batch)), (key::TABLET, text(tablet))]
            .map(|(k, v)| (k.to_string(), v));
        let (under, _) = params::update(&self.params, &select);
        let Some(fb) = under
            .breaking_force_n()
            .filter(|f| f.is_finite() && *f > 0.0)
        else {
            return false;
        };
        let mut pairs = select.to_vec();
        let force = if t >= 1.0 && self.guard.hide.output("breaking_force_n") {
            // The ramp's end is F_b itself: past it, rounded up to two digits, where F_b is hidden.
            drive::round_up(fb, 2)
        } else {
            drive::ramp_force(t, fb)
        };
        pairs.push((key::F.into(), force.to_string()));
        self.update_from(Source::Page, &pairs, Vec::new())
    }

    /// The locked keys back at the values the lock holds (the end of a played crush of a locked
    /// force, which moved them).
    pub fn restore_locked(&mut self) {
        self.update_from(Source::Page, &[], Vec::new());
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
            let curves = match model::compute_curves_sampled(&self.params, self.sampling()) {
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
        (&self.params, curves, &self.guard.hide)
    }

    /// The unloading branch ([`Self::unloading_curves`]) and what the link hides, together.
    pub fn unloading_with_hide(&mut self) -> (Option<&Curves>, &Hide) {
        let branch = self.unloading_curves().is_some();
        (self.unloading.as_ref().filter(|_| branch), &self.guard.hide)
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

    /// The CSV in a locale's style (`;` and decimal commas where the locale writes commas); a
    /// shape from a file's own ([`export::imported_to_csv`]).
    pub fn export_csv_styled(&mut self, style: export::CsvStyle) -> String {
        if let Some((i, shown)) = &self.imported {
            let (curves, patches) = (i.curves.len(), i.shape.patches.len());
            return export::imported_to_csv(&i.file, curves, patches, shown, style);
        }
        let unloading = self.unloading_curves().cloned();
        let curves = self.curves().clone();
        export::curves_to_csv_hiding(
            &self.params,
            &self.state,
            &curves,
            unloading.as_ref(),
            style,
            &self.guard.hide,
        )
    }

    /// The batch of the breaking-force test as CSV, `None` without a batch.
    pub fn export_batch_csv(&self) -> Option<String> {
        self.export_batch_csv_styled(export::CsvStyle::default())
    }

    /// The batch CSV with its batch (lot) number, `# lot` (the page's field, www/teach/lot.js:
    /// a shell key, not simulation state), as [`Self::export_batch_csv_styled`].
    pub fn export_batch_csv_of_lot(&self, style: export::CsvStyle, lot: &str) -> Option<String> {
        let batch = self.state.batch.as_ref()?;
        Some(export::batch_to_csv_hiding(
            &self.params,
            batch,
            style,
            &self.guard.hide,
            lot,
        ))
    }

    /// The batch CSV in a locale's style (as [`Self::export_csv_styled`]).
    pub fn export_batch_csv_styled(&self, style: export::CsvStyle) -> Option<String> {
        self.export_batch_csv_of_lot(style, "")
    }

    /// Computes the new params; on a refusal keeps the last good state and adds a notice.
    fn apply(&mut self, params: Params, mut notices: Vec<Notice>) {
        if self.params.same_but_view(&params) {
            self.params = params;
            self.notices = notices;
            return;
        }
        if let Some(refused) = self.import_follows(&params) {
            notices.push(refused);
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
                    *shown = imported_state(&state, imported, &params);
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

    /// A shape from a file follows a change that keeps it (issue 31): solved again where `modes`
    /// changed, its mesh bounded at the new resolution. The notice of a change it cannot follow
    /// (the change is then refused), else `None`.
    fn import_follows(&mut self, params: &Params) -> Option<Notice> {
        let (imported, _) = self.imported.as_mut()?;
        if shape_changed(&self.params, params) {
            return None;
        }
        let nodes = import::mesh_nodes(imported.shape.patches.len(), &model::grid(params));
        if nodes > import::MAX_MESH_NODES {
            return Some(import::mesh_notice(&imported.file, nodes));
        }
        if params.modes != imported.modes {
            match imported.solved_with(params.modes) {
                Ok(again) => **imported = again,
                Err(e) => {
                    return Some(Notice::new(
                        "import",
                        NoticeCode::ImportSolveFailed,
                        vec![
                            ("file", Arg::text(imported.file.clone())),
                            ("error", Arg::text(e.to_string())),
                        ],
                    ))
                }
            }
        }
        None
    }

    /// How the curves are sampled: not to say a point the link hides ([`model::Sampling`]).
    fn sampling(&self) -> model::Sampling {
        let hide = &self.guard.hide;
        model::Sampling {
            past_break: hide.output("breaking_force_n"),
            no_yield_points: hide.output("yield_force_n") || hide.output("yield_displacement_mm"),
        }
    }

    /// The state, the shape and (when stale) the curves of `params`, all or nothing.
    fn compute(
        &self,
        params: &Params,
        curves_stale: bool,
    ) -> Result<(State, TabletShape, Option<Curves>), ModelError> {
        let (state, shape) = model::compute_state(params)?;
        let curves = if curves_stale {
            Some(model::compute_curves_sampled(params, self.sampling())?)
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
