// `npm test`: installs what is missing, builds everything, runs every suite.
//   1. native (g++): Catch2 suite, header compile checks (C++17/20), CMake consumers
//   2. valgrind: that Catch2 build under memcheck (scripts/valgrind.mjs)
//   3. sanitize (clang++): the Catch2 suite under ASan + UBSan
//   4. fuzz (clang++, libFuzzer + ASan + UBSan): every target of tests/fuzz for
//      8 s from the committed seed corpus (longer: node scripts/fuzz.mjs --seconds 600)
//   5. wasm (Emscripten): the npm package in dist/, its node:test suites (tests/wasm/)
//   6. bench: the benchmark programs build and answer correctly on a tiny N (tests/bench/; nothing is timed)
//   7. web: the playground built with Vite, driven in Debian's Chromium (tests/web/)
import { ensureSystemPackages, nativePackages, hardeningPackages, wasmPackages, browserPackages, benchPackages } from './system-packages.mjs';
import { ensureNpmDependencies } from './npm-dependencies.mjs';
import { buildNative, testNative, run } from './native.mjs';
import { buildWasm } from './wasm.mjs';
import { fuzz } from './fuzz.mjs';
import { valgrindSuite } from './valgrind.mjs';

ensureSystemPackages([...nativePackages, ...hardeningPackages, ...wasmPackages, ...browserPackages, ...benchPackages], 'the native, hardening, WebAssembly, benchmark and browser builds and tests');
ensureNpmDependencies();

const failures = [];
for (const name of ['native', 'sanitize']) {
  const dir = buildNative(name);
  if (testNative(dir) !== 0) failures.push(name);
  if (name === 'native' && (await valgrindSuite()) !== 0) failures.push('valgrind');
}
if (fuzz({ seconds: 8 }) !== 0) failures.push('fuzz');

buildWasm();
if (run('node', ['--test', '--test-reporter=spec', 'tests/wasm/']) !== 0) failures.push('wasm');
if (run('node', ['--test', '--test-reporter=spec', 'tests/bench/']) !== 0) failures.push('bench');
if (run('node', ['--test', '--test-reporter=spec', 'tests/web/']) !== 0) failures.push('web');

if (failures.length > 0) {
  console.error(`\n[quatkit] FAILED suites: ${failures.join(', ')}`);
  process.exit(1);
}
console.log('\n[quatkit] all suites passed');
