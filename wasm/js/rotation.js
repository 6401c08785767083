// Rotating vectors (quatkit/rotate.hpp), axis–angle (axis_angle.hpp) and the
// rotation vector (rotation_vector.hpp).
import { R, readQuat, badQuat, finite4, numbers4, readVec, readVecAfterX, num, checkVecOut, degreesOption, vecOf } from './validate.js';

export function rotation({ raw, out, coreError, quatResult, vecResult, toRadians, toDegrees }) {
  const rotate = raw('rotate'), rotateSandwich = raw('rotate_sandwich'), rotateInverse = raw('rotate_inverse');
  const fromAxisAngle = raw('from_axis_angle'), toAxisAngle = raw('to_axis_angle'), angle = raw('angle');
  const fromRotationVector = raw('from_rotation_vector'), toRotationVector = raw('to_rotation_vector');

  const rotator = (fn, f) => (q, v, o) => {
    readQuat(fn, 'q', q);
    const w = R[0], x = R[1], y = R[2], z = R[3];
    readVec(fn, 'v', v);
    const vx = R[0], vy = R[1], vz = R[2];
    checkVecOut(fn, o);
    if (f(w, x, y, z, vx, vy, vz) !== 0) throw coreError(fn);
    return vecResult(fn, o);
  };
  /**
   * rotate of the values read: rotate.hpp's t = 2 (u × v), v' = v + s t + u × t
   * in JS, the same operations in the same order, or the core (an overflow:
   * its error).  Its own function, so that rotate stays small enough to inline;
   * `out` checked by vecOf, or first thing on the way to the core.
   */
  function rotated(q, v, o, w, x, y, z, vx, vy, vz) {
    const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
    const rx = vx + w * tx + (y * tz - z * ty), ry = vy + w * ty + (z * tx - x * tz), rz = vz + w * tz + (x * ty - y * tx);
    if (rx - rx + (ry - ry) + (rz - rz) === 0) return vecOf('rotate', o, rx, ry, rz);
    return rotateInCore(q, v, o, w, x, y, z, vx, vy, vz);
  }
  /**
   * rotate's v when it is not {x, y, z} of numbers (read as vx, vy, vz): a
   * list into R[0..2], or the error — q's first, if it has one.
   */
  function readV(q, v, w, x, y, z, vx, vy, vz) {
    if (!finite4(w, x, y, z)) badQuat('rotate', 'q', q, w, x, y, z);
    if (typeof v !== 'object' || v === null) readVec('rotate', 'v', v);
    readVecAfterX('rotate', 'v', v, vx, vy, vz);
  }
  /**
   * rotate whose result is not finite: a NaN or infinite component of q or v
   * (each reaches the result: ∞ · 0 is NaN), named, or an overflow (the core's error).
   */
  function rotateInCore(q, v, o, w, x, y, z, vx, vy, vz) {
    readV(q, v, w, x, y, z, vx, vy, vz);
    checkVecOut('rotate', o);
    if (rotate(w, x, y, z, vx, vy, vz) !== 0) throw coreError('rotate');
    return vecResult('rotate', o);
  }
  /** An angle in `options`' unit, in radians (fromAxisAngle's options read once). */
  const inRadians = (fn, a, options) => (degreesOption(fn, options) ? toRadians(a) : a);
  /**
   * axis_angle.hpp's from_axis_angle in JS, the same operations in the same
   * order: the axis normalized as vec3's `normalized` does it (divided by its
   * largest magnitude, then by the norm of that), then [cos h, sin h · u].
   * sin and cos are Math's in the wasm too (wasm/src/js_math.c).  The zero
   * axis: the core's error.  Its own function, so that fromAxisAngle stays
   * small enough to inline (V8's limit: 460 bytes of bytecode).
   */
  function axisAngleQuat(x, y, z, angle) {
    const m = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
    if (m === 0) return fromAxisAngleInCore(x, y, z, angle);
    const ux = x / m, uy = y / m, uz = z / m;
    const n = Math.sqrt(ux * ux + uy * uy + uz * uz);
    const h = angle / 2, s = Math.sin(h);
    return { w: Math.cos(h), x: s * (ux / n), y: s * (uy / n), z: s * (uz / n) };
  }
  /** fromAxisAngle by the core: a zero axis (its error). */
  function fromAxisAngleInCore(x, y, z, angle) {
    if (fromAxisAngle(x, y, z, angle) !== 0) throw coreError('fromAxisAngle');
    return quatResult('fromAxisAngle');
  }
  return {
    // The hot path (bench/): its own function, so its call site sees one wasm function, and its own locals, checked by finite4 (see validate.js).
    rotate(q, v, o) {
      if (typeof q !== 'object' || q === null) badQuat('rotate', 'q', q);
      const w = q.w, x = q.x, y = q.y, z = q.z;
      if (!numbers4(w, x, y, z)) badQuat('rotate', 'q', q, w, x, y, z);
      // v = {x, y, z} read in place too; anything else (an array, an error) by readVecAfterX.
      if (typeof v !== 'object' || v === null) readV(q, v, w, x, y, z);
      let vx = v.x, vy, vz;
      if (typeof vx === 'number') {
        vy = v.y;
        vz = v.z;
      }
      // Numbers are enough here: a NaN or infinite component of q or v makes the result not finite (rotated).
      if (!(typeof vy === 'number' && typeof vz === 'number')) {
        readV(q, v, w, x, y, z, vx, vy, vz);
        vx = R[0];
        vy = R[1];
        vz = R[2];
      }
      return rotated(q, v, o, w, x, y, z, vx, vy, vz);
    },
    rotateSandwich: rotator('rotateSandwich', rotateSandwich),
    rotateInverse: rotator('rotateInverse', rotateInverse),
    // A hot path: the axis read in place (as rotate's v), the core's formula in JS (axisAngleQuat).
    fromAxisAngle(axis, a, options) {
      if (typeof axis !== 'object' || axis === null) readVec('fromAxisAngle', 'axis', axis);
      let x = axis.x, y, z;
      if (typeof x === 'number') {
        y = axis.y;
        z = axis.z;
      }
      if (!(typeof y === 'number' && typeof z === 'number' && x - x + (y - y) + (z - z) === 0)) {
        readVecAfterX('fromAxisAngle', 'axis', axis, x, y, z);
        x = R[0];
        y = R[1];
        z = R[2];
      }
      if (typeof a !== 'number' || a - a !== 0) num('fromAxisAngle', 'angle', a);
      return axisAngleQuat(x, y, z, options === undefined ? a : inRadians('fromAxisAngle', a, options));
    },
    toAxisAngle(q, options) {
      readQuat('toAxisAngle', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const degrees = degreesOption('toAxisAngle', options);
      toAxisAngle(w, x, y, z);
      const s = out();
      const axis = { x: s[0], y: s[1], z: s[2] }, a = s[3];
      return { axis, angle: degrees ? toDegrees(a) : a };
    },
    angle(q, options) {
      readQuat('angle', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const degrees = degreesOption('angle', options);
      angle(w, x, y, z);
      const a = out()[0];
      return degrees ? toDegrees(a) : a;
    },
    /** r = angle · axis; with { degrees: true } its length is in degrees (each component converted). */
    fromRotationVector(r, options) {
      readVec('fromRotationVector', 'r', r);
      let x = R[0], y = R[1], z = R[2];
      if (degreesOption('fromRotationVector', options)) {
        x = toRadians(x);
        y = toRadians(y);
        z = toRadians(z);
      }
      if (fromRotationVector(x, y, z) !== 0) throw coreError('fromRotationVector');
      return quatResult('fromRotationVector');
    },
    toRotationVector(q, options) {
      readQuat('toRotationVector', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const degrees = degreesOption('toRotationVector', options);
      if (toRotationVector(w, x, y, z) !== 0) throw coreError('toRotationVector');
      const v = vecResult('toRotationVector');
      if (degrees) {
        v.x = toDegrees(v.x);
        v.y = toDegrees(v.y);
        v.z = toDegrees(v.z);
      }
      return v;
    },
  };
}
