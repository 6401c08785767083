// `npm test`: installs what is missing, builds everything, runs every suite.
// `npm test -- wasm web` (or `npm run test:wasm`, …) runs only those stages,
// in this order:
//   native    (g++): Catch2 suite, header compile checks (C++17/20), CMake consumers
//   valgrind  that Catch2 build under memcheck (scripts/valgrind.mjs)
//   sanitize  (clang++): the Catch2 suite under ASan + UBSan
//   fuzz      (clang++, libFuzzer + ASan + UBSan): every target of tests/fuzz for
//             8 s from the committed seed corpus (longer: node scripts/fuzz.mjs --seconds 600)
//   wasm      (Emscripten): the npm package in dist/, its node:test suites (tests/wasm/)
//   bench     the benchmark programs build and answer correctly on a tiny N (tests/bench/; nothing is timed)
//   web       the playground built with Vite, driven in Debian's Chromium (tests/web/)
//   docs      the documentation site (npm run build:docs: fails on an undocumented symbol or a
//             broken link), every example of the d.ts and the headers run, the API lists
//             against the runtime and clang, the site crawled in Chromium (tests/docs/)
// A failed build stops the stages that need it (scripts/stages.mjs); the others still run.
import { ensureSystemPackages, nativePackages, hardeningPackages, wasmPackages, browserPackages, benchPackages, docsPackages } from './system-packages.mjs';
import { ensureNpmDependencies } from './npm-dependencies.mjs';
import { buildNative, testNative, run } from './native.mjs';
import { buildWasm } from './wasm.mjs';
import { buildFuzz, fuzz } from './fuzz.mjs';
import { valgrindSuite } from './valgrind.mjs';
import { runStages } from './stages.mjs';

const nodeTests = (...dirs) => () => run('node', ['--test', '--test-reporter=spec', ...dirs]);

/** @type {Record<string, import('./stages.mjs').Stage & { packages: string[] }>} */
const stages = {
  native: { packages: nativePackages, builds: ['native'], test: () => testNative('build/native') },
  valgrind: { packages: [...nativePackages, ...hardeningPackages], builds: ['native'], test: () => valgrindSuite() },
  sanitize: { packages: nativePackages, builds: ['sanitize'], test: () => testNative('build/sanitize') },
  fuzz: { packages: nativePackages, builds: ['fuzz'], test: () => fuzz({ seconds: 8, build: false }) },
  // tests/scripts: the orchestration itself (this runner's stage logic), beside the package's suites.
  wasm: { packages: [...nativePackages, ...wasmPackages, ...browserPackages], builds: ['wasm'], test: nodeTests('tests/wasm/', 'tests/scripts/') },
  // tests/bench builds build/bench itself; its JS side runs on dist/.
  bench: { packages: [...nativePackages, ...wasmPackages, ...benchPackages, ...browserPackages], builds: ['wasm'], test: nodeTests('tests/bench/') },
  web: { packages: [...nativePackages, ...wasmPackages, ...browserPackages], builds: ['wasm'], test: nodeTests('tests/web/') },
  docs: { packages: [...nativePackages, ...wasmPackages, ...browserPackages, ...docsPackages], builds: ['wasm', 'docs'], test: nodeTests('tests/docs/') },
};

const builds = {
  native: () => buildNative('native'),
  sanitize: () => buildNative('sanitize'),
  fuzz: buildFuzz,
  wasm: buildWasm,
  docs: async () => (await import('./docs/build.mjs')).buildDocs(),
};

const requested = process.argv.slice(2);
const unknown = requested.filter((name) => !(name in stages));
if (unknown.length > 0) {
  console.error(`[quatkit] unknown stage ${unknown.join(', ')}: the stages are ${Object.keys(stages).join(', ')} (npm test -- wasm web)`);
  process.exit(2);
}
// The given stages in the order above, or all of them.
const names = Object.keys(stages).filter((name) => requested.length === 0 || requested.includes(name));

const packages = [...new Set(names.flatMap((name) => stages[name].packages))];
ensureSystemPackages(packages, `the ${names.join(', ')} stage${names.length > 1 ? 's' : ''}`);
ensureNpmDependencies();

const failures = await runStages(names, stages, builds);
if (failures.length > 0) {
  console.error(`\n[quatkit] FAILED: ${failures.join(', ')}`);
  process.exit(1);
}
console.log(`\n[quatkit] passed: ${names.join(', ')}`);
