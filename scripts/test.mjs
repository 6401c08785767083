// `npm test`: installs what is missing, builds everything, runs every suite.
//   1. native (g++): Catch2 suite, header compile checks (C++17/20), CMake consumers
//   2. sanitize (clang++): the Catch2 suite under ASan + UBSan
//   3. wasm (Emscripten): the npm package in dist/, its node:test suites (tests/wasm/)
//   4. bench: the benchmark programs build and answer correctly on a tiny N (tests/bench/; nothing is timed)
//   5. web: the playground built with Vite, driven in Debian's Chromium (tests/web/)
import { ensureSystemPackages, nativePackages, wasmPackages, browserPackages, benchPackages } from './system-packages.mjs';
import { ensureNpmDependencies } from './npm-dependencies.mjs';
import { buildNative, testNative, run } from './native.mjs';
import { buildWasm } from './wasm.mjs';

ensureSystemPackages([...nativePackages, ...wasmPackages, ...browserPackages, ...benchPackages], 'the native, WebAssembly, benchmark and browser builds and tests');
ensureNpmDependencies();

const failures = [];
for (const name of ['native', 'sanitize']) {
  const dir = buildNative(name);
  if (testNative(dir) !== 0) failures.push(name);
}

buildWasm();
if (run('node', ['--test', '--test-reporter=spec', 'tests/wasm/']) !== 0) failures.push('wasm');
if (run('node', ['--test', '--test-reporter=spec', 'tests/bench/']) !== 0) failures.push('bench');
if (run('node', ['--test', '--test-reporter=spec', 'tests/web/']) !== 0) failures.push('web');

if (failures.length > 0) {
  console.error(`\n[quatkit] FAILED suites: ${failures.join(', ')}`);
  process.exit(1);
}
console.log('\n[quatkit] all suites passed');
