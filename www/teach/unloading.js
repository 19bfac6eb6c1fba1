// The hysteresis branch: with an unloading force set, the unloading curves are drawn on every
// chart and the loop between loading and unloading is shaded on the first.
import { formatNumber } from '../format.js';
import { COLOR } from '../palette.js';

export function addUnloadingOverlay(app) {
  let cached = null;
  app.addOverlays((state, curves) => {
    const p = state.params;
    if (!state.unloading_key) {
      cached = null;
      return [];
    }
    // The core names the branch it would compute (state.unloading_key): fetched when that changes.
    if (!cached || cached.key !== state.unloading_key) cached = app.lab.unloadingCurves();
    const u = cached;
    if (!u) return [];
    return [{
      key: u.key, label: `unloading from ${formatNumber(p.unload)} N`, color: COLOR.unloading, width: 2.5,
      band: COLOR.unloadingBand, force_n: u.force_n, ys: curves.charts.map(chart => u[chart.overlay]),
    }];
  });
}
