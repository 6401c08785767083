// The JavaScript API over one instantiated module: the area modules
// assembled into one frozen object.  Every number comes from the C++ core —
// in wasm, or, for the common path of a few single operations where the call
// costs more than the arithmetic, the core's formulas transcribed into JS
// (multiply, dot, conjugate, inverse, normalize in algebra.js; rotate and
// fromAxisAngle in rotation.js; slerp and nlerp in slerp_path.js, whose
// Math.sin & co. are the wasm's own, wasm/src/js_math.c), proved bit-identical with the
// wasm exports by tests/wasm/js_path_identity.test.js through the
// non-enumerable `Symbol.for('quatkit.core')` hook below.
import { num } from './validate.js';
import { createInstance } from './instance.js';
import { mainSurface } from './surface.js';
import { algebra } from './algebra.js';
import { rotation } from './rotation.js';
import { matrices } from './matrices.js';
import { interpolation } from './interpolation.js';
import { euler } from './euler.js';
import { geometry } from './geometry.js';
import { sets } from './sets.js';
import { random } from './random.js';
import { integration } from './integration.js';
import { text } from './text.js';
import { batch } from './batch.js';

export function createApi(module) {
  Object.assign(module, mainSurface(module));
  const { bridge, staging, runner, build, heap } = createInstance(module, 'quatkit');
  const api = {
    build,
    ...algebra(bridge),
    ...rotation(bridge),
    ...matrices(bridge),
    ...interpolation(bridge, staging),
    ...euler(bridge),
    ...geometry(bridge),
    ...sets(bridge, staging),
    ...random(bridge),
    ...integration(bridge),
    ...text(bridge),
    ...batch(bridge, runner, staging),
    /** Degrees as radians, and back (the core's radians_from_degrees / degrees_from_radians). */
    radiansFromDegrees: (degrees) => bridge.toRadians(num('radiansFromDegrees', 'degrees', degrees)),
    degreesFromRadians(radians) {
      const d = bridge.toDegrees(num('degreesFromRadians', 'radians', radians));
      if (d - d !== 0) throw new RangeError(`degreesFromRadians: \`radians\` = ${radians} is too large: in degrees it overflows`);
      return d;
    },
    ...heap,
  };
  // For the tests, not the API (no declaration, not enumerable): the raw exports, the output area and the
  // core's errors, which tests/wasm/js_path_identity.test.js compares the JS paths with, bit for bit.
  Object.defineProperty(api, Symbol.for('quatkit.core'), { value: { raw: bridge.raw, out: bridge.out, coreError: bridge.coreError } });
  return Object.freeze(api);
}
