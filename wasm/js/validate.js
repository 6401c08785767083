// Argument checks.  Each names the function and the argument, so a message
// reads "multiply: `b.w` must be a finite number, got NaN".  The hot paths
// call the cheap predicates (isQuat, isNum) and build a message only when
// one fails (the bad* functions, which always throw).

/** A short description of a value for an error message. */
export function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 20 ? value.slice(0, 20) + '…' : value)}`;
  if (typeof value === 'function') return 'a function';
  return typeof value === 'object' ? (value.constructor?.name ?? 'an object') : typeof value;
}

const isList = (v) => Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));

/** True for a finite number. */
export const isNum = (x) => typeof x === 'number' && x - x === 0;

/** True for a {w, x, y, z} object of finite numbers. */
export const isQuat = (q) =>
  typeof q === 'object' &&
  q !== null &&
  typeof q.w === 'number' &&
  typeof q.x === 'number' &&
  typeof q.y === 'number' &&
  typeof q.z === 'number' &&
  q.w - q.w + (q.x - q.x) + (q.y - q.y) + (q.z - q.z) === 0;

/**
 * True for an object whose w, x, y, z are numbers (finite or not): the hot
 * paths' test.  Their exports report a non-finite input or result through
 * their status, and `recheck` then names the argument.
 */
export const isQuatType = (q) =>
  typeof q === 'object' && q !== null && typeof q.w === 'number' && typeof q.x === 'number' && typeof q.y === 'number' && typeof q.z === 'number';

/** After a failed hot-path export: throws the RangeError for whichever quaternion argument is not finite. */
export function recheck(fn, name1, q1, name2, q2) {
  quat(fn, name1, q1);
  if (name2 !== undefined) quat(fn, name2, q2);
}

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

/** Throws the error for a value that fails isQuat. */
export function badQuat(fn, name, q) {
  if (typeof q !== 'object' || q === null || isList(q)) {
    throw new TypeError(
      `${fn}: \`${name}\` must be a quaternion {w, x, y, z}` +
        (isList(q) ? ' (for arrays, name the order: fromWXYZ or fromXYZW)' : '') +
        `, got ${describe(q)}`,
    );
  }
  for (const c of ['w', 'x', 'y', 'z']) num(fn, `${name}.${c}`, q[c]);
  throw new TypeError(`${fn}: \`${name}\` must be a quaternion {w, x, y, z}`); // not reached
}

/** `q` if it is a {w, x, y, z} object of finite numbers; throws otherwise. */
export function quat(fn, name, q) {
  if (isQuat(q)) return q;
  return badQuat(fn, name, q);
}

/**
 * Reads a vector — {x, y, z} or [x, y, z] (array or typed array) of finite
 * numbers — into T[at], T[at + 1], T[at + 2]; throws otherwise.
 */
export function vec(fn, name, v, T, at) {
  if (typeof v === 'object' && v !== null) {
    let x = v.x, y, z;
    if (typeof x === 'number') {
      y = v.y;
      z = v.z;
    } else if (isList(v) && v.length === 3) {
      x = v[0];
      y = v[1];
      z = v[2];
    }
    if (typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && x - x + (y - y) + (z - z) === 0) {
      T[at] = x;
      T[at + 1] = y;
      T[at + 2] = z;
      return;
    }
  }
  badVec(fn, name, v);
}

function badVec(fn, name, v) {
  if (isList(v)) {
    if (v.length !== 3) throw new RangeError(`${fn}: \`${name}\` must have 3 components, got ${v.length}`);
    for (let i = 0; i < 3; ++i) num(fn, `${name}[${i}]`, v[i]);
  } else if (typeof v === 'object' && v !== null) {
    for (const c of ['x', 'y', 'z']) num(fn, `${name}.${c}`, v[c]);
  }
  throw new TypeError(`${fn}: \`${name}\` must be a vector {x, y, z} or [x, y, z], got ${describe(v)}`);
}

/** Reads a matrix of `size` finite numbers (array or typed array, column-major) into T[0 .. size). */
export function mat(fn, name, m, size, T) {
  if (!isList(m)) throw new TypeError(`${fn}: \`${name}\` must be an array of ${size} numbers (column-major), got ${describe(m)}`);
  if (m.length !== size) throw new RangeError(`${fn}: \`${name}\` must have ${size} numbers (column-major), got ${m.length}`);
  for (let i = 0; i < size; ++i) T[i] = num(fn, `${name}[${i}]`, m[i]);
}

/** A tolerance: a finite number ≥ 0; `undefined` gives NaN (the core's default) when `optional`. */
export function tolerance(fn, name, tol, optional) {
  if (tol === undefined && optional) return NaN;
  num(fn, name, tol);
  if (tol < 0) throw new RangeError(`${fn}: \`${name}\` must be >= 0, got ${tol}`);
  return tol;
}

/** The index of `value` in `names`; `fallback` (an index) when undefined and optional. */
export function choice(fn, name, value, names, fallback) {
  if (value === undefined && fallback !== undefined) return fallback;
  const list = names.map((n) => `'${n}'`).join(', ');
  if (typeof value !== 'string') throw new TypeError(`${fn}: \`${name}\` must be one of ${list}, got ${describe(value)}`);
  const i = names.indexOf(value);
  if (i < 0) throw new RangeError(`${fn}: \`${name}\` must be one of ${list}, got ${describe(value)}`);
  return i;
}

/** An integer in [lo, hi]. */
export function integer(fn, name, n, lo, hi) {
  if (typeof n !== 'number') throw new TypeError(`${fn}: \`${name}\` must be an integer, got ${describe(n)}`);
  if (!Number.isInteger(n) || n < lo || n > hi) throw new RangeError(`${fn}: \`${name}\` must be an integer in [${lo}, ${hi}], got ${n}`);
  return n;
}

/** An array (a real Array) of anything, checked element by element by the caller. */
export function list(fn, name, a) {
  if (!Array.isArray(a)) throw new TypeError(`${fn}: \`${name}\` must be an array, got ${describe(a)}`);
  return a;
}

/**
 * True when `out` can receive a result: an object without a `length` (so
 * not an array or typed array, whose order would be ambiguous).  Every
 * single operation asks, so it stays cheap: a frozen `out` is found when the
 * result is written (bridge.js turns the engine's TypeError into one naming
 * `out`), not here — Object.isFrozen took a multiply from 14 to 46 ns.
 */
export const isOut = (out) => typeof out === 'object' && out !== null && out.length === undefined;
export function badOut(fn, out) {
  throw new TypeError(`${fn}: \`out\` must be an object to write the result into, got ${typeof out === 'object' && out !== null && Object.isFrozen(out) ? 'a frozen object' : describe(out)}`);
}
/** Checks an optional `out` before the computation, so a bad one is reported whatever the math does. */
export function checkOut(fn, out) {
  if (out !== undefined && !isOut(out)) badOut(fn, out);
}
