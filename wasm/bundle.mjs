// Build step of the npm package's JS (run by wasm/CMakeLists.txt):
//   node wasm/bundle.mjs <wasm/js dir> <dist dir>
// bundles the package's two ES entries — index.js (ready on import) and
// create.js (`quatkit/create`, nothing loaded on import), which index.js
// imports — with the modules they import into dist/index.js and
// dist/create.js: two requests instead of twenty in a browser without a
// bundler.  Minified (compressed, local names shortened, class names kept)
// but not onto one line: an uncaught error prints its line of the bundle,
// which stays short; and each
// file has a source map (with the sources inside) that points the stack at
// wasm/js/*.js under `node --enable-source-maps` and in browser devtools.
// The Emscripten glue (quatkit_*.mjs) stays a separate file, loaded on
// demand by the loader.  Also writes dist/index.cjs, the CommonJS entry, with
// the names of the ES entry's exports.  Without rolldown (the bundler Vite
// ships, a devDependency) the modules are copied as they are, which works the
// same.
import { copyFile, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';

const [jsDir, distDir] = process.argv.slice(2).map((p) => path.resolve(p));

// Our previous output (bundled or not); the glue and the wasm are .mjs / .wasm.
for (const f of await readdir(distDir)) if (/\.(js|cjs|js\.map)$/.test(f)) await rm(path.join(distDir, f));

let rolldown = null;
try {
  ({ rolldown } = await import('rolldown'));
} catch {
  console.warn('[quatkit] rolldown not found (npm install): copying the JS modules unbundled');
}

let exportNames;
if (rolldown === null) {
  for (const f of await readdir(jsDir)) if (f.endsWith('.js')) await copyFile(path.join(jsDir, f), path.join(distDir, f));
  const entry = await readFile(path.join(jsDir, 'index.js'), 'utf8');
  exportNames = [...entry.matchAll(/^export const \{([^}]*)\}/gm)].flatMap((m) => m[1].replace(/\/\/.*$/gm, '').split(','));
  exportNames = [...exportNames.map((n) => n.trim()).filter(Boolean), 'QuatkitError', 'simdSupported'];
} else {
  // Two passes: create.js with everything it imports, then index.js with
  // ./create.js kept as an import (one copy of the API for both entries).
  const chunks = [];
  // index.js is the list of the API's names: mangled, each would be written
  // three times (destructured, renamed, exported) instead of twice.
  for (const [entry, external, mangle] of [
    ['create.js', [], { keepNames: { function: false, class: true } }],
    ['index.js', [/^\.\/create\.js$/], false],
  ]) {
    const bundle = await rolldown({
      input: path.join(jsDir, entry),
      external: [/quatkit_(simd|scalar)\.mjs$/, /^node:/, ...external],
      platform: 'neutral',
      logLevel: 'warn',
    });
    const { output } = await bundle.generate({
      format: 'esm',
      entryFileNames: entry,
      // keepNames: class names appear in messages ("got HeapArray"); the
      // other local names are shortened (0.5 KB gzipped; the source map
      // gives a stack its original names).
      minify: {
        compress: { keepNames: { function: false, class: true } },
        mangle,
        codegen: { removeWhitespace: false },
      },
      comments: false,
      sourcemap: true,
      // The map names the sources as wasm/js/<file>, relative to the repository.
      sourcemapPathTransform: (relative) => `../wasm/js/${path.basename(relative)}`,
    });
    await bundle.close();
    const made = output.filter((o) => o.type === 'chunk');
    if (made.length !== 1) throw new Error(`bundle: expected one chunk for ${entry}, got ${made.map((o) => o.fileName).join(', ')}`);
    for (const item of output) await writeFile(path.join(distDir, item.fileName), item.type === 'chunk' ? item.code : item.source);
    chunks.push(made[0]);
  }
  exportNames = chunks.find((o) => o.fileName === 'index.js').exports;
}

const commonJs = await readFile(path.join(jsDir, 'index.cjs'), 'utf8');
const esmOnly = exportNames.filter((n) => n !== 'default' && n !== 'createQuatkit').sort();
const marker = '/* export names */ []';
if (!commonJs.includes(marker)) throw new Error(`bundle: index.cjs has no \`${marker}\``);
await writeFile(path.join(distDir, 'index.cjs'), commonJs.replace(marker, JSON.stringify(esmOnly)));
