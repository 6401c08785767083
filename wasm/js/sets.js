// Sets of rotations and vectors: the weighted mean rotation
// (quatkit/mean.hpp) and Wahba's problem, the rotation that best maps one
// set of vectors onto another (align.hpp).  Errors about one element name
// it: "mean: `quats[3]` is the zero quaternion".
import { list, describe } from './validate.js';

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

function weightList(fn, weights, n) {
  if (weights === undefined) return false;
  if (!Array.isArray(weights) && !(ArrayBuffer.isView(weights) && !(weights instanceof DataView))) {
    throw new TypeError(`${fn}: \`weights\` must be an array or typed array of numbers, got ${describe(weights)}`);
  }
  if (weights.length !== n) throw new RangeError(`${fn}: \`weights\` must have one weight per element (${n}), got ${weights.length}`);
  return true;
}

export function sets({ module, raw, coreError, fromCore, quatResult }, staging) {
  const alignVectors = raw('align_vectors');

  return {
    mean(quats, weights) {
      list('mean', 'quats', quats);
      const weighted = weightList('mean', weights, quats.length);
      // Staged in the heap like alignVectors's sets; the outcome (value or
      // error) comes back as an outcome record (surface.js).
      staging.begin();
      staging.quats('mean', 'quats', quats);
      const w = weighted ? staging.weights('mean', 'weights', weights) : 0;
      const p = staging.commit();
      const r = module.meanOf(p, weighted ? p + 8 * w : 0, quats.length);
      staging.done();
      if (!r.ok) throw naming(fromCore('mean', r.error), { q: 'quats', weights: 'weights' });
      return { w: r.w, x: r.x, y: r.y, z: r.z };
    },
    alignVectors(from, to, weights) {
      list('alignVectors', 'from', from);
      list('alignVectors', 'to', to);
      if (to.length !== from.length) throw new RangeError(`alignVectors: \`to\` must have as many vectors as \`from\` (${from.length}), got ${to.length}`);
      const weighted = weightList('alignVectors', weights, from.length);
      staging.begin();
      staging.vectors('alignVectors', 'from', from);
      const t = staging.vectors('alignVectors', 'to', to);
      const w = weighted ? staging.weights('alignVectors', 'weights', weights) : 0;
      const p = staging.commit();
      const status = alignVectors(p, p + 8 * t, weighted ? p + 8 * w : 0, from.length);
      staging.done();
      if (status !== 0) throw naming(coreError('alignVectors'), { from: 'from', to: 'to', weights: 'weights' });
      return quatResult('alignVectors');
    },
  };
}
