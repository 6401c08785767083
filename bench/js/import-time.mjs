// How long `import 'quatkit'` takes until the API is usable, in Node, for the
// two ways an entry can be ready on import (README, "Ready on import"):
//   tla   the shipped entry (dist/index.js): top-level await on the async
//         WebAssembly.instantiate of the bytes read with fs/promises;
//   sync  a synchronous entry: readFileSync, new WebAssembly.Module and
//         new WebAssembly.Instance (what browsers refuse on the main thread
//         for a module over 4 KB), then the same API over the same module.
// Each is timed in a fresh Node process (`node bench/js/import-time.mjs`,
// after the wasm build); prints the median and range of 9 runs.
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const dist = new URL('../../dist/', import.meta.url);
const api = new URL('../../wasm/js/api.js', import.meta.url);
const surface = new URL('../../wasm/js/surface.js', import.meta.url);
const runs = 9;

const programs = {
  tla: `
const start = performance.now();
const { multiply } = await import(${JSON.stringify(new URL('index.js', dist).href)});
multiply({ w: 1, x: 0, y: 0, z: 0 }, { w: 1, x: 0, y: 0, z: 0 });
console.log(performance.now() - start);`,
  sync: `
import { readFileSync } from 'node:fs';
const start = performance.now();
const [{ default: createModule }, { createApi }, { createSurface }] = await Promise.all([
  import(${JSON.stringify(new URL('quatkit_simd.mjs', dist).href)}), import(${JSON.stringify(api.href)}), import(${JSON.stringify(surface.href)})]);
const module = new WebAssembly.Module(readFileSync(new URL('quatkit_simd.wasm', ${JSON.stringify(dist.href)})));
const emscripten = {
  instantiateWasm(imports, receive) {
    const instance = new WebAssembly.Instance(module, imports);
    receive(instance, module);
    return instance.exports;
  },
};
createModule(emscripten); // MODULARIZE fills in the object it is given, synchronously here
Object.assign(emscripten, createSurface(emscripten));
const { multiply } = createApi(emscripten, true);
multiply({ w: 1, x: 0, y: 0, z: 0 }, { w: 1, x: 0, y: 0, z: 0 });
console.log(performance.now() - start);`,
};

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
for (const [name, source] of Object.entries(programs)) {
  const times = [];
  for (let i = 0; i < runs; ++i) {
    const out = execFileSync(process.execPath, ['--input-type=module', '-e', source], { cwd: fileURLToPath(dist), encoding: 'utf8' });
    times.push(Number(out.trim()));
  }
  console.log(`${name}: median ${median(times).toFixed(1)} ms (min ${Math.min(...times).toFixed(1)}, max ${Math.max(...times).toFixed(1)}) over ${runs} fresh processes`);
}
