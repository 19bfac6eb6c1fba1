// Curve resampling, pure (tests/unit/resample.test.mjs): the charts put every series on one x
// (the union of the forces) and the data tables sample the curves at chosen forces.

/** y values of `ys` (sampled at increasing `fs`) at the forces `xs`, linear between samples;
 * null outside [fs[0], fs[last]] (uPlot leaves a gap) and where the value is not finite. */
export function resample(xs, fs, ys) {
  const n = fs.length;
  return xs.map(x => {
    if (!n || x < fs[0] || x > fs[n - 1]) return null;
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (fs[m] <= x) lo = m; else hi = m; }
    if (fs[hi] === x) return ys[hi];
    if (fs[lo] === x || fs[hi] === fs[lo]) return ys[lo];
    const t = (x - fs[lo]) / (fs[hi] - fs[lo]);
    const v = ys[lo] + t * (ys[hi] - ys[lo]);
    return Number.isFinite(v) ? v : null;
  });
}
