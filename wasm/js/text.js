// Quaternions as text (quatkit/text.hpp): format in three notations, exact
// round trip by default, and parse any of them.  Both are exports of
// wasm/src/surface.cpp, whose strings wasm/js/surface.js converts; the core
// reports a parse error's position in UTF-16 code units.
import { R, readQuat, choice, describe } from './validate.js';

const notations = ['sheet', 'hamilton', 'array_wxyz'];
const orders = ['wxyz', 'xyzw'];

/** parse's `options.order` (read once) as an index of `orders`. */
function parseOrder(options) {
  if (options === undefined) return 0;
  if (typeof options !== 'object' || options === null) throw new TypeError(`parse: \`options\` must be an object {order?}, got ${describe(options)}`);
  return choice('parse', 'options.order', options.order, orders, 0);
}
/** Text the core parsed, in the array notation "[a, b, c, d]" (the sheet's is "[s, (x, y, z)]", Hamilton's has no brackets). */
const isArrayNotation = (s) => s.trimStart().startsWith('[') && !s.includes('(');

export function text({ module, fromCore }) {
  // The core's enum values, by the names the API takes.
  const notation = notations.map((n) => module.Notation[n]);

  return {
    format(q, n, digits = 0) {
      readQuat('format', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const i = choice('format', 'notation', n, notations, 0);
      if (typeof digits !== 'number') throw new TypeError(`format: \`digits\` must be a number, got ${describe(digits)}`);
      if (!Number.isInteger(digits) || digits < 0 || digits > 17) {
        throw new RangeError(`format: \`digits\` must be an integer in [0, 17] (0: the shortest exact text), got ${digits}`);
      }
      return module.formatQuat(w, x, y, z, notation[i], digits);
    },
    /**
     * `options.order`: how the array notation's four numbers are read — 'wxyz'
     * (the default, the core's array_wxyz) or 'xyzw' (glTF, three.js,
     * gl-matrix, numpy dumps).  The sheet's and Hamilton's notations name
     * their scalar part and are read the same either way.
     */
    parse(s, options) {
      if (typeof s !== 'string') throw new TypeError(`parse: \`text\` must be a string, got ${describe(s)}`);
      const order = parseOrder(options);
      const r = module.parseQuat(s);
      if (!r.ok) throw fromCore('parse', r.error);
      // The array notation is the one in brackets without the sheet's parenthesis: the core read it w, x, y, z.
      if (order === 1 && isArrayNotation(s)) return { w: r.z, x: r.w, y: r.x, z: r.y };
      return { w: r.w, x: r.x, y: r.y, z: r.z };
    },
  };
}
