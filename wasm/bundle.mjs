// Build step of the npm package's JS (run by wasm/CMakeLists.txt):
//   node wasm/bundle.mjs <wasm/js dir> <dist dir>
// bundles wasm/js/index.js and the modules it imports into one minified
// dist/index.js — one request instead of twenty in a browser without a
// bundler, and about 8 KB gzipped instead of 20 KB of commented sources.
// The Emscripten glue (quatkit_*.mjs) stays a separate file, loaded on
// demand by the loader.  Without rolldown (the bundler Vite ships, a
// devDependency) the modules are copied as they are, which works the same.
import { copyFile, readdir, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';

const [jsDir, distDir] = process.argv.slice(2).map((p) => path.resolve(p));

// Our previous output (bundled or not); the glue and the wasm are .mjs / .wasm.
for (const f of await readdir(distDir)) if (f.endsWith('.js')) await rm(path.join(distDir, f));

let rolldown = null;
try {
  ({ rolldown } = await import('rolldown'));
} catch {
  console.warn('[quatkit] rolldown not found (npm install): copying the JS modules unbundled');
}

if (rolldown === null) {
  for (const f of await readdir(jsDir)) if (f.endsWith('.js')) await copyFile(path.join(jsDir, f), path.join(distDir, f));
} else {
  const bundle = await rolldown({
    input: path.join(jsDir, 'index.js'),
    external: [/quatkit_(simd|scalar)\.mjs$/, /^node:/],
    platform: 'neutral',
    logLevel: 'warn',
  });
  const { output } = await bundle.generate({
    format: 'esm',
    // keepNames: class names appear in messages ("got HeapArray") and stacks.
    minify: { compress: { keepNames: { function: true, class: true } }, mangle: { keepNames: true } },
    comments: false,
  });
  await bundle.close();
  if (output.length !== 1) throw new Error(`bundle: expected one chunk, got ${output.map((o) => o.fileName).join(', ')}`);
  await writeFile(path.join(distDir, 'index.js'), output[0].code);
}
