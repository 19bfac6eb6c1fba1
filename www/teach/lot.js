// The batch (lot) number of the breaking test (issue 33 §5): a free text the printed report and
// the batch CSV give, as a tester's printout gives the batch number (Copley TBF 1000). It is the
// shell's own link key (`lot=`), no simulation state, so its rule lives here, in the batch panel's
// chunk, as lang= and stress= are read by the shell (the core writes what it is given into the
// CSV, www/teach/export.js); the first frame carries none of it.

/** The longest batch number kept (characters): a label, not a note. */
export const LOT_MAX_CHARS = 40;
/** The punctuation a batch number may have besides letters, digits and spaces ("L-2026/118",
 * "B#47.3", "Charge 12 (A)"). */
export const LOT_PUNCTUATION = '-_./#:()+';

const ALNUM = /^[A-Za-z0-9]$/;

/** `{ lot, cleaned }`: `given` as kept, trimmed, each run of white space one space, only ASCII
 * letters and digits (a code printed on labels and read by scanners), spaces and
 * LOT_PUNCTUATION, opening with a letter or digit (a spreadsheet reads a cell that opens with
 * = + - or @ as a formula: CSV injection), at most LOT_MAX_CHARS; `cleaned` when a character was
 * left out or the text cut (white space is tidied without a word). Pure. */
export function readLot(given) {
  let lot = '';
  let cleaned = false;
  let space = false;
  for (const c of String(given ?? '')) {
    if (/^\s$/u.test(c)) {
      space = lot !== '';
      continue;
    }
    if (!(ALNUM.test(c) || (lot !== '' && LOT_PUNCTUATION.includes(c)))) {
      cleaned = true;
      continue;
    }
    if (lot.length + (space ? 1 : 0) + 1 > LOT_MAX_CHARS) {
      cleaned = true;
      break;
    }
    lot += (space ? ' ' : '') + c;
    space = false;
  }
  return { lot, cleaned };
}

/** The arguments of the sentence that says what was kept of `given` (ui.batch_lot_cleaned):
 * what was given (its first 40 characters), the rule and `lot`. Pure. */
export function lotArgs(given, lot) {
  const shown = [...String(given ?? '').trim()];
  return {
    given: shown.length > 40 ? `${shown.slice(0, 40).join('')}…` : shown.join(''),
    max: String(LOT_MAX_CHARS),
    punctuation: LOT_PUNCTUATION,
    used: lot,
  };
}
