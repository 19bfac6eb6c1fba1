// The hysteresis branch: with an unloading force set, the unloading curves are drawn on every
// chart and the loop between loading and unloading is shaded on the first.
import { formatNumber } from '../format.js';
import { COLOR } from '../palette.js';
import { t } from '../i18n.js';

export function addUnloadingOverlay(app) {
  // The core names the branch it would compute (state.unloading_key): fetched once per key,
  // kept even when there is none to draw, so a failed branch is not asked for on every change.
  let cached = { key: null, curves: null };
  app.addOverlays((state, curves) => {
    const key = state.unloading_key;
    if (!key) return [];
    if (cached.key !== key) cached = { key, curves: app.lab.unloadingCurves() };
    const u = cached.curves;
    if (!u) return [];
    return [{
      // The force it unloads from is `unload`'s value: '–' where the link hides it (hide=).
      key: u.key, label: t('ui.unloading_from', { force: formatNumber(state.params.unload) }), color: COLOR.unloading, width: 2.5,
      band: COLOR.unloadingBand, force_n: u.force_n, ys: curves.charts.map(chart => u[chart.overlay]),
    }];
  });
}
