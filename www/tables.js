// Facts of the Rust core that the JS shell restates, kept in this ONE module so that they can be
// swapped for data from Rust in one place. TO COME FROM RUST: Lab.schema() (issue #11).
// Everything here is plain data (or one pure function of data): no DOM, no imports.

/** Readout rows, in page order: `{ key, label, unit, labels?, only?, essential? }`.
 * `key` is a key of state.outputs; `labels` overrides `label` per shape; `only` names the one
 * shape the row applies to (elsewhere it is not shown); `essential` rows stay in embed mode. */
export const READOUTS = [
  { key: 'displacement_mm', label: 'Displacement', unit: 'mm', essential: true,
    labels: { sphere: 'Displacement ω (both platens)', cylinder: 'Platen stroke (shortening)' } },
  { key: 'contact_radius_mm', label: 'Contact radius', unit: 'mm', essential: true,
    labels: { sphere: 'Contact radius r_c (Eq. 6)', cylinder: 'Top-face radius (Eq. 26)' } },
  // A cylinder's contact radius is the PDE's (Eq. 26) already: one row, not two.
  { key: 'pde_contact_radius_mm', label: 'Contact radius, PDE (Eq. 26)', unit: 'mm', only: 'sphere' },
  { key: 'mechanical_contact_radius_mm', label: 'Mechanical contact radius √(r_s ω/2)', unit: 'mm' },
  { key: 'height_mm', label: 'Height (PDE spine, Eq. 25)', unit: 'mm', essential: true },
  { key: 'yield_force_n', label: 'Yield force F_y', unit: 'N', essential: true },
  { key: 'yield_displacement_mm', label: 'Yield displacement ω′', unit: 'mm' },
  { key: 'plastic_onset_force_n', label: 'Eq. 3 starts at', unit: 'N' },
  { key: 'regime', label: 'Regime', unit: '', essential: true },
  { key: 'branch', label: 'Branch (loading / unloading)', unit: '' },
  { key: 'volume_mm3', label: 'Volume (PDE solid)', unit: 'mm³' },
  { key: 'residual_displacement_mm', label: 'Residual ω after unloading', unit: 'mm' },
  { key: 'energy_absorbed_nmm', label: 'Energy absorbed', unit: 'N·mm' },
  { key: 'cells', label: 'Cells (u × w × v)', unit: '' },
];

/** PDE coefficient rows: `{ key, label, unit }`, keys of state.outputs.coefficients. */
export const COEFFICIENTS = [
  ['a_00z_mm', 'a₀₀z'], ['a_01z_mm', 'a₀₁z'], ['a_02z_mm', 'a₀₂z'], ['a_03z_mm', 'a₀₃z'],
  ['a_1x_at_1_mm', 'A₁x(1)'], ['a_1y_at_1_mm', 'A₁y(1)'], ['b_1x_at_1_mm', 'B₁x(1)'], ['b_1y_at_1_mm', 'B₁y(1)'],
  ['max_higher_mode_mm', 'max |n ≥ 2 coefficient|'], ['max_remainder_mm', 'max |R|'],
].map(([key, label]) => ({ key, label, unit: 'mm' }));

/** Warning id (contact/validity.rs) → `{ readouts: output keys it concerns, flag?: the mark's text }`.
 * Most warnings are a law used past its validity; the paper convention's is a discontinuity of
 * the printed Eq. 5. */
export const WARNINGS = {
  'sphere-large-strain': { readouts: ['displacement_mm', 'contact_radius_mm'] },
  'sphere-beyond-diameter': { readouts: ['displacement_mm', 'height_mm'] },
  'paper-yield-jump': { readouts: ['yield_force_n', 'plastic_onset_force_n'], flag: '⚠ √2 jump at yield (Eq. 5 as printed)' },
  'cylinder-large-stroke': { readouts: ['displacement_mm'] },
  'cylinder-sign-change': { readouts: ['displacement_mm'] },
};
export const DEFAULT_FLAG = '⚠ outside validity';

/** Parameter groups (ParamRow.group) → fieldset legend. */
export const GROUP_TITLES = { material: 'Material', load: 'Load', model: 'Model', view: 'View' };
/** Parameters that apply to one shape only: key → shape. Others apply to every shape. */
export const APPLIES_TO = { h: 'cylinder', fric: 'cylinder', sy: 'sphere' };

/** Parameters that change only the view (camera): a change of them alone redraws the 3D view,
 * not the readouts and charts. */
export const VIEW_KEYS = ['az', 'el', 'zoom'];

/** The three charts, in page order. Per chart: `axis` (y label, per shape), `overlay` (the key of
 * an overlay's curve drawn on it: unloading branch, pinned curve) and `series` per shape:
 * `{ key (of lab.curves()), label, tableLabel?, color (palette key), width, dash?, point?, when?, table? }`.
 * `point`: 'main' or 'secondary' marks the current point (at state.outputs[key]); `when: 'paper'`
 * only with the paper yield convention; `table: false` left out of the data tables. */
// Short axis labels: the figure captions say the rest, and small embeds keep them whole.
export const CHARTS = [
  {
    axis: { sphere: 'ω (mm)', cylinder: 'stroke (mm)' },
    overlay: 'displacement_mm',
    series: {
      sphere: [
        { key: 'displacement_mm', label: 'ω, Eqs. 2–3 (mm)', color: 'model', width: 2, point: 'main' },
        { key: 'hertz_displacement_mm', label: 'Hertz, Eq. 2 continued (mm)', color: 'hertz', width: 1.5, dash: [6, 4], when: 'paper', table: false },
      ],
      cylinder: [{ key: 'displacement_mm', label: 'stroke, Eq. 1 (mm)', color: 'model', width: 2, point: 'main' }],
    },
  },
  {
    axis: { sphere: 'radius (mm)', cylinder: 'radius (mm)' },
    overlay: 'contact_radius_mm',
    series: {
      sphere: [
        { key: 'contact_radius_mm', label: 'r_c, Eq. 6 (mm)', color: 'model', width: 2, point: 'main' },
        { key: 'pde_contact_radius_mm', label: 'PDE, Eq. 26 (mm)', color: 'pde', width: 1.5, dash: [4, 3], point: 'secondary' },
      ],
      cylinder: [{ key: 'pde_contact_radius_mm', label: 'top radius, PDE Eq. 26 (mm)', tableLabel: 'top radius, Eq. 26 (mm)', color: 'pde', width: 2, point: 'main' }],
    },
  },
  {
    axis: { sphere: 'height (mm)', cylinder: 'height (mm)' },
    overlay: 'height_mm',
    series: {
      sphere: [{ key: 'height_mm', label: 'height, Eq. 25 (mm)', color: 'pde', width: 2, point: 'main' }],
      cylinder: [{ key: 'height_mm', label: 'height, Eq. 25 (mm)', color: 'pde', width: 2, point: 'main' }],
    },
  },
];
/** The x axis of every chart (force) and its legend entry. */
export const FORCE_AXIS = { axis: 'Force F (N)', legend: 'F (N)' };

/** The series of chart `chart` for a state's shape and yield convention. */
export const chartSeries = (chart, params) =>
  chart.series[params.shape === 'sphere' ? 'sphere' : 'cylinder'].filter(s => !s.when || s.when === params.yield);

/** Whether `lab.unloadingCurves()`'s key belongs to the curves keyed `curvesKey` unloaded from
 * `unload` N (the key's format is the core's: `<curves key>|unload=…=<F_max>`). */
export const unloadingCurvesMatch = (unloadingKey, curvesKey, unload) =>
  unloadingKey.startsWith(`${curvesKey}|unload=`) && unloadingKey.endsWith(`=${unload}`);
