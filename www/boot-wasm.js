// A classic script in index.html's head (not inline: the page's Content-Security-Policy allows
// scripts from its own origin only, tools/csp.mjs). Its wasm path is the document's, as
// tools/dist.mjs reads it to inline the module into the single file.
// The simulation's wasm starts compiling (off the main thread) while styles and modules load;
// www/main.js hands the compiled module to wasm-bindgen's init, or lets init fetch it itself.
window.__tabletSimWasm = typeof WebAssembly === 'object' && WebAssembly.compileStreaming
  ? WebAssembly.compileStreaming(fetch('www/pkg/tablet_crushing_lab_bg.wasm')).catch(() => null)
  : null;
