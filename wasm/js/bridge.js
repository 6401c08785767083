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
import { R, readQuat, writeQuat, writeVec, isOut, badOut } from './validate.js';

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

  /**
   * The quaternion result: a new {w, x, y, z}, or written into `o` (checked
   * by the export with checkOut before the core ran) and returned.  Read out
   * of the output area first: an `out` setter may call quatkit, which
   * overwrites the area (or grows the memory, detaching the view).
   */
  function quatResult(fn, o, at = 0) {
    const s = out();
    const w = s[at], x = s[at + 1], y = s[at + 2], z = s[at + 3];
    if (o === undefined) return { w, x, y, z };
    return writeQuat(fn, o, w, x, y, z);
  }
  /** The vector result: a new {x, y, z}, or written into `o` (checked) and returned. */
  function vecResult(fn, o) {
    const s = out();
    const x = s[0], y = s[1], z = s[2];
    if (o === undefined) return { x, y, z };
    return writeVec(fn, o, x, y, z);
  }

  /** An export of two quaternions `a`, `b` with a scalar result (dot, angularDistance: `units` converts it). */
  const pairScalar = (fn, f, units) => (a, b, options) => {
    readQuat(fn, 'a', a);
    const aw = R[0], ax = R[1], ay = R[2], az = R[3];
    readQuat(fn, 'b', b);
    const bw = R[0], bx = R[1], by = R[2], bz = R[3];
    const convert = units !== undefined && units(fn, options);
    if (f(aw, ax, ay, az, bw, bx, by, bz) !== 0) throw coreError(fn);
    const r = out()[0];
    return convert ? toDegrees(r) : r;
  };

  /**
   * A quaternion result computed in JS: a new {w, x, y, z}, or written into
   * `o`, checked here (the JS paths' arithmetic runs no user code, so `out` is
   * checked after it; their fallbacks to the core call checkOut first).
   */
  const quatOf = (fn, o, w, x, y, z) => (o === undefined ? { w, x, y, z } : isOut(o) ? writeQuat(fn, o, w, x, y, z) : badOut(fn, o));

  // Degrees ↔ radians, by the core (radians_from_degrees / degrees_from_radians), for { degrees: true }.
  const toRadians = raw('radians_from_degrees'), toDegrees = raw('degrees_from_radians');

  return { module, raw, out, coreError, fromCore, quatResult, vecResult, pairScalar, toRadians, toDegrees, quatOf };
}
