// `npm start`: builds what is missing and serves the playground.
// The playground (web/) and the wasm package it runs on arrive with issues
// #3 (wasm package) and #4 (playground); until then this builds and checks
// the native library, which is what exists.
import { ensureSystemPackages, nativePackages } from './system-packages.mjs';
import { buildNative } from './native.mjs';

ensureSystemPackages(nativePackages, 'the native build');
buildNative('native');
console.log(`
[quatkit] The C++ library is built (build/native).
[quatkit] The playground that \`npm start\` will serve on http://localhost:5173/ comes with
[quatkit] issue #4 ("The quatkit playground"), on top of the wasm package of issue #3.
[quatkit] Nothing to serve yet: web/ holds no page.`);
