// The bridge to one instantiated module: its raw exports, the output area
// results are read from, and the core's errors as QuatkitError.  (The
// functions that take or return text — format, parse, errors, Euler names,
// mean — are properties of `module`: see wasm/js/surface.js.)
//
// Calling convention (wasm/src/scratch.hpp): operands go in as arguments,
// results come back in a static area of doubles; an export returns 0 or
// 1 + the core's errc.  Emscripten's wrapper for an export replaces itself
// with the raw wasm function on its first call, so `raw` calls each export
// once (harmless: with no arguments every export is a no-op or an error) and
// keeps the raw function: the hot paths then pay one wasm call, nothing else.
import { QuatkitError } from './errors.js';
import { isOut, badOut, isQuat, badQuat } from './validate.js';

/** A frozen `out`, or one whose setter throws: the engine's TypeError would not say which argument. */
function unwritable(fn, error) {
  throw new TypeError(`${fn}: \`out\` cannot be written (${error?.message ?? String(error)})`);
}

export function createBridge(module) {
  const raw = (name) => {
    const key = `_qk_${name}`;
    module[key]();
    return module[key];
  };

  const outAt = raw('out')();
  let view = new Float64Array(module.HEAPF64.buffer, outAt, 32);
  /** The output area; re-made when memory growth detached the old view (length 0). */
  const out = () => (view.length !== 0 ? view : (view = new Float64Array(module.HEAPF64.buffer, outAt, 32)));

  /**
   * The QuatkitError for a core error {code, message, position} (as
   * module.lastError() and the outcomes of surface.js give it): the core's
   * message with its function name replaced by the JS name `fn`, the errc
   * name as `code`, and the position (parse offset or array index).
   */
  function fromCore(fn, { code, message, position }) {
    const colon = message.indexOf(': ');
    const text = colon > 0 && colon < 40 ? message.slice(colon + 2) : message;
    return new QuatkitError(`${fn}: ${text}`, code, position);
  }
  /** The QuatkitError for a raw export that returned a non-zero status. */
  const coreError = (fn) => fromCore(fn, module.lastError());

  /** The quaternion result: a new {w, x, y, z}, or written into `o` (checked) and returned. */
  function quatResult(fn, o, at = 0) {
    const s = out();
    if (o === undefined) return { w: s[at], x: s[at + 1], y: s[at + 2], z: s[at + 3] };
    if (!isOut(o)) badOut(fn, o);
    try {
      o.w = s[at];
      o.x = s[at + 1];
      o.y = s[at + 2];
      o.z = s[at + 3];
    } catch (error) {
      unwritable(fn, error);
    }
    return o;
  }
  /** The vector result: a new {x, y, z}, or written into `o` (checked) and returned. */
  function vecResult(fn, o) {
    const s = out();
    if (o === undefined) return { x: s[0], y: s[1], z: s[2] };
    if (!isOut(o)) badOut(fn, o);
    try {
      o.x = s[0];
      o.y = s[1];
      o.z = s[2];
    } catch (error) {
      unwritable(fn, error);
    }
    return o;
  }

  /** An export of two quaternions `a`, `b` with a scalar result (dot, angularDistance). */
  const pairScalar = (fn, f) => (a, b) => {
    if (!isQuat(a)) badQuat(fn, 'a', a);
    if (!isQuat(b)) badQuat(fn, 'b', b);
    if (f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z) !== 0) throw coreError(fn);
    return out()[0];
  };

  return { module, raw, out, coreError, fromCore, quatResult, vecResult, pairScalar };
}
