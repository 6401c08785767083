// The JavaScript API over one instantiated module: the area modules
// assembled into one frozen object.  No math here or in them: every number
// comes from the C++ core.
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
  return Object.freeze({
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
    ...batch(bridge, runner),
    /** Degrees as radians, and back (the core's radians_from_degrees / degrees_from_radians). */
    radiansFromDegrees: (degrees) => bridge.toRadians(num('radiansFromDegrees', 'degrees', degrees)),
    degreesFromRadians(radians) {
      const d = bridge.toDegrees(num('degreesFromRadians', 'radians', radians));
      if (d - d !== 0) throw new RangeError(`degreesFromRadians: \`radians\` = ${radians} is too large: in degrees it overflows`);
      return d;
    },
    ...heap,
  });
}
