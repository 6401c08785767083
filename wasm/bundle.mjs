// Build step of the npm package's JS (run by wasm/CMakeLists.txt):
//   node wasm/bundle.mjs <wasm/js dir> <dist dir>
// bundles each ES entry of the package (`entries` below) with the modules it
// imports into one file of dist/: index.js (ready on import) and create.js
// (`quatkit/create`, nothing loaded on import), which index.js imports; and
// the area entries rigid.js (`quatkit/rigid`) and motion.js
// (`quatkit/motion`), each ready on import with its own WebAssembly module
// and its own copy of the boundary modules (validate.js, heap_arrays.js,
// errors.js, …: an area entry loads nothing of the main one).  One request per
// entry instead of twenty in a browser without a bundler.  Minified
// (compressed, local names shortened, class names kept, no whitespace: 1.8 KB
// gzipped less) but not onto one line: an uncaught error prints its line of
// the bundle, so line_breaks.mjs breaks the lines at statements, declarators
// and properties, where a break cannot change the code; and each file has a source map
// (with the sources inside) that points the stack at wasm/js/*.js under
// `node --enable-source-maps` and in browser devtools.  The Emscripten glue
// (quatkit*_*.mjs) stays a separate file, loaded on demand by the loader.
// Also writes each entry's CommonJS form (dist/index.cjs, rigid.cjs,
// motion.cjs, from the template wasm/js/index.cjs) with the names of its ES
// exports.  Without rolldown (the bundler Vite ships, a devDependency) the
// modules are copied as they are, which works the same for the main entry
// (the area entries are then their unbundled sources, copied under their
// dist names).
import { copyFile, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';

import { breakLines } from './line_breaks.mjs';

const [jsDir, distDir] = process.argv.slice(2).map((p) => path.resolve(p));

/**
 * The ES entries, bundled in this order.  `external`: imports kept as
 * imports (index.js keeps ./create.js: one copy of the API for both main
 * entries).  `mangle`: index.js is the list of the API's names — mangled,
 * each would be written three times (destructured, renamed, exported)
 * instead of twice — and nothing else.  `commonJs`: the CommonJS form.
 */
const entries = [
  { source: 'create.js', file: 'create.js', external: [], mangle: { keepNames: { function: false, class: true } } },
  {
    source: 'index.js', file: 'index.js', external: [/^\.\/create\.js$/], mangle: false,
    commonJs: { file: 'index.cjs', entry: 'quatkit', factory: 'createQuatkit', module: './create.js' },
  },
  {
    source: 'rigid_entry.js', file: 'rigid.js', external: [], mangle: { keepNames: { function: false, class: true } },
    commonJs: { file: 'rigid.cjs', entry: 'quatkit/rigid', factory: 'createRigid', module: './rigid.js' },
  },
  {
    source: 'motion_entry.js', file: 'motion.js', external: [], mangle: { keepNames: { function: false, class: true } },
    commonJs: { file: 'motion.cjs', entry: 'quatkit/motion', factory: 'createMotion', module: './motion.js' },
  },
];

// Our previous output (bundled or not); the glue and the wasm are .mjs / .wasm.
for (const f of await readdir(distDir)) if (/\.(js|cjs|js\.map)$/.test(f)) await rm(path.join(distDir, f));

let rolldown = null;
try {
  ({ rolldown } = await import('rolldown'));
} catch {
  console.warn('[quatkit] rolldown not found (npm install): copying the JS modules unbundled');
}

/** The names `source` (an entry of wasm/js) exports, read from its text (the unbundled case). */
async function exportNamesOf(source) {
  const text = await readFile(path.join(jsDir, source), 'utf8');
  const destructured = [...text.matchAll(/^export const \{([^}]*)\}/gm)].flatMap((m) => m[1].replace(/\/\/.*$/gm, '').split(','));
  const direct = [...text.matchAll(/^export (?:const|function|class) (\w+)/gm)].map((m) => m[1]);
  const reexported = [...text.matchAll(/^export \{([^}]*)\}/gm)].flatMap((m) => m[1].split(',').map((n) => n.trim().split(/\s+as\s+/).pop()));
  return [...destructured, ...direct, ...reexported].map((n) => n.trim()).filter(Boolean);
}

const exportNames = new Map();
if (rolldown === null) {
  for (const f of await readdir(jsDir)) if (f.endsWith('.js')) await copyFile(path.join(jsDir, f), path.join(distDir, f));
  for (const { source, file } of entries) {
    if (source !== file) await copyFile(path.join(jsDir, source), path.join(distDir, file));
    exportNames.set(file, await exportNamesOf(source));
  }
} else {
  for (const { source, file, external, mangle } of entries) {
    const bundle = await rolldown({
      input: path.join(jsDir, source),
      external: [/quatkit(_\w+)?_(simd|scalar)\.mjs$/, /^node:/, ...external],
      platform: 'neutral',
      logLevel: 'warn',
    });
    const { output } = await bundle.generate({
      format: 'esm',
      entryFileNames: file,
      // keepNames: class names appear in messages ("got HeapArray"); the
      // other local names are shortened (0.5 KB gzipped; the source map
      // gives a stack its original names).
      minify: {
        compress: { keepNames: { function: false, class: true } },
        mangle,
        codegen: { removeWhitespace: true },
      },
      comments: false,
      sourcemap: true,
      // The map names the sources as wasm/js/<file>, relative to the repository.
      sourcemapPathTransform: (relative) => `../wasm/js/${path.basename(relative)}`,
    });
    await bundle.close();
    const made = output.filter((o) => o.type === 'chunk');
    if (made.length !== 1) throw new Error(`bundle: expected one chunk for ${source}, got ${made.map((o) => o.fileName).join(', ')}`);
    // One line without whitespace, then a line per statement (line_breaks.mjs).
    const mapAsset = output.find((o) => o.type === 'asset' && o.fileName === `${file}.map`);
    if (mapAsset === undefined) throw new Error(`bundle: no source map for ${file}`);
    const broken = breakLines(made[0].code, JSON.parse(String(mapAsset.source)));
    for (const item of output) {
      const text = item === made[0] ? broken.code : item === mapAsset ? JSON.stringify(broken.map) : item.type === 'chunk' ? item.code : item.source;
      await writeFile(path.join(distDir, item.fileName), text);
    }
    exportNames.set(file, made[0].exports);
  }
}

const template = await readFile(path.join(jsDir, 'index.cjs'), 'utf8');
/** Replaces the marked value `marker` of the template (it must be there). */
function fill(text, marker, value) {
  if (!text.includes(marker)) throw new Error(`bundle: index.cjs has no \`${marker}\``);
  return text.replace(marker, value);
}
for (const { file, commonJs } of entries) {
  if (commonJs === undefined) continue;
  const esmOnly = exportNames.get(file).filter((n) => n !== 'default' && n !== commonJs.factory).sort();
  let text = fill(template, '/* export names */ []', JSON.stringify(esmOnly));
  text = fill(text, "/* entry */ 'quatkit'", JSON.stringify(commonJs.entry).replaceAll('"', "'"));
  text = fill(text, "/* factory */ 'createQuatkit'", `'${commonJs.factory}'`);
  text = fill(text, "/* module */ './create.js'", `'${commonJs.module}'`);
  await writeFile(path.join(distDir, commonJs.file), text);
}
