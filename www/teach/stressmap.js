// The stress map's rules (issue 34), pure: which field a state has, its components, the colour
// scales, the legend's ticks. The fields themselves are Rust's (src/contact/stress.rs, through
// www/stressfield.js); the map scales them only by the state's own figures, so a value the link
// hides (null in the state) is never shown: the map then says its values in units of p or p0.
// Tests: tests/unit/stressmap.test.mjs.

/** The fields' components, in the order of the module's values per cell (src/web/stress.rs):
 * `signed` ones on a diverging scale (tension +, compression −), the largest shear on a
 * sequential one. The first is the field's default. */
export const COMPONENTS = {
  disc: [
    { id: 'sx', index: 0, signed: true },
    { id: 'sy', index: 1, signed: true },
    { id: 'shear', index: 3, signed: false },
  ],
  hertz: [
    { id: 'shear', index: 4, signed: false },
    { id: 'sz', index: 2, signed: true },
    { id: 'sr', index: 0, signed: true },
    { id: 'st', index: 1, signed: true },
  ],
};

/** Every component id the link's stress= may name. */
export const COMPONENT_IDS = [...new Set(Object.values(COMPONENTS).flat().map(c => c.id))];

/** The field of a state: `{ kind: 'disc' | 'hertz' }` with what it needs, or `{ kind: null, why }`
 * with the id of the sentence that says why there is none. A hidden input (null) leaves the
 * field without its numbers (`scale` null), or without a map where its shape needs it. */
export function fieldOf(state) {
  const { params: p, outputs: o } = state;
  const diametral = p.test === 'diametral';
  if (diametral && p.shape === 'cylinder') {
    const b = o.contact_radius_mm;
    if (!Number.isFinite(b) || !Number.isFinite(p.r)) return { kind: null, why: 'stress.none_hidden' };
    return {
      kind: 'disc',
      halfWidthMm: b,
      radiusMm: p.r,
      // MPa per unit of the field (p) follows from the state's centre tension: null if hidden.
      centreMpa: finite(o.centre_tension_mpa),
      fellNewtonMpa: finite(o.tensile_stress_mpa),
      strengthMpa: finite(o.tablet_strength_mpa),
      broken: o.broken === true,
    };
  }
  // A biconvex or elongated tablet: no closed-form field exists for its shape.
  if (diametral) return { kind: null, why: 'stress.none_shape' };
  if (p.shape === 'sphere') {
    if (o.branch === 'unloading') return { kind: null, why: 'stress.none_unloading' };
    if (!Number.isFinite(p.nu)) return { kind: null, why: 'stress.none_hidden' };
    return {
      kind: 'hertz',
      nu: p.nu,
      p0Mpa: finite(o.peak_pressure_mpa),
      maxShearMpa: finite(o.max_shear_mpa),
      depthMm: finite(o.max_shear_depth_mm),
      forceN: finite(o.force_n),
      // The micro-yield strength: p0 reaches it at the yield force (Eq. 5, continuous form).
      yieldMpa: finite(p.sy),
      yieldForceN: finite(o.yield_force_n),
    };
  }
  return { kind: null, why: p.shape === 'cylinder' ? 'stress.none_flat' : 'stress.none_shape' };
}

const finite = v => (Number.isFinite(v) ? v : null);

/** The component `id` of a field kind, or its default. */
export const componentOf = (kind, id) => COMPONENTS[kind].find(c => c.id === id) ?? COMPONENTS[kind][0];

/** Reads the link's stress= value: `{ on, component, unknown }`: on with a toggle's on value or a
 * component id; `unknown` the text of anything else (the page says so and opens the map with its
 * default component). */
export function readStressKey(text) {
  if (text === null || text === undefined) return { on: false, component: null, unknown: null };
  const t = String(text).trim();
  if (COMPONENT_IDS.includes(t)) return { on: true, component: t, unknown: null };
  if (['1', 'true', 'on', 'yes'].includes(t)) return { on: true, component: null, unknown: null };
  if (['0', 'false', 'off', 'no'].includes(t)) return { on: false, component: null, unknown: null };
  return { on: true, component: null, unknown: t.slice(0, 40) };
}

// Colour scales readable with the common colour-vision deficiencies: ColorBrewer's PuOr (purple
// for compression, orange for tension, white at zero) and cividis (blue to yellow, Nuñez et al.
// 2018) for the shear. Anchors evenly spaced; linear in between.
const PU_OR = ['#2d004b', '#542788', '#8073ac', '#b2abd2', '#d8daeb', '#f7f7f7', '#fee0b6', '#fdb863', '#e08214', '#b35806', '#7f3b08'];
const CIVIDIS = ['#00204d', '#00336f', '#39486b', '#575c6d', '#707173', '#8a8779', '#a69d75', '#c4b56c', '#e4cf5b', '#ffea46'];

const rgb = hex => [1, 3, 5].map(i => parseInt(hex.slice(i, i + 2), 16));
const ANCHORS = { signed: PU_OR.map(rgb), shear: CIVIDIS.map(rgb) };

/** The colour [r, g, b] of a value `v` on a scale of full colour at `full`: signed in
 * [−full, full], else [0, full]; clamped; NaN is null. */
export function colour(v, full, signed) {
  if (!Number.isFinite(v) || !(full > 0)) return null;
  const a = signed ? ANCHORS.signed : ANCHORS.shear;
  const t = signed ? (Math.max(-1, Math.min(1, v / full)) + 1) / 2 : Math.max(0, Math.min(1, v / full));
  const x = t * (a.length - 1);
  const i = Math.min(a.length - 2, Math.floor(x));
  const f = x - i;
  return a[i].map((c, k) => Math.round(c + f * (a[i + 1][k] - c)));
}

/** The legend's tick values for a scale of full colour at `full`: five, from −full (signed) or 0. */
export const ticks = (full, signed) => (signed ? [-1, -0.5, 0, 0.5, 1] : [0, 0.25, 0.5, 0.75, 1]).map(k => k * full);

/** The level of `v` between iso-lines `step` apart (the map draws a line where it changes: the
 * map reads without colour, in high contrast too). */
export const level = (v, step) => (Number.isFinite(v) ? Math.floor(v / step) : null);
