// The link key lock= as the Embed builder (www/builder.js) shows it while an author writes one:
// the keys a locked key locks with it, read off the parameter rows (lab.schema().params[].locks,
// from the Rust preset table: a material value locks the preset and shape, the preset locks the
// shape and the material values, the shape the preset, F and unload each other). The page's own
// lock is the core's (lab.guard(), src/session/guard.rs), which refuses a locked key's change on
// every path. Pure: tests/unit/lock.test.mjs.

/** Resolves the link's list against the parameter rows (lab.schema().params):
 * `{ keys: Set, why: Map(key → the locked key that implies it), unknown: [names], reloads: Set,
 * crush: Set (the rows a played crush sets), forceLocked: whether one of them is locked }`. */
export function resolveLock(names, rows) {
  const byKey = new Map(rows.map(r => [r.key, r]));
  const list = names || [];
  const unknown = [...new Set(list.filter(n => !byKey.has(n)))];
  const direct = [...new Set(list.filter(n => byKey.has(n)))];
  const why = new Map();
  for (const k of direct) {
    for (const m of byKey.get(k).locks || []) if (byKey.has(m) && !direct.includes(m) && !why.has(m)) why.set(m, k);
  }
  const reloads = new Set(rows.filter(r => r.reloads_material).map(r => r.key));
  const keys = new Set([...direct, ...why.keys()]);
  const crush = new Set(rows.filter(r => r.force).map(r => r.key));
  return { keys, why, unknown, reloads, crush, forceLocked: [...crush].some(k => keys.has(k)) };
}
