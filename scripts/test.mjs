// `npm test`: installs what is missing, builds everything, runs every suite.
//   1. native (g++): Catch2 suite, header compile checks (C++17/20), CMake consumers
//   2. sanitize (clang++): the Catch2 suite under ASan + UBSan
// Later layers (wasm package, playground) add their suites here.
import { ensureSystemPackages, nativePackages } from './system-packages.mjs';
import { buildNative, testNative } from './native.mjs';

ensureSystemPackages(nativePackages, 'the native build and tests');

const failures = [];
for (const name of ['native', 'sanitize']) {
  const dir = buildNative(name);
  if (testNative(dir) !== 0) failures.push(name);
}

if (failures.length > 0) {
  console.error(`\n[quatkit] FAILED suites: ${failures.join(', ')}`);
  process.exit(1);
}
console.log('\n[quatkit] all suites passed');
