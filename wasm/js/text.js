// Quaternions as text (quatkit/text.hpp): format in three notations, exact
// round trip by default, and parse any of them.  The text crosses the
// boundary as UTF-8 in the heap.
import { isQuat, badQuat, choice, describe } from './validate.js';
import { QuatkitError } from './errors.js';

const notations = ['sheet', 'hamilton', 'array_wxyz'];

export function text({ module, raw, coreError, quatResult }, staging) {
  const format = raw('format'), textAt = raw('text'), parse = raw('parse');
  const decoder = new TextDecoder();

  return {
    format(q, notation, digits = 0) {
      if (!isQuat(q)) badQuat('format', 'q', q);
      const n = choice('format', 'notation', notation, notations, 0);
      if (typeof digits !== 'number') throw new TypeError(`format: \`digits\` must be a number, got ${describe(digits)}`);
      if (!Number.isInteger(digits) || digits < 0 || digits > 17) {
        throw new RangeError(`format: \`digits\` must be an integer in [0, 17] (0: the shortest exact text), got ${digits}`);
      }
      const length = format(q.w, q.x, q.y, q.z, n, digits);
      const p = textAt();
      return decoder.decode(module.HEAPU8.subarray(p, p + length));
    },
    parse(s) {
      if (typeof s !== 'string') throw new TypeError(`parse: \`text\` must be a string, got ${describe(s)}`);
      const length = staging.text(s);
      const p = staging.pointer();
      const status = parse(p, length);
      if (status !== 0) {
        const e = coreError('parse', status);
        // The core counts UTF-8 bytes; JS strings count UTF-16 code units.
        const position = decoder.decode(module.HEAPU8.subarray(p, p + e.position)).length;
        staging.done();
        throw new QuatkitError(e.message, e.code, position);
      }
      staging.done();
      return quatResult('parse');
    },
  };
}
