// The one static file server of the repository: `npm start` serves the
// playground with it, and the browser tests serve pages with it, so what the
// tests load is what a user is served.  node:http only, 127.0.0.1 only.
import { readFile, stat } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';

/** Content types by extension (.wasm must be application/wasm for streaming compilation). */
export const mimeTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
};

const typeOf = (pathname) => mimeTypes[path.extname(pathname).toLowerCase()] ?? 'application/octet-stream';

function handler(folder, files, requests, mounts) {
  const bases = [...Object.entries(mounts).map(([prefix, dir]) => [prefix, path.resolve(dir)]), ['/', path.resolve(folder)]].sort((a, b) => b[0].length - a[0].length);
  return async (req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { allow: 'GET, HEAD' }).end();
      return;
    }
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
    } catch {
      res.writeHead(400).end();
      return;
    }
    if (pathname.endsWith('/')) pathname += 'index.html';
    requests.push(pathname);
    const send = (body) => {
      res.writeHead(200, {
        'content-type': typeOf(pathname),
        'content-length': Buffer.byteLength(body),
        'cache-control': 'no-cache',
        'x-content-type-options': 'nosniff',
      });
      res.end(req.method === 'HEAD' ? undefined : body);
    };
    if (Object.hasOwn(files, pathname)) {
      send(files[pathname]);
      return;
    }
    // The folder mounted at the longest matching prefix (the playground's at /), as if it were a subfolder.
    if (Object.hasOwn(mounts, `${pathname}/`)) {
      res.writeHead(301, { location: `${pathname}/` }).end();
      return;
    }
    const [prefix, base] = bases.find(([p]) => pathname.startsWith(p));
    const file = path.join(base, pathname.slice(prefix.length - 1));
    if (file !== base && !file.startsWith(base + path.sep)) {
      res.writeHead(403).end();
      return;
    }
    try {
      if (!(await stat(file)).isFile()) throw new Error('not a file');
      send(await readFile(file));
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' }).end(`not found: ${pathname}\n`);
    }
  };
}

/**
 * Serves `folder` (and the in-memory `files`, keyed by URL path) on
 * 127.0.0.1 at `port` (0 = any free port), or with `tryNext` at the first
 * free port from `port` up.  `/` serves /index.html.  `mounts` serves other
 * folders under URL prefixes (`{ '/docs/': 'build/docs' }`; `/docs` redirects
 * to `/docs/`).  Resolves to
 * { url (ends with '/'), port, requests (every path asked for), close() }.
 * @param {string} folder
 * @param {{ port?: number, tryNext?: boolean, files?: Record<string, string | Uint8Array>, mounts?: Record<string, string> }} [options]
 */
export async function serveFolder(folder, { port = 0, tryNext = false, files = {}, mounts = {} } = {}) {
  const requests = [];
  const server = http.createServer(handler(folder, files, requests, mounts));
  for (let p = port; ; ++p) {
    try {
      await new Promise((resolve, reject) => {
        server.once('error', reject);
        server.listen(p, '127.0.0.1', () => {
          server.off('error', reject);
          resolve();
        });
      });
      break;
    } catch (error) {
      if (error.code !== 'EADDRINUSE' || !tryNext || port === 0 || p > port + 50) throw error;
    }
  }
  const actual = server.address().port;
  let closed = false;
  return {
    url: `http://localhost:${actual}/`,
    port: actual,
    requests,
    close() {
      if (closed) return Promise.resolve();
      closed = true;
      server.closeAllConnections?.();
      return new Promise((resolve) => server.close(() => resolve()));
    },
  };
}
