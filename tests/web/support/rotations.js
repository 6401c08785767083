// Quaternions from Euler angles and axis–angle, written out here from their
// definitions so the browser suites check the page against a computation
// independent of quatkit (test support only: no quatkit function is used).
// Hamilton product; an active rotation by `angle` about a unit axis n is
// [cos(angle/2), sin(angle/2) n].

export const deg = (d) => (d * Math.PI) / 180;

export function multiply(a, b) {
  return {
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  };
}

/** The rotation by `angle` (radians) about the axis (need not be unit). */
export function axisAngle(axis, angle) {
  const n = Math.hypot(...axis);
  const s = Math.sin(angle / 2) / n;
  return { w: Math.cos(angle / 2), x: axis[0] * s, y: axis[1] * s, z: axis[2] * s };
}

const unitAxis = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const about = (letter, angle) => axisAngle(unitAxis[letter.toLowerCase()], angle);

/**
 * Euler angles (radians) in scipy's notation: "XYZ" intrinsic (about the
 * moving axes: q = qX(a1) qY(a2) qZ(a3)), "xyz" extrinsic (about the fixed
 * axes: q = qz(a3) qy(a2) qx(a1)).
 */
export function euler(angles, seq) {
  const q = [0, 1, 2].map((i) => about(seq[i], angles[i]));
  return seq === seq.toUpperCase() ? multiply(multiply(q[0], q[1]), q[2]) : multiply(multiply(q[2], q[1]), q[0]);
}

export const dot = (a, b) => a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
const distance = (a, b, sign) => Math.hypot(a.w - sign * b.w, a.x - sign * b.x, a.y - sign * b.y, a.z - sign * b.z);
/** The rotation angle (radians, in [0, π]) between two unit quaternions, sign ignored (by chords: exact near 0, unlike acos). */
export const rotationAngle = (a, b) => 4 * Math.asin(Math.min(1, Math.min(distance(a, b, 1), distance(a, b, -1)) / 2));
/** max |a − b| over the components: sign included. */
export const difference = (a, b) => Math.max(...['w', 'x', 'y', 'z'].map((c) => Math.abs(a[c] - b[c])));

/** The sheet's M_q (section 6), column-major like quatkit's toMat3, written out here from the sheet. */
export function sheetMatrix({ w: s, x, y, z }) {
  const rows = [
    [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * s * z, 2 * x * z + 2 * s * y],
    [2 * x * y + 2 * s * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * s * x],
    [2 * x * z - 2 * s * y, 2 * y * z + 2 * s * x, 1 - 2 * x * x - 2 * y * y],
  ];
  return [0, 1, 2].flatMap((c) => [0, 1, 2].map((r) => rows[r][c]));
}
