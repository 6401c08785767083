// `quatkit/motion`: motion over time — keyframe tracks (piecewise slerp and
// squad with times), the C² rotation spline, glTF 2.0 rotation samplers,
// angular velocity along samples, Magnus integration of ω(t) and
// rotate-towards (wasm/js/motion.js over its own WebAssembly module; nothing
// of it is in `import 'quatkit'`).  The quaternion, vector and heap-array
// types are the main entry's (quatkit.d.ts).
import type { Quat, Vec3, Vec3Like, Arc, ComponentOrder, VelocityFrame, Quatkit, HeapKind, HeapArray as MainHeapArray } from './quatkit.js';

export type { Quat, Vec3, Vec3Like, Arc, ComponentOrder, VelocityFrame, HeapKind } from './quatkit.js';
/** A HeapArray of this entry's module (the main entry's type; the value `HeapArray` below is this module's class). */
export type HeapArray<K extends HeapKind = HeapKind> = MainHeapArray<K>;
export { QuatkitError, simdSupported } from './quatkit.js';

/** Arrays of the motion functions: Float32Array, Float64Array or a HeapArray of quatkit/motion's module (read in place; one of another entry is refused: pass its `.array`); one kind per call. sampleTrack (slerp), resampleTrack, gltfSample and angularVelocities run float kernels on float data (a float HeapArray — a glTF accessor in the heap — is read in place); squad sampling (`method: 'squad'`) and rotationSpline compute in double (float data widened) and round their array results to float. */
export type MotionArray = Float32Array | Float64Array | HeapArray;
/** The array kind a motion function returns for inputs of kind A (a HeapArray gives its kind's typed array). */
export type MotionResult<A extends MotionArray> = A extends HeapArray<'f32'> | Float32Array ? Float32Array : Float64Array;

/** Options of the keyframe-track functions. */
export interface TrackOptions<Out extends MotionArray = MotionArray> {
  /** Component order of `rotations` and of returned quaternion arrays: 'wxyz' (default) or 'xyzw'. */
  order?: ComponentOrder;
  /** Outside [t₀, t_N]: false (default) holds the end key; true continues the end segment. */
  extrapolate?: boolean;
  /** Arc per segment of the slerp track: 'shortest' (default; each segment turns by ≤ 180°), 'longest', 'as_given'. */
  path?: Arc;
  /** sampleTrack: 'slerp' (default; piecewise slerp, C⁰) or 'squad' (squad through the timed keys, C¹ in time). */
  method?: 'slerp' | 'squad';
  /** angularVelocities, integrateAngularVelocity: the frame of ω, 'body' (default) or 'world'. */
  frame?: VelocityFrame;
  /** Where to write an array result (same kind, exactly its length; a HeapArray of this module or an ordinary typed array, not a view of the wasm memory, overlapping no input). Returned. */
  out?: Out;
}

/** A C² spline's motion at one time: rotation, and body-frame angular velocity (rad/s) and acceleration (rad/s²). */
export interface SplineMotion {
  rotation: Quat;
  angularVelocity: Vec3;
  angularAcceleration: Vec3;
}
/** A C² spline's motion at many times: 4 numbers per time (in `options.order`), 3 per velocity and acceleration. */
export interface SplineMotionArrays<R extends Float32Array | Float64Array> {
  rotations: R;
  angularVelocities: R;
  angularAccelerations: R;
}

/** The glTF 2.0 `animation.sampler.interpolation` names. */
export type GltfInterpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

/**
 * The motion API of one loaded instance of quatkit/motion's module.  Times
 * are strictly increasing, rotations unit quaternions, 4 numbers per time in
 * `options.order`.  `build`, `allocF32`, `allocF64`, `HeapArray` and
 * `heapBytes` are as on {@link Quatkit}, for this module and its own heap.
 */
export interface QuatkitMotion extends Pick<Quatkit, 'build' | 'allocF32' | 'allocF64' | 'HeapArray' | 'heapBytes'> {
  /**
   * The keyframe track (times, rotations) at `at`: piecewise slerp (shortest arc per segment; scipy's `Slerp`,
   * three.js's linear `QuaternionKeyframeTrack`), or squad through the timed keys with `method: 'squad'` (C¹).
   * Passes through every key exactly.  One time gives a quaternion; an array of times an array of 4 numbers per time,
   * O(N + M) for sorted times.  QuatkitError: unsorted, duplicate or non-finite times ('invalid_argument' /
   * 'non_finite', `position` the index), fewer than two keys, a non-unit key (norm off by more than √ε).
   * @example
   * ```js
   * // a quarter turn about z over two seconds (keys w x y z)
   * const times = new Float64Array([0, 2]);
   * const rotations = new Float64Array([...toArray(identity()), ...toArray(fromAxisAngle([0, 0, 1], Math.PI / 2))]);
   * console.log(format(sampleTrack(times, rotations, 1), 'array_wxyz', 6));
   * console.log(Array.from(sampleTrack(times, rotations, new Float64Array([0.5, 1.5])), (v) => +v.toFixed(6)));
   * // → [0.92388, 0, 0, 0.382683]
   * // → [ 0.980785, 0, 0, 0.19509, 0.83147, 0, 0, 0.55557 ]
   * ```
   */
  sampleTrack(times: MotionArray, rotations: MotionArray, at: number, options?: TrackOptions): Quat;
  sampleTrack<A extends MotionArray, O extends MotionArray = MotionResult<A>>(times: A, rotations: MotionArray, at: MotionArray, options?: TrackOptions<O>): O;
  /**
   * The track at start + k·step for k < count (each time computed, not accumulated): `count` quaternions, 4 numbers each.
   * @example
   * ```js
   * const times = new Float64Array([0, 1]);
   * const rotations = new Float64Array([...toArray(identity()), ...toArray(fromAxisAngle([1, 0, 0], Math.PI))]);
   * // 3 frames, at 0, 0.5 and 1 s
   * console.log(Array.from(resampleTrack(times, rotations, 0, 0.5, 3), (v) => +v.toFixed(6)));
   * // → [ 1, 0, 0, 0, 0.707107, 0.707107, 0, 0, 0, 1, 0, 0 ]
   * ```
   */
  resampleTrack<A extends MotionArray, O extends MotionArray = MotionResult<A>>(times: A, rotations: MotionArray, start: number, step: number, count: number, options?: TrackOptions<O>): O;
  /**
   * The C² rotation spline through the keys (scipy's `RotationSpline` method, iterated to convergence; agrees with
   * scipy 1.10 to ~2e-15): rotation, and angular velocity and acceleration in the BODY frame (ω = R⁻¹Ṙ, what scipy's
   * `spline(t, 1)` and `spline(t, 2)` return; the world frame's are R·ω and R·α).  Clamped outside unless `extrapolate`.
   * @example
   * ```js
   * // keys of a steady 1 rad/s turn about z: the spline turns steadily too
   * const times = new Float64Array([0, 1, 2, 3]);
   * const rotations = new Float64Array([0, 1, 2, 3].flatMap((t) => toArray(fromAxisAngle([0, 0, 1], t))));
   * const m = rotationSpline(times, rotations, 1.5);
   * console.log(angle(m.rotation).toFixed(6), m.angularVelocity.z.toFixed(12), m.angularAcceleration.z.toFixed(12));
   * // → 1.500000 1.000000000000 0.000000000000
   * ```
   */
  rotationSpline(times: MotionArray, rotations: MotionArray, at: number, options?: Omit<TrackOptions, 'out'>): SplineMotion;
  rotationSpline<A extends MotionArray>(times: A, rotations: MotionArray, at: MotionArray, options?: Omit<TrackOptions, 'out'>): SplineMotionArrays<MotionResult<A>>;
  /**
   * A glTF 2.0 rotation sampler at `at`, exactly as the specification's Appendix C defines it: `input` the times,
   * `output` the accessor's floats as glTF stores them (x y z w per key; in-tangent, value, out-tangent per key for
   * CUBICSPLINE), read in place.  LINEAR is the shortest slerp; CUBICSPLINE the Hermite with tangents scaled by the key
   * interval, normalized.  Key times give the stored value; clamped outside.  Returned arrays follow `options.order`.
   * @example
   * ```js
   * // a glTF rotation channel: keys x y z w, the identity then a half turn about z
   * const input = new Float32Array([0, 1]);
   * const output = new Float32Array([0, 0, 0, 1, 0, 0, 1, 0]);
   * console.log(format(gltfSample(input, output, 'LINEAR', 0.5), 'array_wxyz', 6));
   * console.log(format(gltfSample(input, output, 'STEP', 0.5), 'array_wxyz', 6));
   * // → [0.707107, 0, 0, 0.707107]
   * // → [1, 0, 0, 0]
   * ```
   */
  gltfSample(input: MotionArray, output: MotionArray, interpolation: GltfInterpolation, at: number, options?: TrackOptions): Quat;
  gltfSample<A extends MotionArray, O extends MotionArray = MotionResult<A>>(input: A, output: MotionArray, interpolation: GltfInterpolation, at: MotionArray, options?: TrackOptions<O>): O;
  /**
   * Angular velocity (rad/s, 3 numbers per sample) along sampled orientations, by second-order differences of
   * log(qᵢ⁻¹qⱼ) on the rotation group (one-sided at the ends; unequal spacing allowed), in `options.frame`.
   * @example
   * ```js
   * // orientations sampled every 0.5 s while turning about y at 2 rad/s
   * const times = new Float64Array([0, 0.5, 1]);
   * const rotations = new Float64Array([0, 1, 2].flatMap((a) => toArray(fromAxisAngle([0, 1, 0], a))));
   * const omega = angularVelocities(times, rotations);
   * console.log(omega.length, Array.from(omega.subarray(3, 6), (v) => +v.toFixed(12)));
   * // → 9 [ 0, 2, 0 ]
   * ```
   */
  angularVelocities<A extends MotionArray, O extends MotionArray = MotionResult<A>>(times: A, rotations: MotionArray, options?: TrackOptions<O>): O;
  /**
   * `from` turned towards `to` by min(maxAngle, their angle) radians (a rotation angle), on the shortest path: never
   * overshoots; maxAngle ≤ 0 returns `from` (it never moves away, unlike Unity's and glam's negative steps).
   * @example
   * ```js
   * // turn at most 0.1 rad per frame towards the target, never past it
   * const from = identity();
   * const to = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * const step = rotateTowards(from, to, 0.1);
   * console.log(angularDistance(from, step).toFixed(6), angularDistance(step, to).toFixed(6));
   * console.log(format(rotateTowards(from, to, 10), 'array_wxyz', 6));
   * // → 0.100000 1.470796
   * // → [0.707107, 0, 0, 0.707107]
   * ```
   */
  rotateTowards(from: Quat, to: Quat, maxAngle: number, out?: Quat): Quat;
  /**
   * The orientation at t1 of q̇ = ½ q ω(t) (body) or ½ ω(t) q (world) from q0 at t0: `steps` fourth-order Magnus steps
   * (error ÷ 16 when steps double), `omega(t)` called twice per step (at the Gauss nodes).
   * @example
   * ```js
   * // ω(t) = (0, 0, t) rad/s for 2 s: the angle turned is t²/2 = 2 rad
   * const q = integrateAngularVelocity(identity(), (t) => [0, 0, t], 0, 2, 16);
   * console.log(format(q, 'array_wxyz', 9), angle(q).toFixed(9));
   * // → [0.540302306, 0, 0, 0.841470985] 2.000000000
   * ```
   */
  integrateAngularVelocity(q0: Quat, omega: (t: number) => Vec3Like, t0: number, t1: number, steps: number, options?: { frame?: VelocityFrame }): Quat;
}

/**
 * Loads quatkit/motion's module once (later calls return the same promise)
 * and resolves to its API; options force a build or pass the .wasm bytes
 * (dist/quatkit_motion_simd.wasm or _scalar.wasm) for a new instance.
 * @example
 * ```js
 * const motion = await createMotion({ simd: false });
 * console.log(motion.build, format(motion.rotateTowards(identity(), fromAxisAngle([0, 0, 1], 1), 0.25), 'array_wxyz', 6));
 * // → scalar [0.992198, 0, 0, 0.124675]
 * ```
 */
export function createMotion(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<QuatkitMotion>;
export default createMotion;

/**
 * Ready on import: `import { sampleTrack, rotationSpline } from 'quatkit/motion'`.  Each is the default
 * instance's member of the same name (documented on {@link QuatkitMotion}).
 */
export declare const {
  build,
  sampleTrack, resampleTrack, rotationSpline, gltfSample,
  angularVelocities, integrateAngularVelocity, rotateTowards,
  heapBytes, allocF32, allocF64, HeapArray,
}: QuatkitMotion;
