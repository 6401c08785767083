// Run by boundary.test.js as `node --expose-gc ownership_child.mjs`: the
// idioms users write that keep a HeapArray's view and drop the HeapArray.
// For each, the view is filled with a pattern, the garbage collector and the
// FinalizationRegistry are given every chance to run, the heap is churned
// with new arrays written full of -1, and the view must still hold its
// pattern, its block still allocated.  Then the view is dropped too and the
// block must be freed (the control: it shows that collection did run).
// Prints one JSON line: {idiom: {length, kept, bytes, intact, freedAfterDrop}}.
import { createQuatkit } from 'quatkit';

const qk = await createQuatkit({});
// Grown once up front, so that the churn below never grows the memory: a view
// taken before a growth is detached (length 0) and would show nothing.
qk.allocF64(8 << 20).dispose();
const settle = async () => {
  for (let i = 0; i < 6; ++i) {
    globalThis.gc();
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
};
const n = 1 << 15; // 32,768 scalars: 256 KiB in f64

/** Each idiom returns the one thing the user keeps: a view. */
const idioms = {
  'qk.allocF64(n).array': () => qk.allocF64(n).array,
  'qk.allocF32(n).array': () => qk.allocF32(n).array,
  'a subarray of .array': () => qk.allocF64(n).array.subarray(4, n - 4),
  'a subarray of a subarray': () => qk.allocF64(n).array.subarray(4).subarray(0, n - 8),
  '.array of the HeapArray a batch function returned': () => {
    const h = qk.allocF64(n);
    h.array.fill(0.5);
    const view = qk.normalizeArray(h).array;
    h.dispose();
    return view;
  },
  'the view re-made after memory growth': () => {
    const h = qk.allocF64(n);
    const before = h.array;
    const big = qk.allocF64(32 << 20); // 256 MiB: the memory grows, `before` is detached
    big.dispose();
    if (before.length !== 0) throw new Error('the memory did not grow');
    return h.array;
  },
};

const pattern = (i) => (i % 251) + 0.25;
const results = {};
for (const [idiom, make] of Object.entries(idioms)) {
  await settle();
  const base = qk.heapBytes();
  let view = make();
  const length = view.length;
  for (let i = 0; i < view.length; ++i) view[i] = pattern(i);
  await settle();
  const kept = qk.heapBytes() - base;
  // Churn: blocks of the same size, written through, then dropped and collected.
  for (let k = 0; k < 16; ++k) qk.allocF64(n).array.fill(-1);
  await settle();
  for (let k = 0; k < 16; ++k) qk.allocF32(n).array.fill(-1);
  const stillKept = qk.heapBytes() - base;
  let intact = view.length === length;
  for (let i = 0; i < view.length && intact; ++i) intact = view[i] === pattern(i);
  const bytes = view.byteLength;
  view = null;
  await settle();
  results[idiom] = { length, kept: Math.min(kept, stillKept), bytes, intact, freedAfterDrop: qk.heapBytes() - base < bytes };
}
console.log(JSON.stringify(results));
