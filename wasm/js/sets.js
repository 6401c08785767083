// Sets of rotations and vectors: the weighted mean rotation
// (quatkit/mean.hpp) and Wahba's problem, the rotation that best maps one
// set of vectors onto another (align.hpp).  Errors about one element name
// it: "mean: `quats[3]` is the zero quaternion".
import { arrayLength, listLength, describe } from './validate.js';

/**
 * Core messages name the C++ arguments ("an element of `q` is the zero
 * quaternion", position 3); this names the JS ones: "`quats[3]` is the zero
 * quaternion".  `names` maps C++ argument names to JS ones.
 */
function naming(error, names) {
  error.message = error.message
    .replace(/an element of `(\w+)`/, (_, n) => `\`${names[n] ?? n}[${error.position}]\``)
    .replace(/`(\w+)`/g, (m, n) => (names[n] !== undefined ? `\`${names[n]}\`` : m));
  return error;
}

/** Whether `weights` are given (checked: a list of one weight per element, its length read once). */
function weightList(fn, weights, n) {
  if (weights === undefined) return false;
  const length = listLength(fn, 'weights', weights);
  if (length < 0) throw new TypeError(`${fn}: \`weights\` must be an array or typed array of numbers, got ${describe(weights)}`);
  if (length !== n) throw new RangeError(`${fn}: \`weights\` must have one weight per element (${n}), got ${length}`);
  return true;
}

export function sets({ module, raw, coreError, fromCore, quatResult }, staging) {
  const alignVectors = raw('align_vectors');

  return {
    mean(quats, weights) {
      const n = arrayLength('mean', 'quats', quats);
      const weighted = weightList('mean', weights, n);
      // Staged in the heap like alignVectors's sets; the outcome (value or
      // error) comes back as an outcome record (surface.js).
      let w = 0;
      const fill = (pack) => {
        staging.quats('mean', 'quats', quats, n, pack);
        if (weighted) w = staging.weights('mean', 'weights', weights, n, pack);
      };
      const r = staging.staged('mean', fill, (p) => module.meanOf(p, weighted ? p + 8 * w : 0, n));
      if (!r.ok) throw naming(fromCore('mean', r.error), { q: 'quats', weights: 'weights' });
      return { w: r.w, x: r.x, y: r.y, z: r.z };
    },
    alignVectors(from, to, weights) {
      const n = arrayLength('alignVectors', 'from', from);
      const m = arrayLength('alignVectors', 'to', to);
      if (m !== n) throw new RangeError(`alignVectors: \`to\` must have as many vectors as \`from\` (${n}), got ${m}`);
      const weighted = weightList('alignVectors', weights, n);
      let t = 0, w = 0;
      const fill = (pack) => {
        staging.vectors('alignVectors', 'from', from, n, pack);
        t = staging.vectors('alignVectors', 'to', to, n, pack);
        if (weighted) w = staging.weights('alignVectors', 'weights', weights, n, pack);
      };
      const status = staging.staged('alignVectors', fill, (p) => alignVectors(p, p + 8 * t, weighted ? p + 8 * w : 0, n));
      if (status !== 0) throw naming(coreError('alignVectors'), { from: 'from', to: 'to', weights: 'weights' });
      return quatResult('alignVectors');
    },
  };
}
