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
    toMat4Array: [rng.unitQuats(2), { order: 'xyzw' }],
    rotateVectorsInverse: [u(), f64(6)], rotateVectorsInverseEach: [rng.unitQuats(2), f64(6)], conjugateArray: [f64(8)], inverseArray: [rng.unitQuats(2)],
    canonicalArray: [f64(8), { order: 'xyzw' }], angularDistancePairs: [rng.unitQuats(2), rng.unitQuats(2)], fromMat3Array: [Float64Array.from([...rz(n()), ...rz(n())])],
    fromEulerArray: [f64(6), 'ZYX', { degrees: true }], toEulerArray: [rng.unitQuats(2), 'xzx', { degrees: true }], fromRotationVectorArray: [f64(6)], toRotationVectorArray: [rng.unitQuats(2), { degrees: true }],
    radiansFromDegrees: [rng.range(-720, 720)], degreesFromRadians: [n()], allocF32: [3], allocF64: [4], HeapArray: ['f64', 2], heapBytes: [],
    ...rigidValidArgs(rng),
    ...motionValidArgs(rng),
  };
  return table[name];
}

/** Valid calls of the rigid-motion functions (wasm/js/rigid.js). */
function rigidValidArgs(rng) {
  const p = () => ({ rotation: rng.unitQuat(), translation: rng.vec3(2) });
  const d = () => ({ real: rng.unitQuat(), dual: rng.quat() });
  const m = () => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, rng.range(-2, 2), 1, 2, 1];
  const flatPoses = (n) => Float64Array.from(Array.from({ length: n }, () => {
    const q = rng.unitQuat(), t = rng.vec3(2);
    return [q.w, q.x, q.y, q.z, t.x, t.y, t.z];
  }).flat());
  return {
    identityPose: [], makePose: [rng.quat(), rng.vec3(2)], composePoses: [p(), p()], invertPose: [p()], transformPoint: [p(), rng.vec3(2)],
    transformDirection: [p(), rng.vec3(2)], posesApproxEqual: [p(), p(), 1e-6], formatPose: [p()], parsePose: ['{q: [1, (0, 0, 0)], t: (1, 2, 3)}'],
    poseToMat4: [p()], poseFromMat4: [m()], fromMat4WithoutTranslation: [[0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]],
    composeTrs: [{ translation: rng.vec3(2), rotation: rng.unitQuat(), scale: [1, 2, 3] }], decomposeTrs: [m()],
    dualQuatFromPose: [p()], dualQuatToPose: [d()], multiplyDualQuats: [d(), d()], dualQuatConjugate: [d(), 'combined'], dualQuatNorm: [d()],
    normalizeDualQuat: [d()], invertDualQuat: [d()], dualQuatExp: [d()], dualQuatLog: [d()], dualQuatPow: [d(), rng.float()],
    blendDualQuats: [[d(), d()], [0.25, 0.75]], dualQuatFromXYZW: [[0, 0, 0, 1, 1, 2, 3, 0]], dualQuatFromWXYZ: [[1, 0, 0, 0, 0, 1, 2, 3]],
    dualQuatToXYZW: [d()], dualQuatToWXYZ: [d()], sclerp: [p(), p(), rng.float()], toExpCoords: [p()], fromExpCoords: [[0.1, 0.2, 0.3, 1, 2, 3]],
    toScrew: [p()], fromScrew: [{ direction: [0, 0, 1], moment: [0, -1, 0], angle: 1, displacement: 2 }],
    transformPoints: [p(), rng.f64(6)], transformPointsEach: [flatPoses(2), rng.f64(6)], composePosePairs: [flatPoses(2), flatPoses(2)],
    skinDualQuat: [rng.f64(6), Uint16Array.of(0, 1, 0, 0, 1, 0, 0, 0), Float64Array.of(0.5, 0.5, 0, 0, 1, 0, 0, 0), flatPoses(2)],
    skinLinear: [rng.f64(6), Uint8Array.of(0, 0, 0, 0, 0, 0, 0, 0), Float64Array.of(1, 0, 0, 0, 0.5, 0.5, 0, 0), Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1)],
  };
}

/** Valid calls of the motion functions (wasm/js/motion.js). */
function motionValidArgs(rng) {
  const u = () => rng.unitQuat();
  // Float or double data, one kind per call (float data runs the float kernel, or is widened for the double-only exports).
  const Kind = rng.float() < 0.5 ? Float32Array : Float64Array;
  const keys = (n) => Kind.from(rng.unitQuats(n));
  return {
    sampleTrack: [Kind.of(0, 1, 2), keys(3), Kind.of(0.5, 1.5, 3), rng.float() < 0.5 ? { method: 'squad', out: new Kind(12) } : undefined],
    resampleTrack: [Kind.of(0, 1), keys(2), -0.5, 0.5, 4],
    rotationSpline: [Kind.of(0, 0.5, 2), keys(3), 1.25, { extrapolate: true }],
    angularVelocities: [Kind.of(0, 0.1, 0.3), keys(3), { frame: 'world', out: new Kind(9) }],
    gltfSample: [Kind.of(0, 1), Kind.of(0, 0, 0, 1, 0.6, 0, 0, 0.8), 'LINEAR', 0.25],
    rotateTowards: [u(), u(), rng.float()],
    integrateAngularVelocity: [u(), (t) => [t, 0.5, -0.25], 0, 1, 3, { frame: 'body' }],
  };
}
