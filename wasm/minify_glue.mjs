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
/**
 * Emscripten 3.1.x writes one lazy wrapper per export (`var _qk_add =
 * Module["_qk_add"] = function() { return (_qk_add = Module["_qk_add"] =
 * Module["asm"]["f"]).apply(null, arguments); };`, whitespace stripped).  For
 * our exports (`_qk_…`, which the glue itself never calls) one loop over a
 * table of [name, wasm export] does the same: 0.6 KB gzipped.  Other
 * Emscripten versions write other wrappers, which are left as they are; so
 * is everything if one of the names is still used elsewhere in the glue.
 */
function compactExportWrappers(source) {
  const wrapper =
    /(?:\/\*\*[^*]*\*\/\s*)?var (_qk_\w+)\s*=\s*Module\["\1"\]\s*=\s*function\s*\(\)\s*\{\s*return\s*\(\1\s*=\s*Module\["\1"\]\s*=\s*Module\["asm"\]\["(\w+)"\]\)\.apply\(null,\s*arguments\)\s*;?\s*\}\s*;\s*/g;
  const table = [];
  const rest = source.replace(wrapper, (_, name, exported) => {
    table.push([name, exported]);
    return '';
  });
  if (table.length === 0 || table.some(([name]) => new RegExp(`\\b${name}\\b`).test(rest))) return source;
  const at = rest.search(/var _malloc\s*=/);
  if (at < 0) return source;
  const loop = `for(const[name,exported]of ${JSON.stringify(table)})Module[name]=function(){return(Module[name]=Module["asm"][exported]).apply(null,arguments)};`;
  return rest.slice(0, at) + loop + rest.slice(at);
}

const original = await readFile(file, 'utf8');
const compacted = compactExportWrappers(original);
if (minifySync === null) {
  if (compacted !== original) await writeFile(file, compacted);
} else {
  const source = compacted;
  const { code, errors } = minifySync(path.basename(file), source, {
    module: true,
    compress: true,
    mangle: { toplevel: true },
    codegen: { removeWhitespace: false },
  });
  if (errors.length > 0) throw new Error(`minify_glue: ${path.basename(file)}: ${errors.map((e) => e.message).join('; ')}`);
  await writeFile(file, code);
}
