// A static server of the repository root that sends what a host would: gzip (level 9, as the
// bench counts the bytes) for text and wasm, over HTTP/1.1 with keep-alive. The bench's slow
// link (tests/bench/run.mjs) loads the page and the floor from it, so that the emulated link
// carries the bytes a user's does; the e2e harness's server (python's http.server) sends every
// file uncompressed, which is right for the tests and would weigh the wasm at its raw size here.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';
import { gzipSync } from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.png': 'image/png',
};
// Already compressed: sent as they are.
const STORED = new Set(['.woff2', '.png']);

/** Serves `root` on a free loopback port: `{ base, close() }`. */
export async function gzipServer(root) {
  const cache = new Map(); // path → { mtime, body, gzip }
  const server = createServer(async (req, res) => {
    try {
      const path = normalize(join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
      if (path !== root && !path.startsWith(root + sep)) throw Object.assign(new Error('outside'), { code: 'ENOENT' });
      const s = await stat(path);
      if (!s.isFile()) throw Object.assign(new Error('not a file'), { code: 'ENOENT' });
      let c = cache.get(path);
      if (!c || c.mtime !== s.mtimeMs) {
        const body = await readFile(path);
        c = { mtime: s.mtimeMs, body, gzip: STORED.has(extname(path)) ? null : gzipSync(body, { level: 9 }) };
        cache.set(path, c);
      }
      const gzip = c.gzip && /\bgzip\b/.test(req.headers['accept-encoding'] || '');
      const out = gzip ? c.gzip : c.body;
      res.writeHead(200, {
        'Content-Type': TYPES[extname(path)] || 'application/octet-stream',
        'Content-Length': out.length,
        'Cache-Control': 'no-cache',
        ...(gzip ? { 'Content-Encoding': 'gzip', Vary: 'Accept-Encoding' } : {}),
      });
      res.end(req.method === 'HEAD' ? undefined : out);
    } catch (e) {
      res.writeHead(e.code === 'ENOENT' || e.code === 'ENOTDIR' ? 404 : 500, { 'Content-Type': 'text/plain' });
      res.end(String(e.message));
    }
  });
  await new Promise((resolve, reject) => { server.once('error', reject); server.listen(0, '127.0.0.1', resolve); });
  return {
    base: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise(resolve => { server.closeAllConnections?.(); server.close(resolve); }),
  };
}
