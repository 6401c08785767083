// The WebAssembly build: Emscripten (Debian's `emscripten` package, or a
// current emsdk on PATH) through CMake, into build/wasm; the npm package's
// files are assembled in dist/ (git-ignored build output).
import { existsSync } from 'node:fs';
import { cpus } from 'node:os';
import path from 'node:path';
import { root, runBuildStep } from './native.mjs';

// Debian's emscripten tools find acorn and friends only through NODE_PATH.
const env = { ...process.env, NODE_PATH: [process.env.NODE_PATH, '/usr/share/nodejs'].filter(Boolean).join(path.delimiter) };

export const wasmDist = path.join(root, 'dist');

/** Configures (first time only) and builds build/wasm into dist/; throws a BuildFailure when either fails. */
export function buildWasm() {
  const dir = path.join('build', 'wasm');
  if (!existsSync(path.join(root, dir, 'CMakeCache.txt'))) {
    runBuildStep('emcmake', ['cmake', '-S', '.', '-B', dir, '-DCMAKE_BUILD_TYPE=Release', `-DQUATKIT_WASM_DIST=${wasmDist}`], { env });
  }
  runBuildStep('cmake', ['--build', dir, '--parallel', String(Math.max(1, cpus().length))], { env });
  return wasmDist;
}
