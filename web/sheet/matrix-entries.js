// The nine entries of the sheet's M_q (§6) as the sheet writes them, to be
// typeset with the letters (s, x, y, z) and again with the numbers; their
// values are quatkit's toMat3 (column-major: entry (r, c) at c·3 + r).
import { mi, mo, mn, row, sup, slot, put } from './mathml.js';

// [sign, factor, factor] (a product 2·a·b) or [1] (the 1 of the diagonal)
const spec = [
  [0, 0, [[1], [-1, 'y', 'y'], [-1, 'z', 'z']]],
  [1, 0, [[1, 'x', 'y'], [1, 'w', 'z']]],
  [2, 0, [[1, 'x', 'z'], [-1, 'w', 'y']]],
  [0, 1, [[1, 'x', 'y'], [-1, 'w', 'z']]],
  [1, 1, [[1], [-1, 'x', 'x'], [-1, 'z', 'z']]],
  [2, 1, [[1, 'y', 'z'], [1, 'w', 'x']]],
  [0, 2, [[1, 'x', 'z'], [1, 'w', 'y']]],
  [1, 2, [[1, 'y', 'z'], [-1, 'w', 'x']]],
  [2, 2, [[1], [-1, 'x', 'x'], [-1, 'y', 'y']]],
];
const letter = (c) => (c === 'w' ? 's' : c);

/** The terms of one entry, each factor made by `factor(component)`. */
function terms(list, factor, square) {
  const out = [];
  list.forEach(([sign, a, b], k) => {
    if (k > 0 || sign < 0) out.push(mo(sign < 0 ? '−' : '+'));
    if (a === undefined) out.push(mn('1'));
    else if (a === b) out.push(mn('2'), square(factor(a)));
    else out.push(mn('2'), factor(a), factor(b));
  });
  return out;
}

export function matrixEntries() {
  return spec.map(([r, c, list]) => ({
    r,
    c,
    components: list.flatMap(([, a, b]) => (a === undefined ? [] : [a, b])),
    symbolic: () => terms(list, (x) => mi(letter(x)), (x) => sup(x, mn('2'))),
    /** The same formula with a slot for each letter; `set(q)` writes q's components there. */
    factorSlots(prefix) {
      const slots = [];
      const factor = (x) => {
        const s = slot(`${prefix}-${slots.length}`);
        slots.push([s, x]);
        return row(mo('('), s, mo(')'));
      };
      const nodes = terms(list, factor, (x) => sup(x, mn('2')));
      return { nodes, set: (q) => slots.forEach(([s, x]) => put(s, q[x])) };
    },
  }));
}
