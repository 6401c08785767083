// Uniformly random rotations (quatkit/random.hpp, Shoemake's method): from
// three numbers u1, u2, u3 given by the caller, or drawn from a generator
// (default Math.random) called exactly three times, in that order.
import { num, describe } from './validate.js';

export function random({ raw, quatResult }) {
  const randomRotation = raw('random_rotation');

  /** One draw of the generator, checked; locals, not a shared scratch: `next()` may call quatkit itself. */
  const draw = (next, call) => {
    const u = next();
    if (typeof u !== 'number') throw new TypeError(`randomRotation: \`next()\` must return a number, got ${describe(u)} (call ${call})`);
    if (!(u >= 0 && u <= 1)) throw new RangeError(`randomRotation: \`next()\` must return numbers in [0, 1], got ${u} (call ${call})`);
    return u;
  };

  return {
    randomRotation(u1, u2, u3) {
      if (typeof u1 === 'number') {
        num('randomRotation', 'u1', u1);
        if (u1 < 0 || u1 > 1) throw new RangeError(`randomRotation: \`u1\` must be in [0, 1], got ${u1}`);
        randomRotation(u1, num('randomRotation', 'u2', u2), num('randomRotation', 'u3', u3));
        return quatResult('randomRotation');
      }
      const next = u1 === undefined ? Math.random : u1;
      if (typeof next !== 'function') {
        throw new TypeError(`randomRotation: pass three numbers u1, u2, u3 or a generator \`next\` returning numbers in [0, 1), got ${describe(u1)}`);
      }
      const a = draw(next, 1), b = draw(next, 2), c = draw(next, 3);
      randomRotation(a, b, c);
      return quatResult('randomRotation');
    },
  };
}
