// `npm start`: builds what is missing or stale — the wasm package in dist/
// (Emscripten, scripts/wasm.mjs) and the playground in build/web (Vite) —
// then serves build/web on http://localhost:5173/ (or the next free port)
// and prints the URL.  With nothing changed it only checks timestamps.
import path from 'node:path';
import { ensureNpmDependencies } from './npm-dependencies.mjs';
import { ensureDist, buildWeb, serveWeb, webOut } from './web.mjs';
import { exitOnBuildFailure, root } from './native.mjs';

ensureNpmDependencies();
await exitOnBuildFailure(ensureDist);
await buildWeb();
const port = Number(process.env.PORT) || 5173;
const { url } = await serveWeb({ port });
console.log(`
[quatkit] the playground (${path.relative(root, webOut)}/) is served at

    ${url}

[quatkit] Ctrl-C to stop.`);
