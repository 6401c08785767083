// Build step after each Emscripten link (run by wasm/CMakeLists.txt):
//   node wasm/minify_glue.mjs dist/quatkit_<flavour>.mjs
// Emscripten 3.1.6 without the Closure compiler (not in Debian) only strips
// the whitespace of its loader; oxc's minifier (rolldown's, a devDependency)
// also shortens its local names and folds its code: 10.4 → 8.3 KB gzipped.
// Lines are kept (one statement a line) so that an error thrown in the loader
// prints a line of it, not the whole file.  Without rolldown the file stays
// as Emscripten wrote it, which works the same.
import { readFile, writeFile } from 'node:fs/promises';
import path from 'node:path';

const file = path.resolve(process.argv[2]);
let minifySync = null;
try {
  ({ minifySync } = await import('rolldown/utils'));
} catch {
  console.warn(`[quatkit] rolldown not found (npm install): ${path.basename(file)} left as Emscripten wrote it`);
}
if (minifySync !== null) {
  const source = await readFile(file, 'utf8');
  const { code, errors } = minifySync(path.basename(file), source, {
    module: true,
    compress: true,
    mangle: { toplevel: true },
    codegen: { removeWhitespace: false },
  });
  if (errors.length > 0) throw new Error(`minify_glue: ${path.basename(file)}: ${errors.map((e) => e.message).join('; ')}`);
  await writeFile(file, code);
}
