// The native build: configures a CMake build tree once, then builds
// incrementally.  Build trees live under build/, never in the sources.
import { existsSync, readFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { cpus } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const jobs = String(Math.max(1, cpus().length));

export function run(command, args, options = {}) {
  console.log(`\n[quatkit] $ ${command} ${args.join(' ')}`);
  const r = spawnSync(command, args, { stdio: 'inherit', cwd: root, ...options });
  if (r.error) throw r.error;
  return r.status ?? 1;
}

/**
 * A build step that failed.  The stage that needed it stops there: its tests
 * do not run on what an older build left behind (scripts/stages.mjs).
 */
export class BuildFailure extends Error {
  name = 'BuildFailure';
}

/** Runs one step of a build; throws a BuildFailure when it fails. */
export function runBuildStep(command, args, options) {
  const status = run(command, args, options);
  if (status !== 0) throw new BuildFailure(`build step failed (exit ${status}): ${command} ${args.join(' ')}`);
}

/** For a command line: runs `main`; a BuildFailure exits 1 with its message (the build's output is above it). */
export async function exitOnBuildFailure(main) {
  try {
    return await main();
  } catch (error) {
    if (!(error instanceof BuildFailure)) throw error;
    console.error(`[quatkit] ${error.message}`);
    process.exit(1);
  }
}

export function runOrExit(command, args, options) {
  const status = run(command, args, options);
  if (status !== 0) {
    console.error(`[quatkit] failed (exit ${status}): ${command} ${args.join(' ')}`);
    process.exit(status);
  }
}

/** The native build trees that `npm test` builds and tests. */
export const nativeBuilds = {
  // g++, optimized, warnings as errors: the main suite, compile checks, consumers.
  // (Tests are off in a plain configure, so users' installs compile nothing: turn them on.)
  native: ['-DCMAKE_BUILD_TYPE=RelWithDebInfo', '-DCMAKE_CXX_COMPILER=g++', '-DQUATKIT_BUILD_TESTS=ON'],
  // clang++ with AddressSanitizer + UndefinedBehaviorSanitizer: the same suite.
  sanitize: ['-DCMAKE_BUILD_TYPE=Debug', '-DCMAKE_CXX_COMPILER=clang++', '-DQUATKIT_BUILD_TESTS=ON', '-DQUATKIT_SANITIZE=ON'],
  // g++ -O3 -march=native: the benchmarks only (bench/; `npm run bench`, tests/bench/).
  bench: ['-DCMAKE_BUILD_TYPE=Release', '-DCMAKE_CXX_COMPILER=g++', '-DQUATKIT_BENCHMARKS=ON', '-DQUATKIT_BUILD_TESTS=OFF', '-DQUATKIT_INSTALL=OFF'],
};

// True when the CMake cache of `dir` already holds every -DNAME=VALUE of `flags`
// (a tree configured by hand without, say, -DQUATKIT_BUILD_TESTS=ON is configured again).
function configuredWith(dir, flags) {
  const cache = path.join(root, dir, 'CMakeCache.txt');
  if (!existsSync(cache)) return false;
  const text = readFileSync(cache, 'utf8');
  return flags.every((flag) => {
    const [, name, value] = /^-D([^=:]+)(?::[A-Z]+)?=(.*)$/.exec(flag);
    if (name === 'CMAKE_CXX_COMPILER') return true;  // cached as a resolved path; changing it needs a fresh tree anyway
    return new RegExp(`^${name}:[A-Z]+=(.*)$`, 'm').exec(text)?.[1] === value;
  });
}

/** Configures (first time, or when the cache lacks one of its flags) and builds build/<name>; throws a BuildFailure when either fails. */
export function buildNative(name) {
  const dir = path.join('build', name);
  if (!configuredWith(dir, nativeBuilds[name])) {
    runBuildStep('cmake', ['-S', '.', '-B', dir, ...nativeBuilds[name]]);
  }
  runBuildStep('cmake', ['--build', dir, '--parallel', jobs]);
  return dir;
}

export function testNative(dir) {
  return run('ctest', ['--test-dir', dir, '--output-on-failure', '--parallel', jobs]);
}
