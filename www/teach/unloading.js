// The hysteresis branch: with an unloading force set, the unloading curves are drawn on every
// chart and the loop between loading and unloading is shaded on the first.
import { formatNumber } from '../format.js';
import { COLOR } from '../palette.js';
import { CHARTS, unloadingCurvesMatch } from '../tables.js';

export function addUnloadingOverlay(app) {
  let cached = null;
  app.addOverlays((state, curves) => {
    const p = state.params;
    if (!(p.shape === 'sphere' && p.unload > 0)) {
      cached = null;
      return [];
    }
    if (!cached || !unloadingCurvesMatch(cached.key, curves.key, p.unload)) cached = app.lab.unloadingCurves();
    const u = cached;
    if (!u) return [];
    return [{
      key: u.key, label: `unloading from ${formatNumber(p.unload)} N`, color: COLOR.unloading, width: 2.5,
      band: COLOR.unloadingBand, force_n: u.force_n, ys: CHARTS.map(chart => u[chart.overlay]),
    }];
  });
}
