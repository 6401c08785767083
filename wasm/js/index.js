// `import { multiply, fromEuler } from 'quatkit'`: the package's main entry,
// ready on import.  Its top-level await loads the WebAssembly module once (the
// default instance of create.js's `createQuatkit()`), and every function of
// the API is exported bound to that instance.  Top-level await, not a
// synchronous instantiation: browsers refuse to compile a module of more than
// 4 KB synchronously on the main thread, and Node, browsers and bundlers all
// support it (README, "Ready on import", gives the measurements).
// `quatkit/create` is the same without the await, for loading it yourself.
import { createQuatkit } from './create.js';
import { loadOnImport } from './factory.js';

export { createQuatkit, QuatkitError, simdSupported } from './create.js';
export default createQuatkit;

const quatkit = await loadOnImport('quatkit', createQuatkit);

// Every member of the API (tests/wasm/entry.test.js checks that none is missing).
export const {
  build,
  // algebra
  identity, fromWXYZ, fromXYZW, fromScalarVector, toArray, add, subtract, negate, scale, divide,
  multiply, compose, dot, norm, squaredNorm, conjugate, inverse, normalize, isUnit, approxEqual,
  sameRotation, canonical,
  // rotation
  rotate, rotateSandwich, rotateInverse, fromAxisAngle, toAxisAngle, angle, fromRotationVector, toRotationVector,
  // matrices
  toMat3, toMat3Normalized, toMat4, fromMat3, fromMat3Orthogonalized, fromMat4, orthogonalityError,
  determinant, isRotation,
  // interpolation
  slerp, nlerp, squad, squadControlPoint, squadKeys, makeSignConsistent, exp, log, pow,
  // Euler angles
  eulerConventions, fromEuler, toEuler,
  // geometry and sets of rotations
  angularDistance, fromTwoVectors, lookRotation, swingTwist, mean, alignVectors, randomRotation,
  // integration
  integrate, angularVelocity,
  // degrees
  radiansFromDegrees, degreesFromRadians,
  // text
  format, parse,
  // batches and heap arrays
  rotateVectors, rotateVectorsEach, multiplyPairs, slerpPairs, normalizeArray, toMat3Array, toMat4Array,
  rotateVectorsInverse, rotateVectorsInverseEach, conjugateArray, inverseArray, canonicalArray, angularDistancePairs,
  fromMat3Array, fromEulerArray, toEulerArray, fromRotationVectorArray, toRotationVectorArray,
  heapBytes, allocF32, allocF64, HeapArray,
} = quatkit;
