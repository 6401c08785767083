// Reading and checking arguments: the one path every export takes.
//
// Each argument is read exactly once — its getters run once, in order — by
// a reader here (readQuat, readVec, readNumbers, listLength), the values
// read are checked, and an error names the function and the argument:
// "multiply: `b.w` must be a finite number, got NaN".  Messages are built
// from the values already read, never by reading the argument again.
//
// Readers store into a Float64Array, by default the shared scratch `R`; the
// export copies R into locals before it reads the next argument, whose
// getters may call quatkit (reactive stores, observables) and so read into R
// themselves.  The hot paths (multiply, dot, conjugate, inverse, normalize,
// rotate, fromAxisAngle, slerp/nlerp) read a quaternion's components straight
// into their own locals and check them with finite4 / finite8 — the same
// reads and checks, with badQuat / badPair for the message — which saves the
// 2 ns a call of the round trip through R.  Those whose arithmetic every
// component reaches (multiply, dot, inverse, normalize, rotate) check types
// only (numbers4) and take finiteness from the result: a NaN or ±∞ component
// makes it NaN or infinite, and its way to the core names the argument.  Everything that can run user code — getters, Proxy traps,
// `next()` — runs before the core is called; results are read out of the
// output area into locals before any `out` setter runs (writeQuat, writeVec).
import { typedArrayName, typedLength, isList, unusable } from './intrinsics.js';

/** The scratch the readers fill: copy it into locals before reading another argument. */
export const R = new Float64Array(16);

/** A short description of a value for an error message; never throws, whatever the value does. */
export function describe(value) {
  try {
    return describeValue(value);
  } catch {
    return typeof value === 'object' ? 'an object' : typeof value;
  }
}
function describeValue(value) {
  if (value === null) return 'null';
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 20 ? value.slice(0, 20) + '…' : value)}`;
  if (typeof value === 'function') return 'a function';
  if (typeof value !== 'object') return typeof value;
  const tag = typedArrayName(value);
  if (tag !== undefined) return unusable(value) ? `a ${tag} whose buffer is detached or shrunk below it` : tag;
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  const name = value.constructor?.name;
  // A Proxy of a typed array, or an object whose prototype is one: it says Float64Array but holds no data of its own.
  if (posesAsTypedArray(value)) return `an object posing as a ${name ?? 'typed array'} (a Proxy or a typed array's prototype, not a typed array)`;
  return typeof name === 'string' ? name : 'an object';
}
const TypedArray = Object.getPrototypeOf(Uint8Array);
/** An object that is not a typed array but has one's prototype (a Proxy of a typed array, say). */
function posesAsTypedArray(v) {
  try {
    return typedArrayName(v) === undefined && v instanceof TypedArray;
  } catch {
    return false;
  }
}

/** True for a finite number. */
export const isNum = (x) => typeof x === 'number' && x - x === 0;

/** Throws the TypeError or RangeError for a value that is not a finite number. */
export function badNum(fn, name, x) {
  if (typeof x !== 'number') throw new TypeError(`${fn}: \`${name}\` must be a number, got ${describe(x)}`);
  throw new RangeError(`${fn}: \`${name}\` must be finite, got ${x}`);
}

/** `x` if it is a finite number; throws otherwise. */
export function num(fn, name, x) {
  if (typeof x === 'number' && x - x === 0) return x;
  return badNum(fn, name, x);
}

/** Throws for the first of the components `keys` (values read: `values`) that is not a finite number. */
function badComponents(fn, name, keys, values) {
  for (let i = 0; i < keys.length; ++i) num(fn, `${name}.${keys[i]}`, values[i]);
}

/** True when w, x, y, z (components just read) are finite numbers: the hot paths' check. */
export const finite4 = (w, x, y, z) =>
  typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && w - w + (x - x) + (y - y) + (z - z) === 0;
/** True for an object (not null): what the hot paths read components of. */
export const isObject = (v) => typeof v === 'object' && v !== null;
/** True when w, x, y, z are numbers (multiply: its finiteness is its product's). */
export const numbers4 = (w, x, y, z) => typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number';
/** finite4 of two quaternions at once (one expression: composed of two finite4 calls, slerp took 20 ns more). */
export const finite8 = (aw, ax, ay, az, bw, bx, by, bz) =>
  typeof aw === 'number' && typeof ax === 'number' && typeof ay === 'number' && typeof az === 'number' &&
  typeof bw === 'number' && typeof bx === 'number' && typeof by === 'number' && typeof bz === 'number' &&
  aw - aw + (ax - ax) + (ay - ay) + (az - az) + (bw - bw) + (bx - bx) + (by - by) + (bz - bz) === 0;

/** Throws the error for a quaternion argument `q` whose components read `w, x, y, z` (absent when q is not an object). */
export function badQuat(fn, name, q, w, x, y, z) {
  const list = isList(q);
  if (typeof q === 'object' && q !== null && !list) badComponents(fn, name, 'wxyz', [w, x, y, z]);
  throw new TypeError(
    `${fn}: \`${name}\` must be a quaternion {w, x, y, z}` +
      (list ? ' (for arrays, name the order: fromWXYZ or fromXYZW)' : '') +
      `, got ${describe(q)}`,
  );
}

/**
 * The error of a hot path whose operands `a`, `b` were read as aw … bz, one
 * of them bad (`b` when a's components are finite): a's error first, as
 * reading each in turn would give.
 */
export function badPair(fn, a, b, aw, ax, ay, az, bw, bx, by, bz) {
  if (!finite4(aw, ax, ay, az)) badQuat(fn, 'a', a, aw, ax, ay, az);
  badQuat(fn, 'b', b, bw, bx, by, bz);
}

/**
 * Reads a quaternion {w, x, y, z} of finite numbers — each component once —
 * into T[at .. at + 4) (default: R[0..3]); throws naming `name` otherwise.
 */
export function readQuat(fn, name, q, T = R, at = 0) {
  if (typeof q === 'object' && q !== null) {
    const w = q.w, x = q.x, y = q.y, z = q.z;
    if (typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && w - w + (x - x) + (y - y) + (z - z) === 0) {
      T[at] = w;
      T[at + 1] = x;
      T[at + 2] = y;
      T[at + 3] = z;
      return;
    }
    badQuat(fn, name, q, w, x, y, z);
  }
  badQuat(fn, name, q);
}

/**
 * The length of a list argument (an Array, a Proxy of one, or a genuine
 * typed array, measured by the engine's own getter), read once; -1 when `v`
 * is not a list.  A typed array whose buffer is detached or was shrunk
 * below it is a TypeError naming `name`.
 */
export function listLength(fn, name, v) {
  if (typedArrayName(v) !== undefined) {
    if (unusable(v)) throw new TypeError(`${fn}: \`${name}\`'s buffer is detached or was shrunk below it (a view of the wasm heap from before it grew? re-read HeapArray.array)`);
    return typedLength(v);
  }
  return isList(v) ? v.length : -1;
}

/**
 * Reads a vector — {x, y, z} or [x, y, z] (array or typed array) of finite
 * numbers, each component once — into T[at .. at + 3) (default: R[0..2]);
 * throws naming `name` otherwise.
 */
export function readVec(fn, name, v, T = R, at = 0) {
  if (typeof v === 'object' && v !== null) {
    const x = v.x;
    if (typeof x === 'number') {
      const y = v.y, z = v.z;
      if (typeof y === 'number' && typeof z === 'number' && x - x + (y - y) + (z - z) === 0) {
        T[at] = x;
        T[at + 1] = y;
        T[at + 2] = z;
        return;
      }
      badComponents(fn, name, 'xyz', [x, y, z]);
    }
    readVecList(fn, name, v, x, T, at);
    return;
  }
  throw new TypeError(`${fn}: \`${name}\` must be a vector {x, y, z} or [x, y, z], got ${describe(v)}`);
}
/**
 * The hot path's vector (rotate): v already read by the caller as `x` and,
 * when `x` is a number, `y` and `z`; stores x, y, z into R[0..2] like
 * readVec, reading v as a list when `x` is not a number.  Throws naming `name`.
 */
export function readVecAfterX(fn, name, v, x, y, z) {
  if (typeof x === 'number') {
    if (typeof y === 'number' && typeof z === 'number' && x - x + (y - y) + (z - z) === 0) {
      R[0] = x;
      R[1] = y;
      R[2] = z;
      return;
    }
    badComponents(fn, name, 'xyz', [x, y, z]);
  }
  readVecList(fn, name, v, x, R, 0);
}

/** readVec of an object whose `x` (read as `x`) is not a number: [x, y, z] as a list. */
function readVecList(fn, name, v, x, T, at) {
  const n = listLength(fn, name, v);
  if (n >= 0 && n !== 3) throw new RangeError(`${fn}: \`${name}\` must have 3 components, got ${n}`);
  if (n === 3) {
    const a = v[0], b = v[1], c = v[2];
    if (isNum(a) && isNum(b) && isNum(c)) {
      T[at] = a;
      T[at + 1] = b;
      T[at + 2] = c;
      return;
    }
    for (const [i, e] of [a, b, c].entries()) num(fn, `${name}[${i}]`, e);
  }
  if (!posesAsTypedArray(v)) num(fn, `${name}.x`, x);
  throw new TypeError(`${fn}: \`${name}\` must be a vector {x, y, z} or [x, y, z], got ${describe(v)}`);
}

/**
 * Reads a list of exactly `size` finite numbers (array or typed array, each
 * element once) into T[0 .. size).  `shape` completes "must be …" and `unit`
 * "must have `size` …" in the messages.
 */
export function readNumbers(fn, name, m, size, T, shape, unit) {
  const n = listLength(fn, name, m);
  if (n < 0) throw new TypeError(`${fn}: \`${name}\` must be ${shape}, got ${describe(m)}`);
  if (n !== size) throw new RangeError(`${fn}: \`${name}\` must have ${size} ${unit}, got ${n}`);
  // An element getter (or a Proxy's trap) may call quatkit, which reads into T = R too: all
  // elements go to a scratch of this nesting depth first, then to T.
  const S = (numberScratch[depth] ??= new Float64Array(16));
  ++depth;
  try {
    for (let i = 0; i < size; ++i) {
      const x = m[i];
      if (typeof x === 'number' && x - x === 0) S[i] = x;
      else badNum(fn, `${name}[${i}]`, x);
    }
  } finally {
    --depth;
  }
  for (let i = 0; i < size; ++i) T[i] = S[i];
}
const numberScratch = [];
let depth = 0;

/** A tolerance: a finite number ≥ 0; `undefined` gives NaN (the core's default) when `optional`. */
export function tolerance(fn, name, tol, optional) {
  if (tol === undefined && optional) return NaN;
  num(fn, name, tol);
  if (tol < 0) throw new RangeError(`${fn}: \`${name}\` must be >= 0, got ${tol}`);
  return tol;
}

/**
 * `options.degrees` of the functions that take or return angles: false
 * (radians) when `options` or the key is absent; `options.degrees` read once.
 */
export function degreesOption(fn, options) {
  if (options === undefined) return false;
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: \`options\` must be an object {degrees?}, got ${describe(options)}`);
  const degrees = options.degrees;
  if (degrees === undefined) return false;
  if (typeof degrees !== 'boolean') throw new TypeError(`${fn}: \`options.degrees\` must be a boolean, got ${describe(degrees)}`);
  return degrees;
}

const layouts = ['column-major', 'row-major'];
/**
 * `options.layout` of the matrix functions: true for 'row-major' (numpy,
 * scipy), false for 'column-major' (the default: OpenGL, gl-matrix,
 * three.js, Eigen); `options.layout` read once.
 */
export function rowMajorOption(fn, options) {
  if (options === undefined) return false;
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: \`options\` must be an object {layout?}, got ${describe(options)}`);
  return choice(fn, 'options.layout', options.layout, layouts, 0) === 1;
}

/** Transposes the n×n matrix at T[at ..] in place (row-major ↔ column-major: a move of the numbers, no arithmetic). */
export function transpose(T, n, at = 0) {
  for (let r = 0; r < n; ++r) {
    for (let c = r + 1; c < n; ++c) {
      const t = T[at + c * n + r];
      T[at + c * n + r] = T[at + r * n + c];
      T[at + r * n + c] = t;
    }
  }
}

/** The index of `value` in `names`; `fallback` (an index) when undefined and optional. */
export function choice(fn, name, value, names, fallback) {
  if (value === undefined && fallback !== undefined) return fallback;
  const i = typeof value === 'string' ? names.indexOf(value) : -1;
  if (i >= 0) return i;
  const list = names.map((n) => `'${n}'`).join(', ');
  throw new (typeof value === 'string' ? RangeError : TypeError)(`${fn}: \`${name}\` must be one of ${list}, got ${describe(value)}`);
}

/** An integer in [lo, hi]. */
export function integer(fn, name, n, lo, hi) {
  if (typeof n !== 'number') throw new TypeError(`${fn}: \`${name}\` must be an integer, got ${describe(n)}`);
  if (!Number.isInteger(n) || n < lo || n > hi) throw new RangeError(`${fn}: \`${name}\` must be an integer in [${lo}, ${hi}], got ${n}`);
  return n;
}

/** The length of an array argument (a real Array, or a Proxy of one), read once; its elements are read by the caller. */
export function arrayLength(fn, name, a) {
  if (!isList(a) || typedArrayName(a) !== undefined) throw new TypeError(`${fn}: \`${name}\` must be an array, got ${describe(a)}`);
  return a.length;
}

/**
 * True when `out` can receive a result: an object whose `length` is not a
 * number — so not an array or typed array, whose order would be ambiguous,
 * but a three.js Quaternion or Vector3 (whose `length` is a method) is.  Every
 * single operation asks, so it stays cheap: a frozen `out` is found when the
 * result is written (writeQuat turns the engine's TypeError into one naming
 * `out`), not here — Object.isFrozen took a multiply from 14 to 46 ns.
 */
export const isOut = (out) => typeof out === 'object' && out !== null && typeof out.length !== 'number';
/**
 * True for a vector result's `out` that is a list of 3 written by index: an
 * [x, y, z] Array or a Float32Array / Float64Array (a gl-matrix vec3), not an
 * integer typed array (it would truncate).
 */
const isVecList = (out) => {
  const tag = typedArrayName(out);
  if (tag !== undefined) return (tag === 'Float32Array' || tag === 'Float64Array') && typedLength(out) === 3;
  return isList(out) && out.length === 3;
};
export function badOut(fn, out, vector = false) {
  let frozen = false;
  try {
    frozen = typeof out === 'object' && out !== null && Object.isFrozen(out);
  } catch {
    /* a revoked Proxy */
  }
  const what = vector ? 'an object {x, y, z} or an array of 3 (gl-matrix vec3)' : 'an object {w, x, y, z} (a three.js Quaternion too; for arrays, toArray names the order)';
  throw new TypeError(`${fn}: \`out\` must be ${what} to write the result into, got ${frozen ? 'a frozen object' : describe(out)}`);
}
/** Checks an optional `out` before the computation, so a bad one is reported whatever the math does. */
export function checkOut(fn, out) {
  if (out !== undefined && !isOut(out)) badOut(fn, out);
}
/** checkOut for a vector result, which may also go into a list of 3. */
export function checkVecOut(fn, out) {
  if (out !== undefined && !isOut(out) && !isVecListSafe(out)) badOut(fn, out, true);
}
function isVecListSafe(out) {
  try {
    return isVecList(out);
  } catch {
    return false; // a Proxy whose `length` throws: refused with the message above
  }
}

/**
 * Writes a result (its components already read into locals) into `out`,
 * checked beforehand by checkOut.  A sealed, frozen or non-extensible `out`
 * that lacks one of the components is refused before anything is written
 * (`in` on each key is the fast test; Object.isExtensible runs only when a key
 * is missing); any other refused write — a non-writable component, a getter
 * without a setter, a throwing setter — is a TypeError naming `out`, the
 * components before it written.  (Keeping the old values to put them back
 * cost rotate 5 ns a call: the doubles had to be boxed for the catch.)
 */
export function writeQuat(fn, o, w, x, y, z) {
  if (!('w' in o && 'x' in o && 'y' in o && 'z' in o)) refuseIfClosed(fn, o);
  try {
    o.w = w;
    o.x = x;
    o.y = y;
    o.z = z;
    return o;
  } catch (error) {
    return unwritable(fn, error);
  }
}
/** Writes a vector result into `out` (an object, or a list of 3 written by index), like writeQuat. */
export function writeVec(fn, o, x, y, z) {
  return typeof o.length === 'number' ? writeVecList(fn, o, x, y, z) : writeVecObject(fn, o, x, y, z);
}
/**
 * A vector result computed in JS (rotate): a new {x, y, z}, or written into
 * `o`, checked here — the quatOf of vectors (its fallback to the core calls
 * checkVecOut first).  One small tree for the hot path: V8 inlines a callee
 * only while its bytecode and that of what its own optimized code inlined
 * fit its budget (bench/notes.md).
 */
export const vecOf = (fn, o, x, y, z) => (o === undefined ? { x, y, z } : isOut(o) ? writeVecObject(fn, o, x, y, z) : vecIntoList(fn, o, x, y, z));
/** vecOf's `out` that is not an object: a list of 3, or the error. */
function vecIntoList(fn, o, x, y, z) {
  if (isVecListSafe(o)) return writeVecList(fn, o, x, y, z);
  return badOut(fn, o, true);
}
function writeVecObject(fn, o, x, y, z) {
  if (!('x' in o && 'y' in o && 'z' in o)) refuseIfClosed(fn, o);
  try {
    o.x = x;
    o.y = y;
    o.z = z;
    return o;
  } catch (error) {
    return unwritable(fn, error);
  }
}
function writeVecList(fn, o, x, y, z) {
  try {
    o[0] = x;
    o[1] = y;
    o[2] = z;
    return o;
  } catch (error) {
    return unwritable(fn, error);
  }
}
/** `out` lacks a component: if it cannot take new properties, nothing is written. */
function refuseIfClosed(fn, o) {
  let open = true;
  try {
    open = Object.isExtensible(o);
  } catch (error) {
    unwritable(fn, error);
  }
  if (!open) throw new TypeError(`${fn}: \`out\` cannot be written (it is sealed, frozen or not extensible, and lacks a component)`);
}
/** The TypeError naming `out` for a write it refused. */
function unwritable(fn, error) {
  let text;
  try {
    text = error?.message ?? String(error);
  } catch {
    text = 'its setter threw';
  }
  throw new TypeError(`${fn}: \`out\` cannot be written (${text})`);
}
