// Makes sure the Debian packages a step needs are installed: installs them
// with apt-get when running as root, otherwise prints the exact command and
// stops.  Used by `npm test` and `npm start`.
import { execFileSync, spawnSync } from 'node:child_process';

function installed(pkg) {
  const r = spawnSync('dpkg-query', ['-W', '-f=${Status}', pkg], { encoding: 'utf8' });
  return r.status === 0 && r.stdout.includes('install ok installed');
}

/** Ensures every package in `packages` is installed; exits the process with a message if it cannot. */
export function ensureSystemPackages(packages, why) {
  if (spawnSync('dpkg-query', ['--version']).status !== 0) {
    console.warn(`[quatkit] not a Debian-based system: make sure these are installed: ${packages.join(' ')}`);
    return;
  }
  const missing = packages.filter((p) => !installed(p));
  if (missing.length === 0) return;
  const command = `apt-get update && apt-get install -y --no-install-recommends ${missing.join(' ')}`;
  if (process.getuid && process.getuid() === 0) {
    console.log(`[quatkit] installing ${missing.join(', ')} (${why})`);
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    execFileSync('apt-get', ['update'], { stdio: 'inherit', env });
    execFileSync('apt-get', ['install', '-y', '--no-install-recommends', ...missing], { stdio: 'inherit', env });
    return;
  }
  console.error(`[quatkit] missing system packages for ${why}: ${missing.join(', ')}\n` +
    `Run this, then run the npm command again:\n\n  sudo sh -c '${command}'\n`);
  process.exit(1);
}

/** Debian packages for the native build and its test suites (Eigen and GLM: the interop adapters' tests). */
export const nativePackages = ['cmake', 'make', 'g++', 'clang', 'libclang-rt-14-dev', 'catch2', 'pkg-config', 'libeigen3-dev', 'libglm-dev'];

/** Debian packages for the hardening stages: valgrind memcheck (libFuzzer comes with clang's libclang-rt-14-dev). */
export const hardeningPackages = ['valgrind'];

/** Debian packages for the WebAssembly build (Emscripten 3.1.6 with clang 14 on Debian 12). */
export const wasmPackages = ['emscripten'];

/** Debian packages for the browser tests (playwright-core drives Debian's Chromium). */
export const browserPackages = ['chromium'];

/** Debian packages for the native benchmarks (`npm run bench`, and their build check in `npm test`). */
export const benchPackages = ['libbenchmark-dev', 'libeigen3-dev', 'libglm-dev'];

/** Debian packages for the documentation site (`npm run build:docs`): Doxygen for the C++ reference, clang for the list of what quatkit.hpp exports, g++ for the C++ examples. */
export const docsPackages = ['doxygen', 'clang', 'g++'];
