// `quatkit/rigid`: rigid motion — poses (x ↦ R x + t), 4×4 and TRS matrices,
// dual quaternions, screws and exponential coordinates, batches and skinning
// (wasm/js/rigid.js over its own WebAssembly module; nothing of it is in
// `import 'quatkit'`).  The quaternion, vector, matrix, batch and heap-array
// types are the main entry's (quatkit.d.ts).
import type {
  Quat, Vec3, Vec3Like, Mat4, MatrixLike, BatchArray, BatchResult, BatchOptions, Quatkit, HeapKind, HeapArray as MainHeapArray,
} from './quatkit.js';

export type { Quat, Vec3, Vec3Like, Mat4, MatrixLike, BatchArray, BatchResult, BatchOptions, HeapKind, ComponentOrder } from './quatkit.js';
/** A HeapArray of this entry's module (the main entry's type; the value `HeapArray` below is this module's class). */
export type HeapArray<K extends HeapKind = HeapKind> = MainHeapArray<K>;
export { QuatkitError, simdSupported } from './quatkit.js';

/** A rigid motion x ↦ R x + t: rotate by the unit quaternion, then translate. A plain object, passed by value. */
export interface Pose {
  rotation: Quat;
  translation: Vec3;
}
/** A pose argument: the translation may also be [x, y, z]. */
export interface PoseLike {
  readonly rotation: Quat;
  readonly translation: Vec3Like;
}
/** A dual quaternion real + ε dual; the pose (q, t) is q + ε ½ t q (gl-matrix quat2, scipy RigidTransform). */
export interface DualQuat {
  real: Quat;
  dual: Quat;
}
/** A dual number real + ε dual (the norm of a dual quaternion). */
export interface DualNumber {
  real: number;
  dual: number;
}
/** Translation, rotation and scales along the local axes: M = T · R · S (glTF nodes, three.js Matrix4.compose). */
export interface Trs {
  translation: Vec3;
  rotation: Quat;
  scale: Vec3;
}
/** A TRS argument (vectors as objects or arrays). */
export interface TrsLike {
  readonly translation: Vec3Like;
  readonly rotation: Quat;
  readonly scale: Vec3Like;
}
/** A screw motion: rotate `angle` about the line (direction l, moment m = p × l), slide `displacement` along l. */
export interface Screw {
  direction: Vec3;
  moment: Vec3;
  angle: number;
  displacement: number;
  /** displacement / angle; 0 for the identity; null for a pure translation, whose pitch is infinite (the package returns no non-finite number). */
  pitch: number | null;
}
/** A screw argument (pitch is derived, not read). */
export interface ScrewLike {
  readonly direction: Vec3Like;
  readonly moment: Vec3Like;
  readonly angle: number;
  readonly displacement: number;
}
/** Anything with column-major `elements` of 16 numbers, such as a three.js Matrix4. */
export interface Matrix4Like {
  elements: number[] | Float32Array | Float64Array;
}
/** Which conjugate of a dual quaternion: r* + ε d* (the inverse of a unit one), r − ε d, or r* − ε d*. */
export type DualQuatConjugate = 'quaternion' | 'dual' | 'combined';
/** glTF JOINTS_0: four joint indices per vertex (unsigned byte or unsigned short). */
export type JointIndices = Uint8Array | Uint16Array;

/**
 * The rigid-motion API of one loaded instance of quatkit/rigid's module.
 * Poses, dual quaternions and TRS values cross by value as plain objects;
 * composePoses(a, b) and multiplyDualQuats(a, b) apply b first, as
 * multiply(a, b) does for quaternions.  The batch functions take
 * Float32Array / Float64Array data or HeapArrays of THIS module (its own
 * heap: a HeapArray of `quatkit` or `quatkit/motion` is refused — pass its
 * `.array`, which is copied in).  `build`, `allocF32`, `allocF64`,
 * `HeapArray` and `heapBytes` are as on {@link Quatkit}, for this module.
 */
export interface QuatkitRigid extends Pick<Quatkit, 'build' | 'allocF32' | 'allocF64' | 'HeapArray' | 'heapBytes'> {
  /**
   * The pose that does nothing.
   * @example
   * ```js
   * const p = identityPose();
   * console.log(p.rotation, p.translation);
   * // → { w: 1, x: 0, y: 0, z: 0 } { x: 0, y: 0, z: 0 }
   * ```
   */
  identityPose(): Pose;
  /**
   * The pose (rotation/‖rotation‖, translation); QuatkitError 'zero_norm' for a zero rotation.
   * @example
   * ```js
   * // the rotation is normalized; the translation may be an array
   * const p = makePose(fromWXYZ([2, 0, 0, 2]), [1, 2, 3]);
   * console.log(format(p.rotation, 'array_wxyz', 6), p.translation);
   * // → [0.707107, 0, 0, 0.707107] { x: 1, y: 2, z: 3 }
   * ```
   */
  makePose(rotation: Quat, translation: Vec3Like): Pose;
  /**
   * a ∘ b: applies b first, then a — (q_a q_b, R_a t_b + t_a), as multiply(a, b) for quaternions.
   * @example
   * ```js
   * // b first (a quarter turn about z), then a (a move by 1 along x)
   * const a = makePose(identity(), [1, 0, 0]);
   * const b = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 0]);
   * const ab = composePoses(a, b);
   * console.log(format(ab.rotation, 'array_wxyz', 6), ab.translation);
   * // → [0.707107, 0, 0, 0.707107] { x: 1, y: 0, z: 0 }
   * ```
   */
  composePoses(a: PoseLike, b: PoseLike): Pose;
  /**
   * The inverse motion (q*, −R* t).
   * @example
   * ```js
   * const p = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [1, 2, 3]);
   * const inv = invertPose(p);
   * console.log(Object.values(inv.translation).map((v) => +v.toFixed(12)));
   * console.log(posesApproxEqual(composePoses(p, inv), identityPose(), 1e-12));
   * // → [ -2, 1, -3 ]
   * // → true
   * ```
   */
  invertPose(p: PoseLike): Pose;
  /**
   * R v + t.
   * @example
   * ```js
   * // a quarter turn about z, then a move by 10 along x
   * const p = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [10, 0, 0]);
   * const v = transformPoint(p, [1, 0, 0]);
   * console.log(+v.x.toFixed(12), +v.y.toFixed(12), +v.z.toFixed(12));
   * // → 10 1 0
   * ```
   */
  transformPoint(p: PoseLike, v: Vec3Like): Vec3;
  /**
   * R v (a direction ignores the translation).
   * @example
   * ```js
   * const p = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [10, 0, 0]);
   * const d = transformDirection(p, [1, 0, 0]);
   * console.log(+d.x.toFixed(12), +d.y.toFixed(12), +d.z.toFixed(12));
   * // → 0 1 0
   * ```
   */
  transformDirection(p: PoseLike, v: Vec3Like): Vec3;
  /**
   * The same motion within tol: rotations equal up to sign (q ≡ −q), translations component-wise.
   * @example
   * ```js
   * // −q is the same rotation; the translations differ by 1e-9
   * const p = makePose(fromWXYZ([0.8, 0, 0.6, 0]), [1, 2, 3]);
   * const q = { rotation: negate(p.rotation), translation: [1, 2, 3 + 1e-9] };
   * console.log(posesApproxEqual(p, q, 1e-6), posesApproxEqual(p, q, 1e-12));
   * // → true false
   * ```
   */
  posesApproxEqual(a: PoseLike, b: PoseLike, tol: number): boolean;
  /**
   * "{q: [s, (x, y, z)], t: (tx, ty, tz)}", shortest round-trip numbers.
   * @example
   * ```js
   * console.log(formatPose(makePose(fromWXYZ([0.8, 0, 0.6, 0]), [1, 2, 3])));
   * // → {q: [0.8, (0, 0.6, 0)], t: (1, 2, 3)}
   * ```
   */
  formatPose(p: PoseLike): string;
  /**
   * Reads formatPose's notation (the rotation also as "[w, x, y, z]"); QuatkitError 'parse_error' with the offset.
   * @example
   * ```js
   * const p = parsePose('{q: [0.8, (0, 0.6, 0)], t: (1, 2, 3)}');
   * console.log(p.rotation, p.translation);
   * try {
   *   parsePose('{q: [0.8, (0, 0.6, 0)]}');
   * } catch (e) {
   *   console.log(e.code, e.position);
   * }
   * // → { w: 0.8, x: 0, y: 0.6, z: 0 } { x: 1, y: 2, z: 3 }
   * // → parse_error 22
   * ```
   */
  parsePose(text: string): Pose;
  /**
   * [R t; 0 1], column-major; written into `target` (16 numbers or a three.js Matrix4) when given.
   * @example
   * ```js
   * // column-major: the translation is the last column
   * const m = poseToMat4(makePose(identity(), [1, 2, 3]));
   * console.log(m.length, Array.from(m.slice(12)));
   * // → 16 [ 1, 2, 3, 1 ]
   * ```
   */
  poseToMat4(p: PoseLike): Mat4;
  poseToMat4<M extends Matrix4Like | number[]>(p: PoseLike, target: M): M;
  /**
   * The pose of a rigid 4×4 (array or Matrix4); QuatkitError 'invalid_argument' (projective) or 'not_a_rotation' (scaled, sheared).
   * @example
   * ```js
   * // column-major: a quarter turn about z, then a move by (1, 2, 3)
   * const p = poseFromMat4([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]);
   * console.log(format(p.rotation, 'array_wxyz', 6), p.translation);
   * try {
   *   poseFromMat4([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]); // scaled: not rigid
   * } catch (e) {
   *   console.log(e.code);
   * }
   * // → [0.707107, 0, 0, 0.707107] { x: 1, y: 2, z: 3 }
   * // → not_a_rotation
   * ```
   */
  poseFromMat4(m: MatrixLike | Matrix4Like, tol?: number): Pose;
  /**
   * fromMat4 for a pure rotation: QuatkitError 'invalid_argument' when m has a translation (use poseFromMat4) or is projective.
   * @example
   * ```js
   * console.log(format(fromMat4WithoutTranslation([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 'array_wxyz', 6));
   * try {
   *   fromMat4WithoutTranslation([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]);
   * } catch (e) {
   *   console.log(e.code);
   * }
   * // → [0.707107, 0, 0, 0.707107]
   * // → invalid_argument
   * ```
   */
  fromMat4WithoutTranslation(m: MatrixLike | Matrix4Like, tol?: number): Quat;
  /**
   * M = T · R · S, column-major (as three.js Matrix4.compose); written into `target` when given.
   * @example
   * ```js
   * // a glTF node: translation, rotation, scale
   * const m = composeTrs({ translation: [1, 2, 3], rotation: identity(), scale: [2, 3, 4] });
   * console.log([m[0], m[5], m[10]], [m[12], m[13], m[14]]);
   * // → [ 2, 3, 4 ] [ 1, 2, 3 ]
   * ```
   */
  composeTrs(trs: TrsLike): Mat4;
  composeTrs<M extends Matrix4Like | number[]>(trs: TrsLike, target: M): M;
  /**
   * T, R, S of an affine 4×4: a reflection makes scale.x negative; QuatkitError for shear ('not_a_rotation'), projective rows ('invalid_argument'), zero scales ('zero_norm').
   * @example
   * ```js
   * const m = composeTrs({ translation: [1, 2, 3], rotation: fromAxisAngle([0, 1, 0], 0.5), scale: [2, 2, 2] });
   * const trs = decomposeTrs(m);
   * console.log(trs.translation, angle(trs.rotation).toFixed(6), Object.values(trs.scale).map((v) => +v.toFixed(12)));
   * // a mirror: the reflection goes into scale.x
   * console.log(decomposeTrs([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]).scale);
   * // → { x: 1, y: 2, z: 3 } 0.500000 [ 2, 2, 2 ]
   * // → { x: -1, y: 1, z: 1 }
   * ```
   */
  decomposeTrs(m: MatrixLike | Matrix4Like, tol?: number): Trs;
  /**
   * q + ε ½ t q.
   * @example
   * ```js
   * // a move by (2, 4, 6): real part the identity, dual part ½ t
   * const d = dualQuatFromPose(makePose(identity(), [2, 4, 6]));
   * console.log(d.real, d.dual);
   * // → { w: 1, x: 0, y: 0, z: 0 } { w: 0, x: 1, y: 2, z: 3 }
   * ```
   */
  dualQuatFromPose(p: PoseLike): DualQuat;
  /**
   * The pose of any dual quaternion with a non-zero real part (normalized first).
   * @example
   * ```js
   * // a non-unit dual quaternion is normalized first
   * const d = dualQuatFromWXYZ([2, 0, 0, 0, 0, 2, 4, 6]);
   * console.log(formatPose(dualQuatToPose(d)));
   * // → {q: [1, (0, 0, 0)], t: (2, 4, 6)}
   * ```
   */
  dualQuatToPose(d: DualQuat): Pose;
  /**
   * a b: applies b first (dualQuatFromPose(composePoses(a, b)) = multiplyDualQuats(…)).
   * @example
   * ```js
   * // b first, as composePoses(a, b)
   * const a = makePose(identity(), [1, 0, 0]);
   * const b = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 0]);
   * const ab = multiplyDualQuats(dualQuatFromPose(a), dualQuatFromPose(b));
   * console.log(posesApproxEqual(dualQuatToPose(ab), composePoses(a, b), 1e-12));
   * // → true
   * ```
   */
  multiplyDualQuats(a: DualQuat, b: DualQuat): DualQuat;
  /**
   * One of the three conjugates (default 'quaternion': the inverse of a unit dual quaternion).
   * @example
   * ```js
   * const p = makePose(fromAxisAngle([0, 0, 1], 1), [1, 2, 3]);
   * const d = dualQuatFromPose(p);
   * console.log(posesApproxEqual(dualQuatToPose(dualQuatConjugate(d)), invertPose(p), 1e-12));
   * console.log(dualQuatToWXYZ(dualQuatConjugate(dualQuatFromWXYZ([1, 2, 3, 4, 5, 6, 7, 8]), 'dual')).join(' '));
   * // → true
   * // → 1 2 3 4 -5 -6 -7 -8
   * ```
   */
  dualQuatConjugate(d: DualQuat, which?: DualQuatConjugate): DualQuat;
  /**
   * ‖σ‖ = ‖r‖ + ε (r·d)/‖r‖.
   * @example
   * ```js
   * console.log(dualQuatNorm(dualQuatFromWXYZ([2, 0, 0, 0, 1, 0, 0, 0])));
   * // → { real: 2, dual: 1 }
   * ```
   */
  dualQuatNorm(d: DualQuat): DualNumber;
  /**
   * σ/‖σ‖: unit real part and real·dual = 0 (both constraints).
   * @example
   * ```js
   * const n = normalizeDualQuat(dualQuatFromWXYZ([2, 0, 0, 0, 1, 2, 4, 6]));
   * console.log(dualQuatToWXYZ(n).join(' '), dualQuatNorm(n));
   * // → 1 0 0 0 0 1 2 3 { real: 1, dual: 0 }
   * ```
   */
  normalizeDualQuat(d: DualQuat): DualQuat;
  /**
   * σ⁻¹ = r⁻¹ − ε r⁻¹ d r⁻¹.
   * @example
   * ```js
   * const d = dualQuatFromPose(makePose(fromAxisAngle([1, 0, 0], 1), [1, 2, 3]));
   * const one = multiplyDualQuats(d, invertDualQuat(d));
   * console.log(dualQuatToWXYZ(one).map((v) => +v.toFixed(12)).join(' '));
   * // → 1 0 0 0 0 0 0 0
   * ```
   */
  invertDualQuat(d: DualQuat): DualQuat;
  /**
   * The dual-quaternion exponential (Σ σⁿ/n!).
   * @example
   * ```js
   * // exp of ε (1, 0, 0): the move by 2 along x
   * const d = dualQuatExp(dualQuatFromWXYZ([0, 0, 0, 0, 0, 1, 0, 0]));
   * console.log(formatPose(dualQuatToPose(d)));
   * // → {q: [1, (0, 0, 0)], t: (2, 0, 0)}
   * ```
   */
  dualQuatExp(d: DualQuat): DualQuat;
  /**
   * The logarithm on the short side (of σ or −σ, whichever has w ≥ 0): exp(log σ) = ±σ.
   * @example
   * ```js
   * const d = dualQuatFromPose(makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 2]));
   * console.log(dualQuatToWXYZ(dualQuatLog(d)).map((v) => +v.toFixed(6)));
   * console.log(posesApproxEqual(dualQuatToPose(dualQuatExp(dualQuatLog(d))), dualQuatToPose(d), 1e-12));
   * // → [ 0, 0, 0, 0.785398, 0, 0, 0, 1 ]
   * // → true
   * ```
   */
  dualQuatLog(d: DualQuat): DualQuat;
  /**
   * σᵗ = exp(t log σ): t of the way along σ's screw, shortest.
   * @example
   * ```js
   * // half of a screw motion: a quarter turn about z while rising 2 along it
   * const d = dualQuatFromPose(makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 2]));
   * const half = dualQuatToPose(dualQuatPow(d, 0.5));
   * console.log(angle(half.rotation).toFixed(6), Object.values(half.translation).map((v) => +v.toFixed(12)));
   * // → 0.785398 [ 0, 0, 1 ]
   * ```
   */
  dualQuatPow(d: DualQuat, t: number): DualQuat;
  /**
   * Dual-quaternion linear blending (Kavan et al. 2007), each influence sign-aligned to the first, normalized.
   * @example
   * ```js
   * // a vertex bound half to each of two bones
   * const bones = [identityPose(), makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 0])].map(dualQuatFromPose);
   * const blended = dualQuatToPose(blendDualQuats(bones, [0.5, 0.5]));
   * console.log(angle(blended.rotation).toFixed(6), blended.translation);
   * // → 0.785398 { x: 0, y: 0, z: 0 }
   * ```
   */
  blendDualQuats(influences: readonly DualQuat[], weights: ArrayLike<number>): DualQuat;
  /**
   * From [x, y, z, w, dx, dy, dz, dw]: gl-matrix quat2, scipy as_dual_quat() (scalar last).
   * @example
   * ```js
   * // a gl-matrix quat2: the move by (1, 2, 3)
   * const d = dualQuatFromXYZW([0, 0, 0, 1, 0.5, 1, 1.5, 0]);
   * console.log(dualQuatToPose(d).translation);
   * // → { x: 1, y: 2, z: 3 }
   * ```
   */
  dualQuatFromXYZW(a: ArrayLike<number>): DualQuat;
  /**
   * From [w, x, y, z, dw, dx, dy, dz]: scipy as_dual_quat(scalar_first=True).
   * @example
   * ```js
   * // scipy's as_dual_quat(scalar_first=True) of the move by (1, 2, 3)
   * const d = dualQuatFromWXYZ([1, 0, 0, 0, 0, 0.5, 1, 1.5]);
   * console.log(dualQuatToPose(d).translation);
   * // → { x: 1, y: 2, z: 3 }
   * ```
   */
  dualQuatFromWXYZ(a: ArrayLike<number>): DualQuat;
  /**
   * To [x, y, z, w, dx, dy, dz, dw] (gl-matrix quat2).
   * @example
   * ```js
   * // gl-matrix quat2's layout, scalar last
   * console.log(dualQuatToXYZW(dualQuatFromPose(makePose(identity(), [1, 2, 3]))).join(' '));
   * // → 0 0 0 1 0.5 1 1.5 0
   * ```
   */
  dualQuatToXYZW(d: DualQuat): number[];
  /**
   * To [w, x, y, z, dw, dx, dy, dz].
   * @example
   * ```js
   * console.log(dualQuatToWXYZ(dualQuatFromPose(makePose(identity(), [1, 2, 3]))).join(' '));
   * // → 1 0 0 0 0 0.5 1 1.5
   * ```
   */
  dualQuatToWXYZ(d: DualQuat): number[];
  /**
   * Screw linear interpolation a (a⁻¹ b)ᵗ: exact rigid motion, constant screw speed, shortest; slerp for pure rotations, lerp for pure translations.
   * @example
   * ```js
   * // halfway along the screw from rest to a quarter turn about z risen by 2
   * const a = identityPose();
   * const b = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 2]);
   * const mid = sclerp(a, b, 0.5);
   * console.log(angle(mid.rotation).toFixed(6), Object.values(mid.translation).map((v) => +v.toFixed(12)));
   * // → 0.785398 [ 0, 0, 1 ]
   * ```
   */
  sclerp(a: PoseLike, b: PoseLike, t: number): Pose;
  /**
   * scipy RigidTransform.as_exp_coords: [rx, ry, rz, vx, vy, vz], T = expm([[r]×, v; 0, 0]), |r| ≤ π (the rotation is normalized first).
   * @example
   * ```js
   * const xi = toExpCoords(makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [0, 0, 1]));
   * console.log(xi.map((v) => +v.toFixed(6)));
   * // → [ 0, 0, 1.570796, 0, 0, 1 ]
   * ```
   */
  toExpCoords(p: PoseLike): number[];
  /**
   * scipy RigidTransform.from_exp_coords.
   * @example
   * ```js
   * // no rotation part: a pure translation by v
   * console.log(formatPose(fromExpCoords([0, 0, 0, 1, 2, 3])));
   * // → {q: [1, (0, 0, 0)], t: (1, 2, 3)}
   * ```
   */
  fromExpCoords(xi: ArrayLike<number>): Pose;
  /**
   * The screw parameters (angle in [0, π]; a pure translation has angle 0 and pitch null). The rotation is normalized first.
   * @example
   * ```js
   * // a half turn about the vertical line through (1, 0, 0), rising 2
   * const p = makePose(fromAxisAngle([0, 0, 1], Math.PI), [2, 0, 2]);
   * const s = toScrew(p);
   * console.log(Object.values(s.direction).map((v) => +v.toFixed(12)), Object.values(s.moment).map((v) => +v.toFixed(12)));
   * console.log(s.angle.toFixed(6), s.displacement.toFixed(6), s.pitch.toFixed(6));
   * // → [ 0, 0, 1 ] [ 0, -1, 0 ]
   * // → 3.141593 2.000000 0.636620
   * ```
   */
  toScrew(p: PoseLike): Screw;
  /**
   * The pose of a screw (direction normalized; only the moment's part perpendicular to it is used).
   * @example
   * ```js
   * // a half turn about the z axis, sliding 2 along it
   * const p = fromScrew({ direction: [0, 0, 1], moment: [0, 0, 0], angle: Math.PI, displacement: 2 });
   * console.log(format(p.rotation, 'array_wxyz', 6), p.translation);
   * // → [6.12323e-17, 0, 0, 1] { x: 0, y: 0, z: 2 }
   * ```
   */
  fromScrew(screw: ScrewLike): Pose;
  /**
   * N points [x, y, z]… by one pose (through its matrix).
   * @example
   * ```js
   * const pose = makePose(fromAxisAngle([0, 0, 1], Math.PI / 2), [10, 0, 0]);
   * const out = transformPoints(pose, new Float64Array([1, 0, 0, 0, 1, 0]));
   * console.log(Array.from(out, (v) => +v.toFixed(12)));
   * // → [ 10, 1, 0, 9, 0, 0 ]
   * ```
   */
  transformPoints<A extends BatchArray, O extends BatchArray = BatchResult<A>>(pose: PoseLike, points: A, options?: BatchOptions<O>): O;
  /**
   * Point i by pose i; poses are 7 numbers each, [q (options.order), tx, ty, tz].
   * @example
   * ```js
   * // pose i (w x y z, tx ty tz) moves point i
   * const poses = new Float64Array([1, 0, 0, 0, 1, 0, 0, ...toArray(fromAxisAngle([0, 0, 1], Math.PI)), 0, 0, 5]);
   * const out = transformPointsEach(poses, new Float64Array([1, 0, 0, 1, 0, 0]));
   * console.log(Array.from(out, (v) => +v.toFixed(12)));
   * // → [ 2, 0, 0, -1, 0, 5 ]
   * ```
   */
  transformPointsEach<A extends BatchArray, O extends BatchArray = BatchResult<A>>(poses: A, points: BatchArray, options?: BatchOptions<O>): O;
  /**
   * a[i] ∘ b[i] for 7-number poses.
   * @example
   * ```js
   * // a[i] ∘ b[i]: b[i] first; poses are w x y z, tx ty tz
   * const a = new Float64Array([1, 0, 0, 0, 1, 0, 0]);
   * const b = new Float64Array([...toArray(fromAxisAngle([0, 0, 1], Math.PI / 2)), 0, 0, 0]);
   * console.log(Array.from(composePosePairs(a, b), (v) => +v.toFixed(6)));
   * // → [ 0.707107, 0, 0, 0.707107, 1, 0, 0 ]
   * ```
   */
  composePosePairs<A extends BatchArray, O extends BatchArray = BatchResult<A>>(a: A, b: BatchArray, options?: BatchOptions<O>): O;
  /**
   * Dual-quaternion skinning: positions (3 per vertex), JOINTS_0 and WEIGHTS_0 (4 per vertex), bones as 7-number poses in options.order; nothing written on error.
   * @example
   * ```js
   * // one vertex weighted half to bone 0 (rest) and half to bone 1 (a quarter turn about z)
   * const positions = new Float64Array([1, 0, 0]);
   * const joints = new Uint8Array([0, 1, 0, 0]);
   * const weights = new Float64Array([0.5, 0.5, 0, 0]);
   * const bones = new Float64Array([1, 0, 0, 0, 0, 0, 0, ...toArray(fromAxisAngle([0, 0, 1], Math.PI / 2)), 0, 0, 0]);
   * // the vertex turns by 45° and keeps its distance to the joint
   * console.log(Array.from(skinDualQuat(positions, joints, weights, bones), (v) => +v.toFixed(6)));
   * // → [ 0.707107, 0.707107, 0 ]
   * ```
   */
  skinDualQuat<A extends BatchArray, O extends BatchArray = BatchResult<A>>(positions: A, joints: JointIndices, weights: BatchArray, bones: BatchArray, options?: BatchOptions<O>): O;
  /**
   * Linear blend skinning with 16-number column-major bone matrices (three.js Skeleton.boneMatrices).
   * @example
   * ```js
   * // the same vertex and weights as skinDualQuat's example, with bone matrices
   * const positions = new Float64Array([1, 0, 0]);
   * const joints = new Uint8Array([0, 1, 0, 0]);
   * const weights = new Float64Array([0.5, 0.5, 0, 0]);
   * const bones = new Float64Array([...toMat4(identity()), ...toMat4(fromAxisAngle([0, 0, 1], Math.PI / 2))]);
   * // averaging matrices pulls the vertex in (the "candy wrapper" of linear blending)
   * console.log(Array.from(skinLinear(positions, joints, weights, bones), (v) => +v.toFixed(6)));
   * // → [ 0.5, 0.5, 0 ]
   * ```
   */
  skinLinear<A extends BatchArray, O extends BatchArray = BatchResult<A>>(positions: A, joints: JointIndices, weights: BatchArray, boneMatrices: BatchArray, options?: BatchOptions<O>): O;
}

/**
 * Loads quatkit/rigid's module once (later calls return the same promise) and
 * resolves to its API; options force a build or pass the .wasm bytes
 * (dist/quatkit_rigid_simd.wasm or _scalar.wasm) for a new instance.
 * @example
 * ```js
 * const rigid = await createRigid({ simd: false });
 * console.log(rigid.build, rigid.formatPose(rigid.identityPose()));
 * // → scalar {q: [1, (0, 0, 0)], t: (0, 0, 0)}
 * ```
 */
export function createRigid(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<QuatkitRigid>;
export default createRigid;

/**
 * Ready on import: `import { composePoses, sclerp } from 'quatkit/rigid'`.  Each is the default instance's
 * member of the same name (documented on {@link QuatkitRigid}).
 */
export declare const {
  build,
  identityPose, makePose, composePoses, invertPose, transformPoint, transformDirection, posesApproxEqual, formatPose, parsePose,
  poseToMat4, poseFromMat4, fromMat4WithoutTranslation, composeTrs, decomposeTrs,
  dualQuatFromPose, dualQuatToPose, multiplyDualQuats, dualQuatConjugate, dualQuatNorm, normalizeDualQuat,
  invertDualQuat, dualQuatExp, dualQuatLog, dualQuatPow, blendDualQuats, dualQuatFromXYZW, dualQuatFromWXYZ,
  dualQuatToXYZW, dualQuatToWXYZ,
  sclerp, toExpCoords, fromExpCoords, toScrew, fromScrew,
  transformPoints, transformPointsEach, composePosePairs, skinDualQuat, skinLinear,
  heapBytes, allocF32, allocF64, HeapArray,
}: QuatkitRigid;
