// Type test of the area entries' declarations (wasm/rigid.d.ts, wasm/motion.d.ts):
// every export used with the types it takes and returns, and misuse that must
// not compile (@ts-expect-error).  Checked with types.test-d.ts by
// `npx tsc --noEmit -p tests/wasm/tsconfig.json`; never run.
import { type Quat, type Vec3, type Mat4, type HeapArray, QuatkitError as MainError } from 'quatkit';
import createRigidDefault, {
  createRigid,
  sclerp,
  transformPoints,
  allocF64 as rigidAllocF64,
  QuatkitError,
  simdSupported,
  type QuatkitRigid,
  type Pose,
  type DualQuat,
  type DualNumber,
  type Trs,
  type Screw,
  type Matrix4Like,
} from 'quatkit/rigid';
import createMotionDefault, {
  createMotion,
  sampleTrack,
  rotateTowards,
  type QuatkitMotion,
  type SplineMotion,
  type SplineMotionArrays,
} from 'quatkit/motion';

/** Compile-time check that `value` has type T. */
function expectType<T>(value: T): T {
  return value;
}

export async function main(): Promise<void> {
  const rk: QuatkitRigid = await createRigid({ simd: false });
  expectType<Promise<QuatkitRigid>>(createRigidDefault());
  const mk: QuatkitMotion = await createMotion();
  expectType<Promise<QuatkitMotion>>(createMotionDefault({ simd: true }));
  expectType<boolean>(simdSupported);
  expectType<'simd' | 'scalar'>(rk.build);
  // The error class is the main entry's (one class for every entry's errors).
  expectType<typeof MainError>(QuatkitError);
  const q: Quat = { w: 1, x: 0, y: 0, z: 0 };
  const h: HeapArray<'f64'> = rigidAllocF64(6);
  expectType<HeapArray<'f64'>>(transformPoints({ rotation: q, translation: [1, 2, 3] }, h));
  expectType<Pose>(sclerp({ rotation: q, translation: [0, 0, 0] }, { rotation: q, translation: [1, 0, 0] }, 0.5));
  expectType<Quat>(sampleTrack(new Float64Array(2), new Float64Array(8), 0.5));
  expectType<Quat>(rotateTowards(q, q, 0.1, { w: 0, x: 0, y: 0, z: 0 }));
  expectType<number>(mk.heapBytes() + rk.heapBytes());
  // @ts-expect-error not a rigid function
  rk.multiply(q, q);

  const p: Pose = rk.makePose(q, [1, 2, 3]);
  expectType<Pose>(rk.composePoses(p, { rotation: q, translation: [0, 0, 1] }));
  expectType<Pose>(rk.invertPose(p));
  expectType<Pose>(rk.identityPose());
  expectType<Vec3>(rk.transformPoint(p, [1, 2, 3]));
  expectType<Vec3>(rk.transformDirection(p, { x: 1, y: 0, z: 0 }));
  expectType<boolean>(rk.posesApproxEqual(p, p, 1e-9));
  expectType<string>(rk.formatPose(p));
  expectType<Pose>(rk.parsePose('{q: [1, (0, 0, 0)], t: (1, 2, 3)}'));
  expectType<Mat4>(rk.poseToMat4(p));
  const m4like: Matrix4Like = { elements: new Array<number>(16).fill(0) };
  expectType<Matrix4Like>(rk.poseToMat4(p, m4like));
  expectType<Pose>(rk.poseFromMat4(m4like));
  expectType<Quat>(rk.fromMat4WithoutTranslation(rk.poseToMat4(p), 1e-9));
  expectType<Mat4>(rk.composeTrs({ translation: [0, 0, 0], rotation: q, scale: [1, 2, 3] }));
  expectType<Trs>(rk.decomposeTrs(m4like));
  const d: DualQuat = rk.dualQuatFromPose(p);
  expectType<Pose>(rk.dualQuatToPose(d));
  expectType<DualQuat>(rk.multiplyDualQuats(d, d));
  expectType<DualQuat>(rk.dualQuatConjugate(d, 'combined'));
  // @ts-expect-error not a conjugate
  rk.dualQuatConjugate(d, 'both');
  expectType<DualNumber>(rk.dualQuatNorm(d));
  expectType<DualQuat>(rk.normalizeDualQuat(d));
  expectType<DualQuat>(rk.invertDualQuat(d));
  expectType<DualQuat>(rk.dualQuatExp(rk.dualQuatLog(d)));
  expectType<DualQuat>(rk.dualQuatPow(d, 0.5));
  expectType<DualQuat>(rk.blendDualQuats([d, d], [0.5, 0.5]));
  expectType<DualQuat>(rk.dualQuatFromXYZW(rk.dualQuatToXYZW(d)));
  expectType<DualQuat>(rk.dualQuatFromWXYZ(rk.dualQuatToWXYZ(d)));
  expectType<Pose>(rk.sclerp(p, p, 0.5));
  expectType<Pose>(rk.fromExpCoords(rk.toExpCoords(p)));
  const screw: Screw = rk.toScrew(p);
  expectType<Pose>(rk.fromScrew(screw));
  expectType<Float32Array>(rk.transformPoints(p, new Float32Array(6)));
  expectType<Float64Array>(rk.transformPointsEach(new Float64Array(7), new Float64Array(3), { order: 'xyzw' }));
  expectType<Float64Array>(rk.composePosePairs(new Float64Array(7), new Float64Array(7)));
  expectType<Float32Array>(rk.skinDualQuat(new Float32Array(3), new Uint16Array(4), new Float32Array(4), new Float32Array(7)));
  expectType<Float32Array>(rk.skinLinear(new Float32Array(3), new Uint8Array(4), new Float32Array(4), new Float32Array(16)));
  // @ts-expect-error JOINTS_0 is unsigned bytes or shorts
  rk.skinLinear(new Float32Array(3), new Int32Array(4), new Float32Array(4), new Float32Array(16));

  const times64 = new Float64Array(3), keys64 = new Float64Array(12), times32 = new Float32Array(3), keys32 = new Float32Array(12);
  expectType<Quat>(mk.sampleTrack(times64, keys64, 0.5));
  expectType<Float64Array>(mk.sampleTrack(times64, keys64, new Float64Array(2), { order: 'xyzw', extrapolate: true, path: 'shortest' }));
  expectType<Float32Array>(mk.sampleTrack(times32, keys32, new Float32Array(2), { method: 'squad' }));
  expectType<HeapArray<'f64'>>(mk.sampleTrack(times64, keys64, new Float64Array(2), { out: mk.allocF64(8) }));
  expectType<Float32Array>(mk.resampleTrack(times32, keys32, 0, 0.1, 10));
  expectType<SplineMotion>(mk.rotationSpline(times64, keys64, 1));
  expectType<SplineMotionArrays<Float32Array>>(mk.rotationSpline(times32, keys32, new Float32Array(4)));
  expectType<Float64Array>(mk.angularVelocities(times64, keys64, { frame: 'world' }));
  expectType<Quat>(mk.gltfSample(times32, keys32, 'CUBICSPLINE', 0.5));
  expectType<Float32Array>(mk.gltfSample(times32, keys32, 'STEP', new Float32Array(3)));
  expectType<Quat>(mk.rotateTowards(q, q, 0.1));
  expectType<Quat>(mk.integrateAngularVelocity(q, (t) => [t, 0, 0], 0, 1, 8, { frame: 'world' }));
  // @ts-expect-error glTF spells the modes in capitals
  mk.gltfSample(times32, keys32, 'linear', 0.5);
  // @ts-expect-error tracks take typed arrays, not number[]
  mk.sampleTrack([0, 1], keys64, 0.5);
  // @ts-expect-error the method is 'slerp' or 'squad'
  mk.sampleTrack(times64, keys64, 0.5, { method: 'spline' });


}
