// `npm run build:wasm`: builds the WebAssembly package into dist/.
import { ensureSystemPackages, wasmPackages } from './system-packages.mjs';
import { buildWasm } from './wasm.mjs';
import { exitOnBuildFailure } from './native.mjs';

ensureSystemPackages(['cmake', 'make', ...wasmPackages], 'the WebAssembly build');
console.log(`[quatkit] package files in ${await exitOnBuildFailure(buildWasm)}`);
