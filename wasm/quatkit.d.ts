// Type declarations for the quatkit npm package (hand-written, checked by
// `tsc --noEmit` against tests/wasm/types.test-d.ts).

/** A quaternion w + xi + yj + zk (the sheet's [s, (x, y, z)], s = w). Plain object, passed by value. */
export interface Quat {
  w: number;
  x: number;
  y: number;
  z: number;
}

/** A 3-D vector: an {x, y, z} object or an [x, y, z] array. Results are {x, y, z} objects. */
export type Vec3Like = { x: number; y: number; z: number } | readonly [number, number, number] | ArrayLike<number>;
export interface Vec3 {
  x: number;
  y: number;
  z: number;
}

/** Nine numbers, column-major: element (row r, column c) is at index c * 3 + r. */
export type Mat3 = number[];

/** Which arc slerp/nlerp follow: shortest (default), longest, or b as given (the sheet's formula). */
export type Arc = 'shortest' | 'longest' | 'as_given';
/** Text notations: the sheet's "[s, (x, y, z)]", Hamilton's "w + xi + yj + zk", or "[w, x, y, z]". */
export type Notation = 'sheet' | 'hamilton' | 'array_wxyz';
/** Component order of quaternion arrays: wxyz (scalar first) or xyzw (gl-matrix, three.js, glTF). */
export type ComponentOrder = 'wxyz' | 'xyzw';

/** A degenerate-math failure reported by the C++ core (zero quaternion, zero axis, parse failure, …). */
export class QuatkitError extends Error {
  /** The core's error code: 'zero_norm', 'non_finite', 'parallel_vectors', 'not_a_rotation', 'empty_input', 'parse_error' or 'invalid_argument'. */
  readonly code: string;
  /** For parse errors the offset in the text; for array functions the element index; else 0. */
  readonly position: number;
}

/** A typed array living in the wasm heap: zero-copy input and output of the batch functions. */
export interface HeapArray<A extends Float32Array | Float64Array> {
  /** A view of the heap memory; re-read it after other allocations (it is refreshed when the heap grows). */
  readonly array: A;
  readonly length: number;
  readonly disposed: boolean;
  /** Frees the memory now (a FinalizationRegistry frees forgotten arrays eventually). */
  dispose(): void;
}

export interface Quatkit {
  /** Which WebAssembly build is running. */
  readonly build: 'simd' | 'scalar';
  /** The identity [1, (0, 0, 0)]. */
  identity(): Quat;
  /** From [w, x, y, z] (scalar first). */
  fromWXYZ(array: ArrayLike<number>): Quat;
  /** From [x, y, z, w] (scalar last: gl-matrix, three.js, glTF). */
  fromXYZW(array: ArrayLike<number>): Quat;
  /** Components in the given order (default 'wxyz'). */
  toArray(q: Quat, order?: ComponentOrder): [number, number, number, number];
  /** The Hamilton product a·b (as rotations: b first, then a). */
  multiply(a: Quat, b: Quat): Quat;
  /** q / ‖q‖; throws QuatkitError('zero_norm') for the zero quaternion. */
  normalize(q: Quat): Quat;
  /** v' = q v q⁻¹ for a unit q (the fast form; a non-unit q scales and shears, as the sheet's note 8 says). */
  rotate(q: Quat, v: Vec3Like): Vec3;
  /** The rotation by `angle` radians about `axis` (any non-zero length; right-hand rule). */
  fromAxisAngle(axis: Vec3Like, angle: number): Quat;
  /** Spherical interpolation, shortest arc by default; always unit; t outside [0, 1] extrapolates. */
  slerp(a: Quat, b: Quat, t: number, arc?: Arc): Quat;
  /** The sheet's matrix M_q (assumes unit q), column-major. */
  toMat3(q: Quat): Mat3;
  /** Text in a notation; digits = 0 (default) gives the shortest text that parses back exactly. */
  format(q: Quat, notation?: Notation, digits?: number): string;
  /** Parses any of the three notations; throws QuatkitError('parse_error') with the offset. */
  parse(text: string): Quat;
  /** Allocates `length` floats in the wasm heap. */
  allocF32(length: number): HeapArray<Float32Array>;
  /** Allocates `length` doubles in the wasm heap. */
  allocF64(length: number): HeapArray<Float64Array>;
}

/** Loads the WebAssembly module once and resolves to the API. Options force a build or pass the .wasm bytes. */
export function createQuatkit(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<Quatkit>;
export default createQuatkit;
/** True when the engine supports WebAssembly SIMD (the SIMD build is then used). */
export const simdSupported: boolean;
