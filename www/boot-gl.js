// A classic script at the end of index.html's body (not inline: the page's
// Content-Security-Policy allows scripts from its own origin only, tools/csp.mjs).
// The WebGL context and its extensions are set up here, before the first paint, while the GPU
// process is idle: set up later, each of their synchronous calls waits behind the compositor
// painting this page (the first tablet frame ~40 ms sooner in SwiftShader: README, Performance).
// The drawing buffer gets its final size first (a reallocation costs tens of ms); www/main.js
// keeps it sized, and the renderer (src/web/renderer.rs) asks for this very context. Its
// attributes and the background are the canvas's data attributes, which the renderer reads
// too (preserveDrawingBuffer keeps the last frame for screenshots and the PNG export). Any
// failure leaves it all to the renderer.
(() => {
  try {
    // embed= as www/shellkeys.js toggle() reads it (1, true, on, yes).
    if (['1', 'true', 'on', 'yes'].includes((new URLSearchParams(location.search).get('embed') || '').trim())) document.body.classList.add('embed');
    const canvas = document.getElementById('view');
    const box = canvas.parentElement;
    const b = box.getBoundingClientRect();
    const cs = getComputedStyle(box);
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round((b.width - parseFloat(cs.borderLeftWidth) - parseFloat(cs.borderRightWidth)) * dpr));
    canvas.height = Math.max(1, Math.round((b.height - parseFloat(cs.borderTopWidth) - parseFloat(cs.borderBottomWidth)) * dpr));
    const gl = canvas.getContext('webgl2', JSON.parse(canvas.dataset.contextAttributes));
    if (!gl) return;
    // A context lost before www/main.js listens can still be restored.
    canvas.addEventListener('webglcontextlost', e => e.preventDefault());
    // three-d's GL layer (glow) enables the extensions it knows (these and more): enabled now,
    // they are cached.
    for (const name of gl.getSupportedExtensions() || []) gl.getExtension(name);
    // The view's background (the renderer's clear colour), not an opaque black box, until the
    // wasm draws the tablet.
    gl.clearColor(...canvas.dataset.background.split(' ').map(Number), 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    canvas.dataset.context = 'early';
  } catch { /* the renderer creates the context itself */ }
})();
