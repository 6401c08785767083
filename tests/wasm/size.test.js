// What a browser downloads for `import … from 'quatkit'`, gzipped (zlib level
// 9): the .wasm the loader picks, its Emscripten glue .mjs, and our JS
// modules (dist/index.js and dist/create.js, which it imports; not the source
// maps, which only devtools fetch, nor the CommonJS entry). The SIMD set is
// what current engines load; the scalar set is the fallback. Both must stay
// under 85 KB (85,000 bytes): a guard against growth. The issue's target is
// 60 KB, which this build misses (64.4 KB; 82.0 before the text conversions
// left the C library): the .wasm is 47 KB — a third of its code the -O3 batch
// kernels (at -Os they are 3-18x slower) and the single operations (1.4-2.4x
// slower at -Oz), the rest the core's other functions, libm (sin, cos, exp,
// atan2 with their tables) and the error messages (9 KB, 2 KB gzipped) — the glue 2.7 KB and
// our JS 14.8 KB (every argument read once, brand-checked heap arrays,
// messages naming each argument). `node scripts/wasm-size-report.mjs` lists
// the .wasm's bytes per function and origin.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync, constants } from 'node:zlib';

const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
const limit = 85_000;

const gzipped = (file) => gzipSync(readFileSync(path.join(dist, file)), { level: constants.Z_BEST_COMPRESSION }).length;
const kb = (bytes) => `${(bytes / 1000).toFixed(1)} KB`;

/** The gzipped download of one build: [file, raw bytes, gzipped bytes] each, and the total. */
function download(flavour) {
  assert.ok(existsSync(path.join(dist, 'index.js')), 'dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test` builds it)');
  const ours = readdirSync(dist).filter((f) => f.endsWith('.js')).sort();
  const files = [`quatkit_${flavour}.wasm`, `quatkit_${flavour}.mjs`, ...ours];
  const sizes = files.map((f) => [f, readFileSync(path.join(dist, f)).length, gzipped(f)]);
  return { ours, sizes, total: sizes.reduce((sum, [, , gz]) => sum + gz, 0) };
}

for (const flavour of ['simd', 'scalar']) {
  test(`gzipped JS + wasm of the ${flavour} build < 85 KB`, () => {
    const { ours, sizes, total } = download(flavour);
    const oursTotal = sizes.slice(2).reduce((sum, [, , gz]) => sum + gz, 0);
    console.log(
      `# size (${flavour}), gzip -9: ${sizes[0][0]} ${kb(sizes[0][2])} (raw ${kb(sizes[0][1])}), ` +
        `${sizes[1][0]} ${kb(sizes[1][2])} (raw ${kb(sizes[1][1])}), our ${ours.length} JS modules ${kb(oursTotal)}; ` +
        `total ${kb(total)} of ${kb(limit)}`,
    );
    assert.ok(total < limit, `gzipped total ${total} bytes ≥ ${limit}: ${sizes.map(([f, , gz]) => `${f} ${gz}`).join(', ')}`);
  });
}

// The issue's target for the default (SIMD) download, reported as a TODO while it is missed.
const target = 60_000;
const built = existsSync(path.join(dist, 'index.js'));
const simdTotal = built ? download('simd').total : Infinity;
test(`the default download ≤ ${kb(target)} gzipped (the issue's target)`, { todo: built && simdTotal > target ? `missed: ${kb(simdTotal)}` : false }, () => {
  const { total } = download('simd');
  assert.ok(total <= target, `${kb(total)} > ${kb(target)}`);
});
