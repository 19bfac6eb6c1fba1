// How a chart series looks, from its role in the core's chart table (curves.charts). Pure, and
// free of uPlot, so node can test it (tests/unit/pure.test.mjs).
import { COLOR } from './palette.js';

// How a series looks, from its role in the core's chart table: the law in the model colour, the
// PDE's read-outs in theirs, a reference line grey. The first series of a chart is solid, later
// ones thinner and dashed so that curves on top of each other both show.
export const ROLE_COLOR = { model: COLOR.model, pde: COLOR.pde, reference: COLOR.hertz };
export function seriesStyle(series, index) {
  const stroke = ROLE_COLOR[series.role];
  if (index === 0) return { stroke, width: 2 };
  return { stroke, width: 1.5, dash: series.role === 'reference' ? [6, 4] : [4, 3] };
}
