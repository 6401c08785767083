// `npm start`: builds what is missing or stale — the wasm package in dist/
// (Emscripten, scripts/wasm.mjs), the playground in build/web (Vite) and the
// documentation site in build/docs (scripts/docs/build.mjs) — then serves
// build/web on http://localhost:5173/ (or the next free port) with the
// documentation beside it at /docs/, and prints both URLs.  With nothing
// changed it only checks timestamps.
import path from 'node:path';
import { ensureNpmDependencies } from './npm-dependencies.mjs';
import { ensureDist, buildWeb, serveWeb, webOut, isStale } from './web.mjs';
import { exitOnBuildFailure, root } from './native.mjs';
import { ensureSystemPackages, docsPackages } from './system-packages.mjs';

ensureNpmDependencies();
await exitOnBuildFailure(ensureDist);
await buildWeb();
const { buildSite, docsOut, docsInputs } = await import('./docs/build.mjs');
if (isStale(path.join(docsOut, 'index.html'), docsInputs())) {
  ensureSystemPackages(docsPackages, 'the documentation site');
  console.log(`[quatkit] building the documentation into ${path.relative(root, docsOut)}/`);
  const { problems } = await buildSite();
  // Served anyway: the problems are for `npm test`, which fails on them.
  for (const p of problems) console.warn(`[quatkit] docs: ${p}`);
}
const port = Number(process.env.PORT) || 5173;
const { url } = await serveWeb({ port, mounts: { '/docs/': docsOut } });
console.log(`
[quatkit] the playground (${path.relative(root, webOut)}/) is served at

    ${url}

[quatkit] the documentation (${path.relative(root, docsOut)}/: the JavaScript and C++ references, the guides) at

    ${url}docs/

[quatkit] Ctrl-C to stop.`);
