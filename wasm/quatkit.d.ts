// Type declarations for the quatkit npm package (hand-written, checked by
// `tsc --noEmit -p tests/wasm/tsconfig.json` against tests/wasm/types.test-d.ts).
//
// Conventions, as in the C++ core: Hamilton product; active rotations of
// column vectors, v' = q v q⁻¹; `multiply(a, b)` applies b first; radians;
// matrices column-major; Euler angles in scipy's notation ("xyz" extrinsic,
// "XYZ" intrinsic).  Every function validates its arguments: a wrong type is
// a TypeError, a wrong length or a non-finite / out-of-range value a
// RangeError, both naming the function and the argument; degenerate math is
// a QuatkitError carrying the core's error code.  Never a silent NaN.
// Each argument is read exactly once (getters, Proxy traps and `next()` run
// once, before the core is called, and may themselves call quatkit); typed
// arrays are measured by the engine's own getters, not their `length`; an
// `out` is written last; a frozen or sealed one is refused before any write.

/** A quaternion w + xi + yj + zk (the sheet's [s, (x, y, z)], s = w). A plain object, passed by value. */
export interface Quat {
  w: number;
  x: number;
  y: number;
  z: number;
}

/** A 3-D vector result: a plain {x, y, z} object. */
export interface Vec3 {
  x: number;
  y: number;
  z: number;
}

/** Where a vector result may be written: an {x, y, z} object (a three.js Vector3 too), or x, y, z by index into an array of 3 or a gl-matrix vec3. */
export type Vec3Out = Vec3 | number[] | Float32Array | Float64Array;

/** A 3-D vector argument: an {x, y, z} object, or an [x, y, z] array or typed array. */
export type Vec3Like = { readonly x: number; readonly y: number; readonly z: number } | readonly [number, number, number] | Float32Array | Float64Array;

/** Nine numbers, column-major: element (row r, column c) is at index c * 3 + r. */
export type Mat3 = number[];
/** Sixteen numbers, column-major (translation in 12, 13, 14). */
export type Mat4 = number[];
/** A matrix argument: an array or typed array of 9 (Mat3) or 16 (Mat4) numbers, column-major. */
export type MatrixLike = readonly number[] | Float32Array | Float64Array;

/** Which arc slerp/nlerp follow: shortest (default), longest, or b as given, sign included (the sheet's formula). */
export type Arc = 'shortest' | 'longest' | 'as_given';
/** Text notations: the sheet's "[s, (x, y, z)]", Hamilton's "w + xi + yj + zk", or "[w, x, y, z]". */
export type Notation = 'sheet' | 'hamilton' | 'array_wxyz';
/** Component order of quaternion arrays: wxyz (scalar first) or xyzw (gl-matrix, three.js, glTF). */
export type ComponentOrder = 'wxyz' | 'xyzw';
/** The frame an angular velocity is expressed in: the rotating body's own axes, or the fixed world axes. */
export type VelocityFrame = 'body' | 'world';
/** Which local axis lookRotation points along `forward`: −Z (OpenGL/glTF cameras, the default) or +Z. */
export type ForwardAxis = '-z' | '+z';
/** The 12 axis sequences extrinsic (about the fixed axes, lower case)… */
export type ExtrinsicSequence = 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx' | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz';
/** …and intrinsic (about the moving axes, upper case), scipy's notation. */
export type IntrinsicSequence = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
/** One of the 24 Euler conventions. */
export type EulerSequence = ExtrinsicSequence | IntrinsicSequence;

/** The core's error codes (quatkit::errc). */
export type ErrorCode = 'zero_norm' | 'non_finite' | 'parallel_vectors' | 'not_a_rotation' | 'empty_input' | 'parse_error' | 'invalid_argument';

/**
 * A degenerate-math failure reported by the C++ core: zero quaternion, zero axis, not a rotation, parse failure, …
 * @example
 * ```js
 * try {
 *   normalize(fromWXYZ([0, 0, 0, 0]));
 * } catch (e) {
 *   console.log(e instanceof QuatkitError, e.code, e.message);
 * }
 * // → true zero_norm normalize: q is the zero quaternion
 * ```
 */
export class QuatkitError extends Error {
  /** Made by the library; `position` defaults to 0. */
  constructor(message: string, code: ErrorCode, position?: number);
  /** The core's error code. */
  readonly code: ErrorCode;
  /** For parse errors the offset in the text (UTF-16 code units); for mean/alignVectors the element's index; else 0. */
  readonly position: number;
}

/** Element type of a HeapArray: 'f32' (Float32Array view) or 'f64' (Float64Array view). */
export type HeapKind = 'f32' | 'f64';
type ViewOf<K extends HeapKind> = K extends 'f32' ? Float32Array : Float64Array;

/**
 * A typed array living in the wasm heap: the zero-copy input and output of
 * the batch functions.  Free it with dispose(); a FinalizationRegistry frees
 * forgotten ones when they are garbage-collected (a safety net, not a
 * schedule).  Using a disposed HeapArray is a TypeError.
 *
 * Ownership: every view it lends (`array`, and any subarray of it) holds the
 * HeapArray, so the memory is never freed by the registry while one is
 * reachable — keeping only `qk.allocF64(n).array` is safe.  dispose() frees
 * at once: views lent before must not be used after it (batch functions
 * refuse them).  Only HeapArrays of the instance that made them are accepted.
 */
export interface HeapArray<K extends HeapKind = HeapKind> {
  /**
   * A view of the heap memory: a HeapFloat32Array / HeapFloat64Array, a
   * subclass of Float32Array / Float64Array that keeps this HeapArray alive
   * (its slice(), map() and Float64Array.from copies are ordinary arrays).  It
   * is re-made when the memory has grown, which detaches the old one (length
   * 0): re-read it after other quatkit calls rather than keeping it across them.
   */
  readonly array: ViewOf<K>;
  /** Number of scalars. */
  readonly length: number;
  readonly kind: K;
  /** True after dispose(). */
  readonly disposed: boolean;
  /** Frees the memory now. Idempotent. */
  dispose(): void;
}
/** The HeapArray class of one loaded module (for instanceof, or `new HeapArray('f32', n)`). */
export interface HeapArrayConstructor {
  /** `length` scalars of `kind` in the wasm heap, as allocF32 / allocF64 make them. */
  new <K extends HeapKind>(kind: K, length: number): HeapArray<K>;
  readonly prototype: HeapArray;
}

/**
 * Data the batch functions accept: Float32Array (float kernels), Float64Array (double kernels), or a HeapArray of either.
 * A typed array over the wasm memory itself must lie inside a live HeapArray (it is used in place), and an
 * `out` in the heap must be exactly an input or not overlap it (RangeError otherwise).
 */
export type BatchArray = Float32Array | Float64Array | HeapArray;
/**
 * What a batch function returns for first input A when no `options.out` is
 * given: a new array of A's kind — a HeapArray when A is one.  (When another
 * input is a HeapArray the result is one too.)  With `options.out`, that.
 */
export type BatchResult<A extends BatchArray> = A extends HeapArray<infer K> ? HeapArray<K> : A extends Float32Array ? Float32Array : Float64Array;

/**
 * Matrix layout of the conversions: 'column-major' (default: OpenGL, gl-matrix, three.js, Eigen;
 * element (r, c) at c·n + r) or 'row-major' (numpy, scipy: element (r, c) at r·n + c; a numpy
 * matrix read column-major is the inverse rotation).
 */
export interface LayoutOptions {
  layout?: 'column-major' | 'row-major';
}

/** Options of the batch functions. */
export interface BatchOptions<Out extends BatchArray = BatchArray> {
  /** Component order of the quaternion arrays (default 'wxyz'). */
  order?: ComponentOrder;
  /** Where to write the result: same kind as the input and exactly the result's length; must be a HeapArray when an input is one. Returned. */
  out?: Out;
}

/** Euler angles: angle n about axis letter n of the convention, radians, and whether the rotation is at gimbal lock (then the third angle is 0, as in scipy). */
export interface EulerAngles {
  angles: [number, number, number];
  gimbalLock: boolean;
}

/** Options of the functions that take or return angles: `{ degrees: true }` for degrees instead of radians (converted by the core's radians_from_degrees / degrees_from_radians; a rotation vector's components each). */
export interface AngleOptions {
  degrees?: boolean;
}

/**
 * The API: what `createQuatkit()` resolves to, and (member by member) the named exports of the main entry.
 * Every member has an example in its documentation, run by `npm test -- docs` (tests/docs/).
 */
export interface Quatkit {
  /**
   * Which WebAssembly build is running, as the loaded binary says (also when `wasmBinary` was the other build's).
   * @example
   * ```js
   * console.log(build);
   * // → simd
   * ```
   */
  readonly build: 'simd' | 'scalar';

  // ---- construction and component order ----
  /**
   * The identity [1, (0, 0, 0)] (a new object).
   * @example
   * ```js
   * console.log(identity());
   * // → { w: 1, x: 0, y: 0, z: 0 }
   * ```
   */
  identity(): Quat;
  /**
   * From [w, x, y, z] (scalar first).
   * @example
   * ```js
   * console.log(fromWXYZ([0.5, 0.5, 0.5, 0.5]));
   * // → { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }
   * ```
   */
  fromWXYZ(array: ArrayLike<number>): Quat;
  /**
   * From [x, y, z, w] (scalar last: gl-matrix, three.js, glTF).
   * @example
   * ```js
   * // a three.js / glTF quaternion, scalar last
   * console.log(fromXYZW([0, 0, 0.6, 0.8]));
   * // → { w: 0.8, x: 0, y: 0, z: 0.6 }
   * ```
   */
  fromXYZW(array: ArrayLike<number>): Quat;
  /**
   * [s, v]: the sheet's notation, scalar part and vector part.
   * @example
   * ```js
   * console.log(fromScalarVector(0.8, [0, 0.6, 0]));
   * // → { w: 0.8, x: 0, y: 0.6, z: 0 }
   * ```
   */
  fromScalarVector(s: number, v: Vec3Like): Quat;
  /**
   * The components in the given order (default 'wxyz').
   * @example
   * ```js
   * const q = fromWXYZ([0.8, 0, 0, 0.6]);
   * console.log(toArray(q), toArray(q, 'xyzw'));
   * // → [ 0.8, 0, 0, 0.6 ] [ 0, 0, 0.6, 0.8 ]
   * ```
   */
  toArray(q: Quat, order?: ComponentOrder): [number, number, number, number];

  // ---- algebra (sheet §3–4) ----
  /**
   * a + b, component-wise. QuatkitError 'non_finite' if it overflows.
   * @example
   * ```js
   * console.log(add(fromWXYZ([1, 2, 3, 4]), fromWXYZ([0.5, 0.5, 0.5, 0.5])));
   * // → { w: 1.5, x: 2.5, y: 3.5, z: 4.5 }
   * ```
   */
  add(a: Quat, b: Quat, out?: Quat): Quat;
  /**
   * a − b, component-wise.
   * @example
   * ```js
   * console.log(subtract(fromWXYZ([1, 2, 3, 4]), fromWXYZ([0.5, 0.5, 0.5, 0.5])));
   * // → { w: 0.5, x: 1.5, y: 2.5, z: 3.5 }
   * ```
   */
  subtract(a: Quat, b: Quat, out?: Quat): Quat;
  /**
   * −q: the same rotation as q, a different quaternion.
   * @example
   * ```js
   * const q = fromWXYZ([0.8, 0, 0.6, 0]);
   * console.log(negate(q), sameRotation(q, negate(q), 0));
   * // → { w: -0.8, x: -0, y: -0.6, z: -0 } true
   * ```
   */
  negate(q: Quat, out?: Quat): Quat;
  /**
   * k·q.
   * @example
   * ```js
   * console.log(scale(fromWXYZ([1, 2, 3, 4]), 0.5));
   * // → { w: 0.5, x: 1, y: 1.5, z: 2 }
   * ```
   */
  scale(q: Quat, k: number): Quat;
  /**
   * q / k; k = 0 is a RangeError.
   * @example
   * ```js
   * console.log(divide(fromWXYZ([1, 2, 3, 4]), 2));
   * // → { w: 0.5, x: 1, y: 1.5, z: 2 }
   * ```
   */
  divide(q: Quat, k: number): Quat;
  /**
   * The Hamilton product a·b (as rotations: b first, then a). Writes into `out` when given (no allocation) and returns it.
   * @example
   * ```js
   * // i·j = k, j·i = −k: not commutative
   * const i = fromWXYZ([0, 1, 0, 0]), j = fromWXYZ([0, 0, 1, 0]);
   * console.log(multiply(i, j), multiply(j, i));
   * // → { w: 0, x: 0, y: 0, z: 1 } { w: 0, x: 0, y: 0, z: -1 }
   * ```
   */
  multiply(a: Quat, b: Quat, out?: Quat): Quat;
  /**
   * compose(second, first) = second·first: the rotation that applies `first`, then `second`.
   * @example
   * ```js
   * // a quarter turn about z first, then a half turn about x
   * const first = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * const second = fromAxisAngle([1, 0, 0], Math.PI);
   * console.log(format(compose(second, first), 'array_wxyz', 6));
   * // → [4.32978e-17, 0.707107, -0.707107, 4.32978e-17]
   * ```
   */
  compose(second: Quat, first: Quat, out?: Quat): Quat;
  /**
   * The 4-D dot product.
   * @example
   * ```js
   * console.log(dot(fromWXYZ([1, 2, 3, 4]), fromWXYZ([0.5, 0.5, 0.5, 0.5])));
   * // → 5
   * ```
   */
  dot(a: Quat, b: Quat): number;
  /**
   * ‖q‖, without overflow or underflow.
   * @example
   * ```js
   * console.log(norm(fromWXYZ([1, 2, 2, 4])), norm(fromWXYZ([1e300, 1e300, 0, 0])));
   * // → 5 1.4142135623730952e+300
   * ```
   */
  norm(q: Quat): number;
  /**
   * ‖q‖² (what Boost.Math and numpy-quaternion call `norm`).
   * @example
   * ```js
   * console.log(squaredNorm(fromWXYZ([1, 2, 2, 4])));
   * // → 25
   * ```
   */
  squaredNorm(q: Quat): number;
  /**
   * [s, −v]; for a unit quaternion also its inverse.
   * @example
   * ```js
   * console.log(conjugate(fromWXYZ([1, 2, 3, 4])));
   * // → { w: 1, x: -2, y: -3, z: -4 }
   * ```
   */
  conjugate(q: Quat, out?: Quat): Quat;
  /**
   * q⁻¹; QuatkitError 'zero_norm' for the zero quaternion.
   * @example
   * ```js
   * const q = fromWXYZ([1, 1, 0, 0]);
   * console.log(inverse(q), multiply(q, inverse(q)));
   * // → { w: 0.5, x: -0.5, y: -0, z: -0 } { w: 1, x: 0, y: 0, z: 0 }
   * ```
   */
  inverse(q: Quat, out?: Quat): Quat;
  /**
   * q / ‖q‖; QuatkitError 'zero_norm' for the zero quaternion.
   * @example
   * ```js
   * console.log(normalize(fromWXYZ([1, 0, 0, 1])));
   * // → { w: 0.7071067811865475, x: 0, y: 0, z: 0.7071067811865475 }
   * ```
   */
  normalize(q: Quat, out?: Quat): Quat;
  /**
   * |‖q‖ − 1| ≤ tol (default: the core's 16 ε).
   * @example
   * ```js
   * console.log(isUnit(fromWXYZ([0.6, 0, 0.8, 0])), isUnit(fromWXYZ([1, 0, 0, 1])));
   * // → true false
   * ```
   */
  isUnit(q: Quat, tol?: number): boolean;
  /**
   * max |aᵢ − bᵢ| ≤ tol (q and −q are not equal here; see sameRotation).
   * @example
   * ```js
   * const q = fromWXYZ([0.6, 0, 0.8, 0]);
   * console.log(approxEqual(q, fromWXYZ([0.6, 0, 0.8000001, 0]), 1e-6), approxEqual(q, negate(q), 1e-6));
   * // → true false
   * ```
   */
  approxEqual(a: Quat, b: Quat, tol: number): boolean;
  /**
   * a ≈ b or a ≈ −b within tol: the same rotation.
   * @example
   * ```js
   * const q = fromWXYZ([0.6, 0, 0.8, 0]);
   * console.log(sameRotation(q, negate(q), 1e-12));
   * // → true
   * ```
   */
  sameRotation(a: Quat, b: Quat, tol: number): boolean;
  /**
   * The representative of {q, −q} with w > 0 (ties broken on x, y, z); signed zeros cleared.
   * @example
   * ```js
   * console.log(canonical(fromWXYZ([-0.6, 0, -0.8, 0])));
   * // → { w: 0.6, x: 0, y: 0.8, z: 0 }
   * ```
   */
  canonical(q: Quat, out?: Quat): Quat;

  // ---- rotation of vectors, axis–angle, rotation vector ----
  /**
   * v' = q v q⁻¹ for a unit q, fast form (a non-unit q also scales: use rotateSandwich).
   * Writes into `out` when given — an {x, y, z} object (a three.js Vector3 too) or an
   * array / Float32Array / Float64Array of 3 (a gl-matrix vec3) — and returns it.
   * @example
   * ```js
   * // a quarter turn about +z takes +x to +y
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * console.log(rotate(q, [1, 0, 0]));
   * // → { x: 2.220446049250313e-16, y: 1, z: 0 }
   * ```
   */
  rotate<O extends Vec3Out = Vec3>(q: Quat, v: Vec3Like, out?: O): O;
  /**
   * q v q⁻¹ evaluated literally: a rotation by q/‖q‖ for any non-zero q. `out` as for rotate.
   * @example
   * ```js
   * // a non-unit quaternion still rotates (by q/‖q‖)
   * console.log(rotateSandwich(fromWXYZ([2, 0, 0, 2]), [1, 0, 0]));
   * // → { x: 0, y: 0.9999999999999998, z: 0 }
   * ```
   */
  rotateSandwich<O extends Vec3Out = Vec3>(q: Quat, v: Vec3Like, out?: O): O;
  /**
   * The inverse rotation q⁻¹ v q, for unit q. `out` as for rotate.
   * @example
   * ```js
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * console.log(rotateInverse(q, [0, 1, 0]));
   * // → { x: 1, y: 2.220446049250313e-16, z: 0 }
   * ```
   */
  rotateInverse<O extends Vec3Out = Vec3>(q: Quat, v: Vec3Like, out?: O): O;
  /**
   * The rotation by `angle` radians about `axis` (any non-zero length; right-hand rule); QuatkitError 'zero_norm' for a zero axis.
   * Its sin and cos are the engine's `Math.sin` / `Math.cos`, as everywhere in the package (docs/conventions.md: the same
   * bits as the formula written in JavaScript in this engine; a native build may differ in the last bit).
   * @example
   * ```js
   * console.log(fromAxisAngle([0, 0, 2], 90, { degrees: true }));
   * // → { w: 0.7071067811865476, x: 0, y: 0, z: 0.7071067811865475 }
   * ```
   */
  fromAxisAngle(axis: Vec3Like, angle: number, options?: AngleOptions): Quat;
  /**
   * Unit axis and angle in [0, π] (q and −q agree); the identity gives axis (1, 0, 0), angle 0.
   * @example
   * ```js
   * console.log(toAxisAngle(fromWXYZ([0.5, 0.5, 0.5, 0.5]), { degrees: true }));
   * // → {
   * // →   axis: {
   * // →     x: 0.5773502691896258,
   * // →     y: 0.5773502691896258,
   * // →     z: 0.5773502691896258
   * // →   },
   * // →   angle: 119.99999999999999
   * // → }
   * ```
   */
  toAxisAngle(q: Quat, options?: AngleOptions): { axis: Vec3; angle: number };
  /**
   * The rotation angle of q, in [0, π] (or [0, 180] with { degrees: true }).
   * @example
   * ```js
   * console.log(angle(fromWXYZ([0.5, 0.5, 0.5, 0.5]), { degrees: true }));
   * // → 119.99999999999999
   * ```
   */
  angle(q: Quat, options?: AngleOptions): number;
  /**
   * The rotation by ‖r‖ radians about r/‖r‖ (scipy's from_rotvec).
   * @example
   * ```js
   * console.log(fromRotationVector([0, Math.PI, 0]));
   * // → { w: 6.123233995736766e-17, x: 0, y: 1, z: 0 }
   * ```
   */
  fromRotationVector(r: Vec3Like, options?: AngleOptions): Quat;
  /**
   * θ n̂ with θ ∈ [0, π] (scipy's as_rotvec); QuatkitError 'zero_norm' for the zero quaternion.
   * @example
   * ```js
   * console.log(toRotationVector(fromAxisAngle([0, 0, 1], 90, { degrees: true }), { degrees: true }));
   * // → { x: 0, y: 0, z: 89.99999999999999 }
   * ```
   */
  toRotationVector(q: Quat, options?: AngleOptions): Vec3;

  // ---- matrices ----
  /**
   * The sheet's M_q (assumes unit q), column-major.
   * @example
   * ```js
   * // column-major: the first three numbers are the image of +x
   * console.log(toMat3(fromAxisAngle([0, 0, 1], Math.PI / 2)).map((m) => Math.round(m)));
   * // → [
   * // →   0, 1, 0, -1, 0,
   * // →   0, 0, 0,  1
   * // → ]
   * ```
   */
  toMat3(q: Quat, options?: LayoutOptions): Mat3;
  /**
   * The rotation matrix of q/‖q‖ for any non-zero q (the zero quaternion gives the identity).
   * @example
   * ```js
   * console.log(toMat3Normalized(fromWXYZ([2, 0, 0, 2])).map((m) => Math.round(m)));
   * // → [
   * // →   0, 1, 0, -1, 0,
   * // →   0, 0, 0,  1
   * // → ]
   * ```
   */
  toMat3Normalized(q: Quat, options?: LayoutOptions): Mat3;
  /**
   * The 4×4 transform "rotate by q, then translate by `translation`" (default none), column-major.
   * @example
   * ```js
   * console.log(toMat4(identity(), [1, 2, 3]));
   * // → [
   * // →   1, 0, 0, 0, 0, 1,
   * // →   0, 0, 0, 0, 1, 0,
   * // →   1, 2, 3, 1
   * // → ]
   * ```
   */
  toMat4(q: Quat, translation?: Vec3Like, options?: LayoutOptions): Mat4;
  /**
   * The quaternion (w ≥ 0) of a rotation matrix, checked: QuatkitError 'not_a_rotation' unless orthogonal with det 1 within tol (default √ε ≈ 1.5e-8).
   * @example
   * ```js
   * // column-major, the columns are the images of x, y, z
   * console.log(fromMat3([0, 1, 0, -1, 0, 0, 0, 0, 1]));
   * // → { w: 0.7071067811865475, x: 0, y: 0, z: 0.7071067811865475 }
   * ```
   */
  fromMat3(m: MatrixLike, tol?: number, options?: LayoutOptions): Quat;
  /**
   * The quaternion of the rotation nearest to any matrix (polar decomposition); QuatkitError 'zero_norm' for the zero matrix.
   * @example
   * ```js
   * // a rotation matrix with rounding noise, and scaled by 2
   * console.log(format(fromMat3Orthogonalized([0, 2.001, 0, -2, 0, 0, 0, 0, 2]), 'array_wxyz', 6));
   * // → [0.707107, 0, 0, 0.707107]
   * ```
   */
  fromMat3Orthogonalized(m: MatrixLike, options?: LayoutOptions): Quat;
  /**
   * fromMat3 of the upper-left 3×3 block of a 4×4 matrix (16 numbers, column-major).
   * @example
   * ```js
   * console.log(fromMat4([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]));
   * // → { w: 0.7071067811865475, x: 0, y: 0, z: 0.7071067811865475 }
   * ```
   */
  fromMat4(m: MatrixLike, tol?: number, options?: LayoutOptions): Quat;
  /**
   * max |(MᵀM − I)ᵢⱼ|: 0 for a rotation or a reflection.
   * @example
   * ```js
   * console.log(orthogonalityError([1, 0, 0, 0, 1, 0, 0, 0, 1]), orthogonalityError([2, 0, 0, 0, 1, 0, 0, 0, 1]));
   * // → 0 3
   * ```
   */
  orthogonalityError(m: MatrixLike): number;
  /**
   * det M.
   * @example
   * ```js
   * console.log(determinant([1, 0, 0, 0, 1, 0, 0, 0, -1]));
   * // → -1
   * ```
   */
  determinant(m: MatrixLike): number;
  /**
   * orthogonalityError ≤ tol and |det − 1| ≤ tol.
   * @example
   * ```js
   * // a reflection is orthogonal but not a rotation
   * console.log(isRotation([0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-9), isRotation([1, 0, 0, 0, 1, 0, 0, 0, -1], 1e-9));
   * // → true false
   * ```
   */
  isRotation(m: MatrixLike, tol: number): boolean;

  // ---- interpolation, exp / log / pow ----
  /**
   * Spherical interpolation, constant speed, shortest arc by default; inputs normalized, result unit; t outside [0, 1] extrapolates.
   * Its atan2, sin and cos are the engine's `Math` functions, as everywhere in the package (docs/conventions.md).
   * @example
   * ```js
   * const a = identity();
   * const b = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * console.log(angle(slerp(a, b, 0.5), { degrees: true }), angle(slerp(a, b, 0.5, 'longest'), { degrees: true }));
   * // → 45.00000000000001 135
   * ```
   */
  slerp(a: Quat, b: Quat, t: number, out: Quat): Quat;
  slerp(a: Quat, b: Quat, t: number, arc?: Arc, out?: Quat): Quat;
  /**
   * Normalized linear interpolation: slerp's path and endpoints, not constant speed, cheaper.
   * @example
   * ```js
   * const a = identity();
   * const b = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * console.log(format(nlerp(a, b, 0.25), 'array_wxyz', 6));
   * // → [0.98229, 0, 0, 0.187366]
   * ```
   */
  nlerp(a: Quat, b: Quat, t: number, out: Quat): Quat;
  nlerp(a: Quat, b: Quat, t: number, arc?: Arc, out?: Quat): Quat;
  /**
   * Shoemake's squad from q1 (t = 0) to q2 (t = 1) shaped by control points s1, s2 (keys must be sign-consistent).
   * @example
   * ```js
   * const keys = makeSignConsistent([identity(), fromAxisAngle([0, 0, 1], 1), fromAxisAngle([0, 0, 1], 2)]);
   * const s1 = squadControlPoint(keys[0], keys[0], keys[1]);
   * const s2 = squadControlPoint(keys[0], keys[1], keys[2]);
   * console.log(angle(squad(keys[0], keys[1], s1, s2, 0.5)).toFixed(6));
   * // → 0.437500
   * ```
   */
  squad(q1: Quat, q2: Quat, s1: Quat, s2: Quat, t: number): Quat;
  /**
   * The inner control point at key q between its neighbours (duplicate the end key at the ends).
   * @example
   * ```js
   * const k = [identity(), fromAxisAngle([0, 0, 1], 1), fromAxisAngle([0, 0, 1], 2)];
   * // keys on one axis, evenly spaced: the control point is the key itself
   * console.log(sameRotation(squadControlPoint(k[0], k[1], k[2]), k[1], 1e-12));
   * // → true
   * ```
   */
  squadControlPoint(prev: Quat, q: Quat, next: Quat): Quat;
  /**
   * The C¹ squad spline through `keys`, on segment i (keys[i] at t = 0, keys[i+1] at t = 1). QuatkitError 'empty_input' for no keys.
   * @example
   * ```js
   * const keys = [identity(), fromAxisAngle([0, 0, 1], 1), fromAxisAngle([0, 0, 1], 2)];
   * console.log(angle(squadKeys(keys, 1, 0.5)).toFixed(6));
   * // → 1.562500
   * ```
   */
  squadKeys(keys: readonly Quat[], i: number, t: number): Quat;
  /**
   * The keys with signs flipped where needed so that consecutive dots are ≥ 0 (new objects).
   * @example
   * ```js
   * const q = fromAxisAngle([0, 0, 1], 0.1);
   * console.log(makeSignConsistent([q, negate(q)]).map((k) => k.w > 0));
   * // → [ true, true ]
   * ```
   */
  makeSignConsistent(keys: readonly Quat[]): Quat[];
  /**
   * The quaternion exponential e^w [cos‖v‖, sin‖v‖ v/‖v‖].
   * @example
   * ```js
   * // exp of a pure quaternion (0, θ n̂) is the rotation by 2θ about n̂
   * console.log(exp(fromWXYZ([0, 0, 0, Math.PI / 4])));
   * // → { w: 0.7071067811865476, x: 0, y: 0, z: 0.7071067811865475 }
   * ```
   */
  exp(q: Quat): Quat;
  /**
   * The principal logarithm [ln‖q‖, φ v/‖v‖]; QuatkitError 'zero_norm' for zero.
   * @example
   * ```js
   * console.log(log(fromAxisAngle([0, 0, 1], Math.PI / 2)));
   * // → { w: 0, x: 0, y: 0, z: 0.7853981633974483 }
   * ```
   */
  log(q: Quat): Quat;
  /**
   * qᵗ = exp(t log q).
   * @example
   * ```js
   * // a third of a half turn
   * console.log(angle(pow(fromAxisAngle([1, 0, 0], Math.PI), 1 / 3), { degrees: true }));
   * // → 59.999999999999986
   * ```
   */
  pow(q: Quat, t: number): Quat;

  // ---- Euler angles ----
  /**
   * The 24 conventions, extrinsic "xyz" … "zyz" then intrinsic "XYZ" … "ZYZ".
   * @example
   * ```js
   * console.log(eulerConventions.length, eulerConventions.slice(0, 3), eulerConventions.slice(12, 15));
   * // → 24 [ 'xyz', 'xzy', 'yxz' ] [ 'XYZ', 'XZY', 'YXZ' ]
   * ```
   */
  readonly eulerConventions: readonly EulerSequence[];
  /**
   * The rotation of Euler angles [a, b, c] (radians, angle n about axis letter n), as scipy's from_euler. A malformed `seq` is a RangeError.
   *
   * The angles come in the order of the sequence, not by axis: other libraries' calls port as
   * - three.js `new Euler(x, y, z, 'ZYX')` → `fromEuler([z, y, x], 'ZYX')` (its orders are intrinsic);
   * - gl-matrix `quat.fromEuler(out, x, y, z, 'zyx')` (degrees) → `fromEuler([z, y, x], 'ZYX', { degrees: true })`;
   * - Unity `Quaternion.Euler(x, y, z)` (degrees) → `fromEuler([z, x, y], 'zxy', { degrees: true })` (Unity's frame is left-handed);
   * - ROS `setRPY(roll, pitch, yaw)` → `fromEuler([roll, pitch, yaw], 'xyz')`;
   * - Blender `Euler((x, y, z), 'XYZ')` → `fromEuler([x, y, z], 'xyz')` (modes are extrinsic; angles in the mode's order);
   * - Unreal `FRotator(pitch, yaw, roll)` (degrees) → `fromEuler([yaw, -pitch, -roll], 'ZYX', { degrees: true })` (the same X, Y, Z, W; Unreal's frame is left-handed);
   * - scipy `from_euler('ZYX', [a, b, c])` → `fromEuler([a, b, c], 'ZYX')`.
   * The README's "Euler angles from other libraries" has the table, checked by tests/wasm/interop.test.js.
   * @example
   * ```js
   * // three.js: new Euler(0.1, 0.2, 0.3, 'ZYX') — angles by axis, intrinsic z then y then x
   * const q = fromEuler([0.3, 0.2, 0.1], 'ZYX');
   * console.log(format(q, 'array_wxyz', 6));
   * // → [0.983347, 0.0342708, 0.106021, 0.143572]
   * ```
   */
  fromEuler(angles: readonly [number, number, number] | ArrayLike<number>, seq: EulerSequence, options?: AngleOptions): Quat;
  /**
   * The Euler angles of q with scipy's ranges and gimbal-lock choice (as_euler).
   * @example
   * ```js
   * const q = fromEuler([30, 20, 10], 'ZYX', { degrees: true });
   * console.log(toEuler(q, 'ZYX', { degrees: true }).angles.map((a) => +a.toFixed(9)));
   * // at gimbal lock the third angle is 0, as in scipy
   * console.log(toEuler(fromEuler([0.5, Math.PI / 2, 0.2], 'ZYX'), 'ZYX'));
   * // → [ 30, 20, 10 ]
   * // → { angles: [ 0.3, 1.5707963267948966, 0 ], gimbalLock: true }
   * ```
   */
  toEuler(q: Quat, seq: EulerSequence, options?: AngleOptions): EulerAngles;

  // ---- geometry ----
  /**
   * The angle in [0, π] of the rotation taking a to b.
   * @example
   * ```js
   * const a = fromAxisAngle([0, 0, 1], 10, { degrees: true });
   * const b = fromAxisAngle([0, 0, 1], 350, { degrees: true });
   * console.log(angularDistance(a, b, { degrees: true }));
   * // → 20
   * ```
   */
  angularDistance(a: Quat, b: Quat, options?: AngleOptions): number;
  /**
   * The shortest-arc rotation taking direction `from` to direction `to`.
   * @example
   * ```js
   * const q = fromTwoVectors([1, 0, 0], [0, 0, 5]);
   * console.log(rotate(q, [1, 0, 0]));
   * // → { x: -2.220446049250313e-16, y: 0, z: 1.0000000000000002 }
   * ```
   */
  fromTwoVectors(from: Vec3Like, to: Vec3Like): Quat;
  /**
   * The orientation whose local −Z (or +Z) looks along `forward` with local +Y towards `up`; QuatkitError 'parallel_vectors' when they are parallel.
   * @example
   * ```js
   * // a camera at the origin looking down +x, up +y: its local -z points along +x
   * const q = lookRotation([1, 0, 0], [0, 1, 0]);
   * console.log(rotate(q, [0, 0, -1]));
   * // → { x: 0.9999999999999998, y: 0, z: -2.220446049250313e-16 }
   * ```
   */
  lookRotation(forward: Vec3Like, up: Vec3Like, forwardAxis?: ForwardAxis): Quat;
  /**
   * q = swing·twist, twist about `axis`, swing about an axis perpendicular to it.
   * @example
   * ```js
   * const q = fromEuler([0.4, 0.3, 0], 'ZYX');
   * const { swing, twist } = swingTwist(q, [0, 0, 1]);
   * console.log(angle(twist).toFixed(6), sameRotation(multiply(swing, twist), q, 1e-12));
   * // → 0.400000 true
   * ```
   */
  swingTwist(q: Quat, axis: Vec3Like): { swing: Quat; twist: Quat };

  // ---- sets ----
  /**
   * The weighted mean rotation (Markley et al. 2007), w ≥ 0; signs of the inputs do not matter. Errors name the element: "mean: `quats[3]` …".
   * @example
   * ```js
   * const qs = [fromAxisAngle([0, 0, 1], 0.1), fromAxisAngle([0, 0, 1], 0.3), negate(fromAxisAngle([0, 0, 1], 0.2))];
   * console.log(angle(mean(qs)).toFixed(6));
   * // → 0.200000
   * ```
   */
  mean(quats: readonly Quat[], weights?: readonly number[] | Float64Array | Float32Array): Quat;
  /**
   * The rotation q minimizing Σ wᵢ‖toᵢ − rotate(q, fromᵢ)‖² (Wahba's problem): maps `from` onto `to`.
   * @example
   * ```js
   * const q = fromAxisAngle([1, 1, 1], 1);
   * const from = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
   * const to = from.map((v) => rotate(q, v));
   * console.log(sameRotation(alignVectors(from, to), q, 1e-12));
   * // → true
   * ```
   */
  alignVectors(from: readonly Vec3Like[], to: readonly Vec3Like[], weights?: readonly number[] | Float64Array | Float32Array): Quat;

  // ---- random ----
  /**
   * The uniformly random rotation (Shoemake) for u1 ∈ [0, 1] and any finite u2, u3.
   * @example
   * ```js
   * // seeded: the three uniform numbers are yours
   * console.log(randomRotation(0.5, 0.25, 0.75));
   * console.log(isUnit(randomRotation()));
   * // → {
   * // →   w: 0.7071067811865476,
   * // →   x: 4.329780281177467e-17,
   * // →   y: -0.7071067811865476,
   * // →   z: -1.29893408435324e-16
   * // → }
   * // → true
   * ```
   */
  randomRotation(u1: number, u2: number, u3: number): Quat;
  /** A uniformly random rotation drawing three numbers in [0, 1) from `next` (default Math.random), in the order u1, u2, u3. */
  randomRotation(next?: () => number): Quat;

  // ---- integration ----
  /**
   * Advances q by the constant angular velocity ω (rad/s, in `frame`) over dt seconds, exactly; result unit.
   * @example
   * ```js
   * // spinning at π/2 rad/s about +z for one second
   * console.log(format(integrate(identity(), [0, 0, Math.PI / 2], 1, 'world'), 'array_wxyz', 6));
   * // → [0.707107, 0, 0, 0.707107]
   * ```
   */
  integrate(q: Quat, omega: Vec3Like, dt: number, frame: VelocityFrame): Quat;
  /**
   * The constant angular velocity (rad/s, in `frame`) taking q0 to q1 in dt seconds along the shortest path.
   * @example
   * ```js
   * const q1 = fromAxisAngle([0, 0, 1], 0.5);
   * console.log(angularVelocity(identity(), q1, 0.25, 'body'));
   * // → { x: 0, y: 0, z: 2 }
   * ```
   */
  angularVelocity(q0: Quat, q1: Quat, dt: number, frame: VelocityFrame): Vec3;

  // ---- text ----
  /**
   * q as text; digits 0 (default) gives each component's shortest text that parses back exactly, 1…17 significant digits.
   * @example
   * ```js
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * console.log(format(q));
   * console.log(format(q, 'hamilton', 4));
   * console.log(format(q, 'array_wxyz', 4));
   * // → [0.7071067811865476, (0, 0, 0.7071067811865475)]
   * // → 0.7071 + 0i + 0j + 0.7071k
   * // → [0.7071, 0, 0, 0.7071]
   * ```
   */
  format(q: Quat, notation?: Notation, digits?: number): string;
  /**
   * Parses any of the three notations; QuatkitError 'parse_error' with the offset as `position`.
   * `options.order` says how the array notation "[a, b, c, d]" is read: 'wxyz' (default) or
   * 'xyzw' (glTF, three.js, gl-matrix); the sheet's and Hamilton's notations name their scalar part.
   * Components are finite: "nan", "inf", "Infinity" (any case, signed, in every notation) are refused,
   * the message naming the component, as are numbers past the double range ("1e309").
   * @example
   * ```js
   * console.log(parse('[0.5, (0.5, 0.5, 0.5)]'));
   * console.log(parse('[0, 0, 0.6, 0.8]', { order: 'xyzw' }));
   * try { parse('[1, (0, nan, 0)]'); } catch (e) { console.log(e.code, e.position); }
   * // → { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }
   * // → { w: 0.8, x: 0, y: 0, z: 0.6 }
   * // → parse_error 8
   * ```
   */
  parse(text: string, options?: { order?: ComponentOrder }): Quat;

  // ---- batch (Float32Array → float kernels, Float64Array → double kernels) ----
  // Never a silent NaN: an element whose result is not finite — a NaN or
  // ±Infinity in an input array that reaches it, or a finite input whose result
  // overflows (multiplyPairs, rotateVectors*, toMat3Array, toMat4Array past
  // |component| ≈ √max / 2) — is QuatkitError 'non_finite' with the element's
  // index as `position`, the message naming the array; so is a `q` or `t`
  // beyond ±3.4e38 on Float32Array data.  An ordinary typed-array `out` is then
  // not written (a HeapArray `out` may be).  normalizeArray and slerpPairs give
  // unit results for every finite element, at any magnitude.
  /**
   * Rotates every vector (x y z …) by one unit quaternion.
   * @example
   * ```js
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * const out = rotateVectors(q, new Float64Array([1, 0, 0, 0, 2, 0]));
   * console.log(Array.from(out, (v) => Math.round(v)));
   * // → [ 0, 1, 0, -2, 0, 0 ]
   * ```
   */
  rotateVectors<A extends BatchArray, O extends BatchArray = BatchResult<A>>(q: Quat, vectors: A, options?: BatchOptions<O>): O;
  /**
   * Rotates vector i by quaternion i (quats in `options.order`).
   * @example
   * ```js
   * const quats = new Float64Array([...toArray(identity()), ...toArray(fromAxisAngle([0, 0, 1], Math.PI))]);
   * console.log(Array.from(rotateVectorsEach(quats, new Float64Array([1, 0, 0, 1, 0, 0])), (v) => Math.round(v)));
   * // → [ 1, 0, 0, -1, 0, 0 ]
   * ```
   */
  rotateVectorsEach<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, vectors: BatchArray, options?: BatchOptions<O>): O;
  /**
   * out[i] = a[i]·b[i].
   * @example
   * ```js
   * const a = new Float64Array([0, 1, 0, 0, 0, 0, 1, 0]); // i, j (wxyz)
   * const b = new Float64Array([0, 0, 1, 0, 0, 0, 0, 1]); // j, k
   * console.log(multiplyPairs(a, b)); // i·j = k, j·k = i
   * // → Float64Array(8) [
   * // →   0, 0, 0, 1,
   * // →   0, 1, 0, 0
   * // → ]
   * ```
   */
  multiplyPairs<A extends BatchArray, O extends BatchArray = BatchResult<A>>(a: A, b: BatchArray, options?: BatchOptions<O>): O;
  /**
   * out[i] ≈ slerp(a[i], b[i], t or t[i]), shortest arc: a vectorized polynomial slerp, within 4 ulp of 1 of the exact result for t in (0, 1) (not bit-identical with slerp); exactly slerp at t = 0, t = 1, outside [0, 1] and for zero, tiny, huge or non-finite inputs.
   * @example
   * ```js
   * const a = new Float32Array(toArray(identity()));
   * const b = new Float32Array(toArray(fromAxisAngle([0, 0, 1], Math.PI / 2)));
   * const [w, , , z] = slerpPairs(a, b, 0.5);
   * console.log(w.toFixed(6), z.toFixed(6));
   * // → 0.923880 0.382683
   * ```
   */
  slerpPairs<A extends BatchArray, O extends BatchArray = BatchResult<A>>(a: A, b: BatchArray, t: number | BatchArray, options?: BatchOptions<O>): O;
  /**
   * out[i] = normalize(quats[i]) (zero quaternions become the identity, as the core's batch kernel does).
   * @example
   * ```js
   * const out = normalizeArray(new Float64Array([2, 0, 0, 0, 0, 0, 3, 4, 0, 0, 0, 0]));
   * // a zero quaternion becomes the identity
   * console.log(Array.from(out, (v) => +v.toFixed(12)));
   * // → [
   * // →   1,   0,   0, 0, 0,
   * // →   0, 0.6, 0.8, 1, 0,
   * // →   0,   0
   * // → ]
   * ```
   */
  normalizeArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O>): O;
  /**
   * The 3×3 matrices (9 numbers each, column-major) of unit quaternions.
   * @example
   * ```js
   * const quats = new Float64Array([...toArray(identity()), ...toArray(fromAxisAngle([0, 0, 1], Math.PI / 2))]);
   * const m = toMat3Array(quats);
   * console.log(m.length, Array.from(m.subarray(9, 12), (v) => Math.round(v)));
   * // → 18 [ 0, 1, 0 ]
   * ```
   */
  toMat3Array<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O> & LayoutOptions): O;
  /**
   * The 4×4 matrices (16 numbers each, column-major) of unit quaternions.
   * @example
   * ```js
   * const m = toMat4Array(new Float32Array([1, 0, 0, 0]));
   * console.log(m);
   * // → Float32Array(16) [
   * // →   1, 0, 0, 0, 0, 1,
   * // →   0, 0, 0, 0, 1, 0,
   * // →   0, 0, 0, 1
   * // → ]
   * ```
   */
  toMat4Array<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O> & LayoutOptions): O;
  // The batch functions below (core: batch_algebra.hpp, batch_conversions.hpp) give element i bit for bit
  // the scalar function's result on element i — for Float64Array data the function of the same name
  // (conjugate, inverse, …), for Float32Array data that double result rounded to float once (they
  // compute in double; rotateVectorsInverse, like rotateVectors, in float).  Where the scalar function
  // throws on an input that has a documented fallback, they take the fallback: the inverse of zero is
  // zero, a zero quaternion counts as the identity in angularDistancePairs and toEulerArray and gives
  // r = 0 in toRotationVectorArray.  A NaN or ±Infinity input, or an inverse that overflows, is
  // QuatkitError 'non_finite' as above.  With `{ degrees: true }` the angles of angularDistancePairs,
  // fromEulerArray, toEulerArray, fromRotationVectorArray and toRotationVectorArray (given or returned)
  // are in degrees: each converted in double by the kernel as the single functions convert it
  // (radiansFromDegrees / degreesFromRadians), so element i is the single function's result with
  // `{ degrees: true }` (for Float32Array data rounded to float once).
  /**
   * Rotates every vector (x y z …) by the inverse of one unit quaternion: q⁻¹ v q, rotateInverse for each.
   * @example
   * ```js
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * const out = rotateVectorsInverse(q, new Float64Array([0, 1, 0, 2, 0, 0]));
   * console.log(Array.from(out, (v) => Math.round(v)));
   * // → [ 1, 0, 0, 0, -2, 0 ]
   * ```
   */
  rotateVectorsInverse<A extends BatchArray, O extends BatchArray = BatchResult<A>>(q: Quat, vectors: A, options?: BatchOptions<O>): O;
  /**
   * Rotates vector i by the inverse of quaternion i (quats in `options.order`): rotateInverse(quats[i], vectors[i]).
   * @example
   * ```js
   * const quats = new Float64Array([...toArray(identity()), ...toArray(fromAxisAngle([0, 0, 1], Math.PI / 2))]);
   * console.log(Array.from(rotateVectorsInverseEach(quats, new Float64Array([1, 0, 0, 0, 1, 0])), (v) => Math.round(v)));
   * // → [ 1, 0, 0, 1, 0, 0 ]
   * ```
   */
  rotateVectorsInverseEach<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, vectors: BatchArray, options?: BatchOptions<O>): O;
  /**
   * out[i] = conjugate(quats[i]) = [s, −v] (the inverse of a unit quaternion).
   * @example
   * ```js
   * console.log(conjugateArray(new Float64Array([0.5, 0.5, 0.5, 0.5, 1, 2, 3, 4])));
   * // → Float64Array(8) [
   * // →    0.5, -0.5, -0.5,
   * // →   -0.5,    1,   -2,
   * // →     -3,   -4
   * // → ]
   * ```
   */
  conjugateArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O>): O;
  /**
   * out[i] = inverse(quats[i]) = conjugate / ‖q‖², any non-zero norm; the inverse of zero is zero.
   * @example
   * ```js
   * console.log(inverseArray(new Float64Array([2, 0, 0, 0, 0, 0, 0, 0])));
   * // → Float64Array(8) [
   * // →   0.5, -0, -0, -0,
   * // →     0,  0,  0,  0
   * // → ]
   * ```
   */
  inverseArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O>): O;
  /**
   * out[i] = canonical(quats[i]): the one of q, −q with w > 0 (at w = 0 the first non-zero of x, y, z positive; −0 cleared).
   * @example
   * ```js
   * console.log(canonicalArray(new Float64Array([-0.6, 0, -0.8, 0, 0, 0, 0, -1])));
   * // → Float64Array(8) [
   * // →   0.6, 0, 0.8, 0,
   * // →     0, 0,   0, 1
   * // → ]
   * ```
   */
  canonicalArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O>): O;
  /**
   * out[i] = angularDistance(a[i], b[i]), radians in [0, π] (degrees with `{ degrees: true }`): one number per pair (q and −q are the same rotation).
   * @example
   * ```js
   * const a = new Float64Array([...toArray(identity()), ...toArray(identity())]);
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * const b = new Float64Array([...toArray(q), ...toArray(q).map((c) => -c)]);
   * console.log(Array.from(angularDistancePairs(a, b, { degrees: true })));
   * // → [ 90, 90 ]
   * ```
   */
  angularDistancePairs<A extends BatchArray, O extends BatchArray = BatchResult<A>>(a: A, b: BatchArray, options?: BatchOptions<O> & AngleOptions): O;
  /**
   * The quaternion (in `options.order`, w ≥ 0) of each 3×3 rotation matrix, 9 numbers each, column-major as toMat3Array writes them (or `{ layout: 'row-major' }`, numpy's): fromMat3 without its tolerance check (a scaled rotation gives its rotation, another matrix a unit quaternion that means little, the zero matrix the identity).
   * @example
   * ```js
   * const mats = new Float64Array([0, 1, 0, -1, 0, 0, 0, 0, 1]); // a quarter turn about z
   * console.log(Array.from(fromMat3Array(mats, { order: 'xyzw' }), (v) => +v.toFixed(6)));
   * // → [ 0, 0, 0.707107, 0.707107 ]
   * ```
   */
  fromMat3Array<A extends BatchArray, O extends BatchArray = BatchResult<A>>(mats: A, options?: BatchOptions<O> & LayoutOptions): O;
  /**
   * The quaternion of each triple of Euler angles (3 numbers each, radians or with `{ degrees: true }` degrees, angle n about axis letter n): fromEuler for each.
   * @example
   * ```js
   * const quats = fromEulerArray(new Float64Array([0.3, 0.2, 0.1, Math.PI / 2, 0, 0]), 'ZYX');
   * console.log(Array.from(quats.subarray(0, 4), (v) => +v.toFixed(6)), Array.from(quats.subarray(4), (v) => +v.toFixed(6)));
   * // → [ 0.983347, 0.034271, 0.106021, 0.143572 ] [ 0.707107, 0, 0, 0.707107 ]
   * ```
   */
  fromEulerArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(angles: A, seq: EulerSequence, options?: BatchOptions<O> & AngleOptions): O;
  /**
   * The Euler angles of each quaternion (3 numbers each, radians, or degrees with `{ degrees: true }`): toEuler(q, seq).angles for each — at gimbal lock the third angle is 0 (the flag itself is toEuler's).
   * @example
   * ```js
   * const quats = new Float64Array([...toArray(fromEuler([0.3, 0.2, 0.1], 'ZYX')), ...toArray(fromEuler([30, 90, 15], 'ZYX', { degrees: true }))]);
   * console.log(Array.from(toEulerArray(quats, 'ZYX'), (v) => +v.toFixed(6)));
   * console.log(Array.from(toEulerArray(quats, 'ZYX', { degrees: true }).subarray(3), (v) => +v.toFixed(6)));
   * // → [ 0.3, 0.2, 0.1, 0.261799, 1.570796, 0 ]
   * // → [ 15, 90, 0 ]
   * ```
   */
  toEulerArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, seq: EulerSequence, options?: BatchOptions<O> & AngleOptions): O;
  /**
   * The quaternion of each rotation vector (x y z, radians — or degrees with `{ degrees: true }`, each component converted: the angle ‖r‖ about r/‖r‖): fromRotationVector for each.
   * @example
   * ```js
   * const q = fromRotationVectorArray(new Float64Array([0, Math.PI / 2, 0]), { order: 'xyzw' });
   * console.log(Array.from(q, (v) => +v.toFixed(6)));
   * // → [ 0, 0.707107, 0, 0.707107 ]
   * ```
   */
  fromRotationVectorArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(vectors: A, options?: BatchOptions<O> & AngleOptions): O;
  /**
   * The rotation vector of each quaternion (x y z, radians, ‖r‖ ∈ [0, π], or degrees with `{ degrees: true }`; q and −q give the same): toRotationVector for each.
   * @example
   * ```js
   * const q = fromAxisAngle([0, 1, 0], 0.5);
   * const r = toRotationVectorArray(new Float64Array([...toArray(q), ...toArray(q).map((c) => -c)]));
   * console.log(Array.from(r, (v) => +v.toFixed(12)));
   * // → [ 0, 0.5, 0, 0, 0.5, 0 ]
   * ```
   */
  toRotationVectorArray<A extends BatchArray, O extends BatchArray = BatchResult<A>>(quats: A, options?: BatchOptions<O> & AngleOptions): O;

  // ---- heap arrays ----
  /**
   * `length` floats in the wasm heap (RangeError when it cannot hold them; never more than 2 GiB).
   * @example
   * ```js
   * const points = allocF32(3 * 1000); // 1000 vectors, in the wasm heap
   * points.array.fill(1);
   * const q = fromAxisAngle([0, 0, 1], Math.PI / 2);
   * rotateVectors(q, points, { out: points }); // in place, no copy
   * console.log(points.array.length, Array.from(points.array.subarray(0, 3), (v) => +v.toFixed(6)));
   * points.dispose();
   * // → 3000 [ -1, 1, 1 ]
   * ```
   */
  allocF32(length: number): HeapArray<'f32'>;
  /**
   * `length` doubles in the wasm heap (RangeError when it cannot hold them; never more than 2 GiB).
   * @example
   * ```js
   * const quats = allocF64(4 * 2);
   * quats.array.set([2, 0, 0, 0, 0, 0, 0, 5]);
   * normalizeArray(quats, { out: quats });
   * console.log(quats.kind, Array.from(quats.array));
   * quats.dispose();
   * // → f64 [
   * // →   1, 0, 0, 0,
   * // →   0, 0, 0, 1
   * // → ]
   * ```
   */
  allocF64(length: number): HeapArray<'f64'>;
  /**
   * The HeapArray class of this module.
   * @example
   * ```js
   * const h = new HeapArray('f64', 4);
   * console.log(h instanceof HeapArray, h.length, h.kind, h.disposed);
   * h.dispose();
   * console.log(h.disposed);
   * // → true 4 f64 false
   * // → true
   * ```
   */
  readonly HeapArray: HeapArrayConstructor;
  /**
   * Bytes currently allocated by `malloc` in this module's wasm heap and not
   * yet freed (the allocator's bookkeeping included): HeapArrays, staging
   * buffers, the library's own.  Unlike the memory's size, which only grows,
   * it goes back down when memory is freed — for checking that nothing leaks.
   * Walks the allocator's free list: a diagnostic, not for every frame.
   * @example
   * ```js
   * const before = heapBytes();
   * const h = allocF64(1000);
   * console.log(heapBytes() - before >= 8000);
   * h.dispose();
   * console.log(heapBytes() === before);
   * // → true
   * // → true
   * ```
   */
  heapBytes(): number;

  // ---- angle units ----
  /**
   * `degrees` · π/180 (the core's radians_from_degrees).
   * @example
   * ```js
   * console.log(radiansFromDegrees(180), radiansFromDegrees(90) === Math.PI / 2);
   * // → 3.141592653589793 true
   * ```
   */
  radiansFromDegrees(degrees: number): number;
  /**
   * `radians` · 180/π (the core's degrees_from_radians); RangeError when that overflows.
   * @example
   * ```js
   * console.log(degreesFromRadians(Math.PI / 3));
   * // → 59.99999999999999
   * ```
   */
  degreesFromRadians(radians: number): number;
}

/**
 * Loads the WebAssembly module once (later calls return the same promise) and
 * resolves to the API. Options force a build or pass the .wasm bytes (then a
 * new instance); options it cannot use — bytes that are not a quatkit build
 * included — reject with a TypeError or RangeError naming them.
 * @example
 * ```js
 * import { createQuatkit } from 'quatkit/create';
 * const qk = await createQuatkit({ simd: false });
 * console.log(qk.build, qk.format(qk.identity()));
 * // → scalar [1, (0, 0, 0)]
 * ```
 */
export function createQuatkit(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<Quatkit>;
export default createQuatkit;
/**
 * True when the engine supports WebAssembly SIMD (the SIMD build is then used).
 * @example
 * ```js
 * console.log(typeof simdSupported);
 * // → boolean
 * ```
 */
export const simdSupported: boolean;

/**
 * The main entry is ready on import: `import { multiply, fromEuler } from 'quatkit'`.
 * Its top-level await loads the module once (the instance `await createQuatkit()` resolves to),
 * and each of these is that instance's member of the same name (documented on {@link Quatkit}).
 * `quatkit/create` exports the loader alone, with nothing loaded on import.
 */
export declare const {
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
}: Quatkit;
