// What every entry's API object is made of (quatkit's api.js, and the area
// entries quatkit/rigid and quatkit/motion): the bridge to its module, its
// staging buffer, its HeapArrays, the batch runner over them, and the
// members every entry has — `build`, `heapBytes`, `allocF32`, `allocF64`,
// `HeapArray` — for its own module and heap.
import { createBridge } from './bridge.js';
import { createStaging } from './staging.js';
import { createHeapArrays } from './heap_arrays.js';
import { createBatchRunner } from './batch_runner.js';

/** The parts of one instance of entry `entry` over an instantiated `module`. */
export function createInstance(module, entry) {
  const bridge = createBridge(module);
  const staging = createStaging(module);
  const heapArrays = createHeapArrays(module, entry);
  const runner = createBatchRunner(bridge, staging, heapArrays);
  return {
    bridge,
    staging,
    heapArrays,
    runner,
    /** Which build is running: 'simd' or 'scalar', as the loaded binary says (whichever was asked for). */
    build: module.buildName() === 'simd' ? 'simd' : 'scalar',
    heap: {
      /** Bytes malloc'd in this module's wasm heap and not yet freed (emmalloc's count, headers included). */
      heapBytes: () => module.heapBytes(),
      allocF32: heapArrays.allocF32,
      allocF64: heapArrays.allocF64,
      HeapArray: heapArrays.HeapArray,
    },
  };
}

/**
 * The API object of an area entry: `build`, the area's functions
 * (`area(instance)` returns them) and the heap members, frozen.
 */
export function createAreaApi(module, entry, area) {
  const instance = createInstance(module, entry);
  return Object.freeze({ build: instance.build, ...area(instance), ...instance.heap });
}
