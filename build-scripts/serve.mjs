// SPDX-License-Identifier: MIT
// serve.mjs: a tiny static file server for web/ (no dependencies; Node's http module).
//
//   node build-scripts/serve.mjs [port]      (PORT=... also works; 0 picks a free port)
//
// Also importable: `startServer({root, port, host, isolated})` resolves to {server, url}, used by the
// browser tests. Serves only files below root, with the MIME types the browser insists on for ES
// modules and streaming WebAssembly compilation, and the page's Content-Security-Policy. And, unless
// isolated is false, the headers that make the page cross-origin isolated, the condition for memory
// shared among threads: the solver's worker then shares its passes among the cores
// (web/solver/samba.js). The page takes nothing from another origin, so requiring that of every
// response costs nothing.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.webmanifest': 'application/manifest+json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
};

// The page runs its own scripts and module only: no inline script or style, no eval (the module
// needs 'wasm-unsafe-eval' to be compiled), nothing from another origin. web/index.html carries the
// same policy in a meta tag for static hosts that send no header; frame-ancestors works only as a
// header.
export const PAGE_POLICY =
  "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:; " +
  "connect-src 'self'; worker-src 'self'; manifest-src 'self'; base-uri 'none'; form-action 'none'";
export const CONTENT_SECURITY_POLICY = `${PAGE_POLICY}; frame-ancestors 'none'`;

export const WEB_ROOT = fileURLToPath(new URL('../web/', import.meta.url));

const ISOLATION_HEADERS = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

export function startServer({ root = WEB_ROOT, port = 8080, host = '127.0.0.1', isolated = true } = {}) {
  const rootPath = resolve(root);
  const server = createServer(async (request, response) => {
    try {
      const pathname = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
      let path = normalize(join(rootPath, pathname));
      if (path !== rootPath && !path.startsWith(rootPath + sep)) throw new Error('outside the root');
      if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
      const body = await readFile(path);
      response.writeHead(200, {
        'Content-Type': MIME_TYPES[extname(path)] ?? 'application/octet-stream',
        'Cache-Control': 'no-cache',
        'Content-Security-Policy': CONTENT_SECURITY_POLICY,
        'X-Content-Type-Options': 'nosniff',
        ...(isolated ? ISOLATION_HEADERS : {}),
      });
      response.end(request.method === 'HEAD' ? undefined : body);
    } catch {
      response.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
      response.end('not found\n');
    }
  });
  return new Promise((resolvePromise, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const { port: actualPort } = server.address();
      resolvePromise({ server, url: `http://${host}:${actualPort}/` });
    });
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const port = Number(process.argv[2] ?? process.env.PORT ?? 8080);
  const { url } = await startServer({ port });
  console.log(`SAMBA Studio is served at ${url}`);
}
