#!/usr/bin/env node
// A static file server for the viewer (docs/viewer.md): the repository root
// at /, and any folder mounted under a prefix (the viewer test mounts its
// models at /models/). GET only, no listing; bound to 127.0.0.1.
// usage: node tools/serve.mjs [--port N]   (then open
//        http://127.0.0.1:N/viewer/?model=/path/under/root/seat.glb)
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.json': 'application/json', '.glb': 'model/gltf-binary', '.png': 'image/png',
  '.wasm': 'application/wasm',
};

// mounts: { '/': folder, '/models/': folder, ... }; port 0 picks a free one.
export function serve(mounts, port = 0) {
  const prefixes = Object.keys(mounts).sort((a, b) => b.length - a.length);
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    const prefix = prefixes.find((p) => path.startsWith(p));
    const root = resolve(mounts[prefix]);
    let file = normalize(join(root, path.slice(prefix.length)));
    if (request.method !== 'GET' || (file !== root && !file.startsWith(root + sep))) {
      response.writeHead(403).end();
      return;
    }
    if (path.endsWith('/')) file = join(file, 'index.html');
    try {
      const body = await readFile(file);
      response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  return new Promise((done, fail) => {
    server.once('error', fail);
    server.listen(port, '127.0.0.1', () => {
      const url = `http://127.0.0.1:${server.address().port}`;
      done({ url, close: () => new Promise((closed) => server.close(closed)) });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const at = process.argv.indexOf('--port');
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const { url } = await serve({ '/': root }, at > 0 ? Number(process.argv[at + 1]) : 8000);
  console.log(`serving ${root} at ${url}/viewer/ (Ctrl-C stops)`);
}
