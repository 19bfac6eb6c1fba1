// DOM helpers shared by the shell and the teaching layer. Nothing here runs at import: node can
// load the module (tests/unit) without a document.

export const $ = id => document.getElementById(id);

/** An element with attributes (set as attributes, never as HTML) and an optional text. */
export function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// Writes that skip unchanged values: a drag changes a few texts per frame, and each write, even
// of the same text, costs a style recalculation and a repaint.
export const setText = (node, text) => { if (node.textContent !== text) node.textContent = text; };
export const setProp = (node, name, value) => { if (node[name] !== value) node[name] = value; };
export const setAttr = (node, name, value) => { if (node.getAttribute(name) !== value) node.setAttribute(name, value); };
/** The `hidden` attribute, for any element: MathML's <math> has no `hidden` property. */
export const setHidden = (node, hidden) => { if (node.hasAttribute('hidden') !== hidden) node.toggleAttribute('hidden', hidden); };

/** Saves `blob` as `name` through a temporary link. */
export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}
