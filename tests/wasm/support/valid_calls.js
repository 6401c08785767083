// A valid call of every function of the API, with seeded random arguments:
// the starting point of the hostile sweep (hostile.test.js), which replaces
// arguments, and of the boundary sweeps (boundary.test.js), which wrap them.

/** A valid call of each function (random but acceptable arguments). */
export function validArgs(name, rng) {
  const u = () => rng.unitQuat(), g = () => rng.quat(), v = () => rng.vec3(2), n = () => rng.range(-2, 2);
  const rz = (x) => [Math.cos(x), Math.sin(x), 0, -Math.sin(x), Math.cos(x), 0, 0, 0, 1]; // a rotation matrix, closed form
  const f64 = (k) => rng.f64(k);
  const table = {
    identity: [], fromWXYZ: [[n(), n(), n(), n()]], fromXYZW: [[n(), n(), n(), n()]], fromScalarVector: [n(), v()],
    toArray: [g(), 'xyzw'], add: [g(), g()], subtract: [g(), g()], negate: [g()], scale: [g(), n()], divide: [g(), 2],
    multiply: [g(), g()], compose: [u(), u()], dot: [g(), g()], norm: [g()], squaredNorm: [g()], conjugate: [g()],
    inverse: [g()], normalize: [g()], canonical: [g()], isUnit: [u()], approxEqual: [u(), u(), 1e-6], sameRotation: [u(), u(), 1e-6],
    rotate: [u(), v()], rotateSandwich: [g(), v()], rotateInverse: [u(), v()], fromAxisAngle: [v(), n()], toAxisAngle: [g(), { degrees: true }],
    angle: [g()], fromRotationVector: [v()], toRotationVector: [g()], toMat3: [u(), { layout: 'row-major' }], toMat3Normalized: [g()], toMat4: [u(), v(), { layout: 'column-major' }],
    fromMat3: [rz(n()), undefined, { layout: 'row-major' }], fromMat3Orthogonalized: [rz(n()).map((x) => 2 * x)],
    fromMat4: [[...rz(n()).slice(0, 3), 0, ...rz(1).slice(3, 6), 0, 0, 0, 1, 0, 1, 2, 3, 1]],
    orthogonalityError: [rz(n())], determinant: [rz(n())], isRotation: [rz(n()), 1e-9],
    slerp: [u(), u(), rng.float()], nlerp: [u(), u(), rng.float(), 'longest'],
    squad: [u(), u(), u(), u(), rng.float()], squadControlPoint: [u(), u(), u()], squadKeys: [[u(), u(), u()], 1, rng.float()],
    makeSignConsistent: [[u(), u(), u()]], exp: [g()], log: [g()], pow: [g(), n()],
    fromEuler: [[n(), n(), n()], 'ZYX'], toEuler: [g(), 'xyz', { degrees: true }], angularDistance: [u(), u()], fromTwoVectors: [v(), v()],
    lookRotation: [v(), v()], swingTwist: [g(), v()], mean: [[u(), u(), u()], [1, 2, 3]], alignVectors: [[v(), v(), v()], [v(), v(), v()]],
    randomRotation: [rng.float(), rng.float(), rng.float()], integrate: [u(), v(), rng.float(), 'body'],
    angularVelocity: [u(), u(), 0.5, 'world'], format: [g(), 'hamilton'], parse: ['[0.5, -0.5, 0.5, 0.5]', { order: 'xyzw' }],
    rotateVectors: [u(), f64(6)], rotateVectorsEach: [rng.unitQuats(2), f64(6)], multiplyPairs: [rng.unitQuats(2), rng.unitQuats(2)],
    slerpPairs: [rng.unitQuats(2), rng.unitQuats(2), 0.25], normalizeArray: [f64(8)], toMat3Array: [rng.unitQuats(2)],
    toMat4Array: [rng.unitQuats(2), { order: 'xyzw' }], radiansFromDegrees: [rng.range(-720, 720)], degreesFromRadians: [n()], allocF32: [3], allocF64: [4], HeapArray: ['f64', 2], heapBytes: [],
  };
  return table[name];
}

