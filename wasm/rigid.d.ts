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
  /** The pose that does nothing. */
  identityPose(): Pose;
  /** The pose (rotation/‖rotation‖, translation); QuatkitError 'zero_norm' for a zero rotation. */
  makePose(rotation: Quat, translation: Vec3Like): Pose;
  /** a ∘ b: applies b first, then a — (q_a q_b, R_a t_b + t_a), as multiply(a, b) for quaternions. */
  composePoses(a: PoseLike, b: PoseLike): Pose;
  /** The inverse motion (q*, −R* t). */
  invertPose(p: PoseLike): Pose;
  /** R v + t. */
  transformPoint(p: PoseLike, v: Vec3Like): Vec3;
  /** R v (a direction ignores the translation). */
  transformDirection(p: PoseLike, v: Vec3Like): Vec3;
  /** The same motion within tol: rotations equal up to sign (q ≡ −q), translations component-wise. */
  posesApproxEqual(a: PoseLike, b: PoseLike, tol: number): boolean;
  /** "{q: [s, (x, y, z)], t: (tx, ty, tz)}", shortest round-trip numbers. */
  formatPose(p: PoseLike): string;
  /** Reads formatPose's notation (the rotation also as "[w, x, y, z]"); QuatkitError 'parse_error' with the offset. */
  parsePose(text: string): Pose;
  /** [R t; 0 1], column-major; written into `target` (16 numbers or a three.js Matrix4) when given. */
  poseToMat4(p: PoseLike): Mat4;
  poseToMat4<M extends Matrix4Like | number[]>(p: PoseLike, target: M): M;
  /** The pose of a rigid 4×4 (array or Matrix4); QuatkitError 'invalid_argument' (projective) or 'not_a_rotation' (scaled, sheared). */
  poseFromMat4(m: MatrixLike | Matrix4Like, tol?: number): Pose;
  /** fromMat4 for a pure rotation: QuatkitError 'invalid_argument' when m has a translation (use poseFromMat4) or is projective. */
  fromMat4WithoutTranslation(m: MatrixLike | Matrix4Like, tol?: number): Quat;
  /** M = T · R · S, column-major (as three.js Matrix4.compose); written into `target` when given. */
  composeTrs(trs: TrsLike): Mat4;
  composeTrs<M extends Matrix4Like | number[]>(trs: TrsLike, target: M): M;
  /** T, R, S of an affine 4×4: a reflection makes scale.x negative; QuatkitError for shear ('not_a_rotation'), projective rows ('invalid_argument'), zero scales ('zero_norm'). */
  decomposeTrs(m: MatrixLike | Matrix4Like, tol?: number): Trs;
  /** q + ε ½ t q. */
  dualQuatFromPose(p: PoseLike): DualQuat;
  /** The pose of any dual quaternion with a non-zero real part (normalized first). */
  dualQuatToPose(d: DualQuat): Pose;
  /** a b: applies b first (dualQuatFromPose(composePoses(a, b)) = multiplyDualQuats(…)). */
  multiplyDualQuats(a: DualQuat, b: DualQuat): DualQuat;
  /** One of the three conjugates (default 'quaternion': the inverse of a unit dual quaternion). */
  dualQuatConjugate(d: DualQuat, which?: DualQuatConjugate): DualQuat;
  /** ‖σ‖ = ‖r‖ + ε (r·d)/‖r‖. */
  dualQuatNorm(d: DualQuat): DualNumber;
  /** σ/‖σ‖: unit real part and real·dual = 0 (both constraints). */
  normalizeDualQuat(d: DualQuat): DualQuat;
  /** σ⁻¹ = r⁻¹ − ε r⁻¹ d r⁻¹. */
  invertDualQuat(d: DualQuat): DualQuat;
  /** The dual-quaternion exponential (Σ σⁿ/n!). */
  dualQuatExp(d: DualQuat): DualQuat;
  /** The logarithm on the short side (of σ or −σ, whichever has w ≥ 0): exp(log σ) = ±σ. */
  dualQuatLog(d: DualQuat): DualQuat;
  /** σᵗ = exp(t log σ): t of the way along σ's screw, shortest. */
  dualQuatPow(d: DualQuat, t: number): DualQuat;
  /** Dual-quaternion linear blending (Kavan et al. 2007), each influence sign-aligned to the first, normalized. */
  blendDualQuats(influences: readonly DualQuat[], weights: ArrayLike<number>): DualQuat;
  /** From [x, y, z, w, dx, dy, dz, dw]: gl-matrix quat2, scipy as_dual_quat() (scalar last). */
  dualQuatFromXYZW(a: ArrayLike<number>): DualQuat;
  /** From [w, x, y, z, dw, dx, dy, dz]: scipy as_dual_quat(scalar_first=True). */
  dualQuatFromWXYZ(a: ArrayLike<number>): DualQuat;
  /** To [x, y, z, w, dx, dy, dz, dw] (gl-matrix quat2). */
  dualQuatToXYZW(d: DualQuat): number[];
  /** To [w, x, y, z, dw, dx, dy, dz]. */
  dualQuatToWXYZ(d: DualQuat): number[];
  /** Screw linear interpolation a (a⁻¹ b)ᵗ: exact rigid motion, constant screw speed, shortest; slerp for pure rotations, lerp for pure translations. */
  sclerp(a: PoseLike, b: PoseLike, t: number): Pose;
  /** scipy RigidTransform.as_exp_coords: [rx, ry, rz, vx, vy, vz], T = expm([[r]×, v; 0, 0]), |r| ≤ π (the rotation is normalized first). */
  toExpCoords(p: PoseLike): number[];
  /** scipy RigidTransform.from_exp_coords. */
  fromExpCoords(xi: ArrayLike<number>): Pose;
  /** The screw parameters (angle in [0, π]; a pure translation has angle 0 and pitch null). The rotation is normalized first. */
  toScrew(p: PoseLike): Screw;
  /** The pose of a screw (direction normalized; only the moment's part perpendicular to it is used). */
  fromScrew(screw: ScrewLike): Pose;
  /** N points [x, y, z]… by one pose (through its matrix). */
  transformPoints<A extends BatchArray, O extends BatchArray = BatchResult<A>>(pose: PoseLike, points: A, options?: BatchOptions<O>): O;
  /** Point i by pose i; poses are 7 numbers each, [q (options.order), tx, ty, tz]. */
  transformPointsEach<A extends BatchArray, O extends BatchArray = BatchResult<A>>(poses: A, points: BatchArray, options?: BatchOptions<O>): O;
  /** a[i] ∘ b[i] for 7-number poses. */
  composePosePairs<A extends BatchArray, O extends BatchArray = BatchResult<A>>(a: A, b: BatchArray, options?: BatchOptions<O>): O;
  /** Dual-quaternion skinning: positions (3 per vertex), JOINTS_0 and WEIGHTS_0 (4 per vertex), bones as 7-number poses in options.order; nothing written on error. */
  skinDualQuat<A extends BatchArray, O extends BatchArray = BatchResult<A>>(positions: A, joints: JointIndices, weights: BatchArray, bones: BatchArray, options?: BatchOptions<O>): O;
  /** Linear blend skinning with 16-number column-major bone matrices (three.js Skeleton.boneMatrices). */
  skinLinear<A extends BatchArray, O extends BatchArray = BatchResult<A>>(positions: A, joints: JointIndices, weights: BatchArray, boneMatrices: BatchArray, options?: BatchOptions<O>): O;
}

/**
 * Loads quatkit/rigid's module once (later calls return the same promise) and
 * resolves to its API; options force a build or pass the .wasm bytes
 * (dist/quatkit_rigid_simd.wasm or _scalar.wasm) for a new instance.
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
