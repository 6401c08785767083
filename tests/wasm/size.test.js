// What a browser downloads for `import … from 'quatkit'`, gzipped (zlib level
// 9): the .wasm the loader picks, its Emscripten glue .mjs, and our JS
// modules (dist/index.js and dist/create.js, which it imports; not the source
// maps, which only devtools fetch, nor the CommonJS entry) — and the same for
// each area entry, which the main download never fetches: `quatkit/rigid`
// (dist/rigid.js, quatkit_rigid_*.wasm / .mjs) and `quatkit/motion`
// (dist/motion.js, quatkit_motion_*.wasm / .mjs), each with its own guard. The SIMD set is
// what current engines load; the scalar set is the fallback. Both must stay
// under 62 KB (62,000 bytes): a guard against growth. The issue's target is
// 60 KB, which main meets: 59.8 KB (the float loops of conjugate, inverse,
// canonical and rotate_vectors_inverse in src/batch_kernels.cpp, 0.4 KB;
// 59.4 KB before; the batch kernels' -O3 copies of their
// scalar functions, src/scalar_functions_o3.cpp, 0.5 KB, and the SIMD
// normalize and staged slerp kernels, 1 KB, paid for by the batch
// exports' one out-of-line finiteness scan, −1.3 KB; 59.7 KB before; 66.5 before libm's sin,
// cos, atan2, exp and log became the engine's Math, wasm/src/js_math.c, the
// exports behind the JS fast paths were built for size and the bundles lost
// their whitespace, wasm/line_breaks.mjs; 82.0 before the text conversions
// left the C library): the .wasm is 40.1 KB — more than a third of its code
// the -O3 batch kernels (at -Os they are 3-18x slower) and the single
// operations still in wasm (1.4-2.4x slower at -Oz), the rest the core's
// other functions and the error messages (9 KB, 2 KB gzipped) — the glue 2.7
// KB and our JS 16.8 KB (every argument read once, brand-checked heap arrays,
// the single operations' arithmetic, slerp and nlerp transcribed for speed,
// messages naming each argument). `node scripts/wasm-size-report.mjs` lists
// the .wasm's bytes per function and origin.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync, constants } from 'node:zlib';

const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
const limit = 62_000;

const gzipped = (file) => gzipSync(readFileSync(path.join(dist, file)), { level: constants.Z_BEST_COMPRESSION }).length;
const kb = (bytes) => `${(bytes / 1000).toFixed(1)} KB`;

/**
 * The entries: their JS files and module, and the guard (measured + ~2.5 KB).
 * quatkit/rigid's .wasm holds the core's number formatting and parsing
 * (printf, strtod) for formatPose / parsePose, as the main one does.
 */
const entries = [
  { entry: 'quatkit', js: ['index.js', 'create.js'], module: 'quatkit', limit },
  { entry: 'quatkit/rigid', js: ['rigid.js'], module: 'quatkit_rigid', limit: 38_500 },
  { entry: 'quatkit/motion', js: ['motion.js'], module: 'quatkit_motion', limit: 35_500 },
];

/** The gzipped download of one entry's build: [file, raw bytes, gzipped bytes] each, and the total. */
function download({ js, module }, flavour) {
  assert.ok(existsSync(path.join(dist, 'index.js')), 'dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test` builds it)');
  const files = [`${module}_${flavour}.wasm`, `${module}_${flavour}.mjs`, ...js];
  const sizes = files.map((f) => [f, readFileSync(path.join(dist, f)).length, gzipped(f)]);
  return { ours: js, sizes, total: sizes.reduce((sum, [, , gz]) => sum + gz, 0) };
}

test('the main entry imports no file of the area entries (their modules are not in its download)', () => {
  for (const f of ['index.js', 'create.js']) {
    const text = readFileSync(path.join(dist, f), 'utf8');
    assert.doesNotMatch(text, /quatkit_(rigid|motion)|\.\/(rigid|motion)\.js/, `dist/${f} refers to an area entry's file`);
  }
});

for (const spec of entries) {
  for (const flavour of ['simd', 'scalar']) {
    test(`${spec.entry}: gzipped JS + wasm of the ${flavour} build < ${kb(spec.limit)}`, () => {
      const { ours, sizes, total } = download(spec, flavour);
      const oursTotal = sizes.slice(2).reduce((sum, [, , gz]) => sum + gz, 0);
      console.log(
        `# size of ${spec.entry} (${flavour}), gzip -9: ${sizes[0][0]} ${kb(sizes[0][2])} (raw ${kb(sizes[0][1])}), ` +
          `${sizes[1][0]} ${kb(sizes[1][2])} (raw ${kb(sizes[1][1])}), our ${ours.length} JS ${ours.length === 1 ? 'bundle' : 'bundles'} ${kb(oursTotal)}; ` +
          `total ${kb(total)} of ${kb(spec.limit)}`,
      );
      assert.ok(total < spec.limit, `gzipped total ${total} bytes ≥ ${spec.limit}: ${sizes.map(([f, , gz]) => `${f} ${gz}`).join(', ')}`);
    });
  }
}

// The issue's target for the default (SIMD) download: met, and held.
const target = 60_000;
test(`the default download ≤ ${kb(target)} gzipped (the issue's target)`, () => {
  const { total } = download(entries[0], 'simd');
  assert.ok(total <= target, `${kb(total)} > ${kb(target)}`);
});

test("the README's table of the entries' downloads gives the measured sizes (SIMD build, ±0.3 KB)", () => {
  const readme = readFileSync(fileURLToPath(new URL('../../README.md', import.meta.url)), 'utf8');
  for (const spec of entries) {
    const row = readme.split('\n').find((line) => line.startsWith(`| \`${spec.entry}\` |`));
    assert.ok(row, `README.md has a row for ${spec.entry}`);
    const stated = Number(row.match(/\| ([\d.]+) KB \|$/)?.[1]) * 1000;
    const { total } = download(spec, 'simd');
    assert.ok(Math.abs(stated - total) <= 300, `README.md says ${kb(stated)} for ${spec.entry}; measured ${kb(total)}`);
  }
});
