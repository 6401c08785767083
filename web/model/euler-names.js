// Other libraries' names for an Euler convention, from one table (the
// package's documentation can import it too).  The page's conventions are
// scipy's: "XYZ" intrinsic (about the moving axes), "xyz" extrinsic (about
// the fixed axes), angle n about the n-th letter.  An extrinsic sequence is
// the intrinsic one read backwards: "xyz" (a1, a2, a3) is "ZYX" (a3, a2, a1).
//
// Each library is described by the intrinsic sequences it names and by how
// its call takes the angles: by axis (three.js, gl-matrix, Unity take x, y,
// z whatever the order) or by role (ROS's roll, pitch, yaw).
//   three.js  new Euler(x, y, z, order): order 'XYZ' is intrinsic XYZ
//             (matrix Rx·Ry·Rz); the six Tait–Bryan orders; radians.
//   gl-matrix quat.fromEuler(out, x, y, z, order): order 'xyz' is the
//             product qx·qy·qz, i.e. intrinsic XYZ as well (gl-matrix
//             3.4, checked against its source by the tests); degrees;
//             default order 'zyx' (glMatrix.ANGLE_ORDER).
//   Unity     Quaternion.Euler(x, y, z): z about z, then x about x, then
//             y about y, all fixed axes — extrinsic zxy = intrinsic YXZ;
//             degrees; Unity's frame is left-handed (y up), so the same
//             numbers describe the mirror image of a right-handed scene.
//   ROS       tf2 Quaternion::setRPY(roll, pitch, yaw): roll about fixed
//             x, then pitch about fixed y, then yaw about fixed z —
//             extrinsic xyz = intrinsic ZYX; radians.

const taitBryan = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

export const eulerLibraries = [
  { name: 'three.js', unit: 'rad', intrinsic: taitBryan, call: (seq, a) => `new THREE.Euler(${a.x}, ${a.y}, ${a.z}, '${seq}')` },
  { name: 'gl-matrix', unit: 'deg', intrinsic: taitBryan, call: (seq, a) => `quat.fromEuler(out, ${a.x}, ${a.y}, ${a.z}, '${seq.toLowerCase()}')` },
  { name: 'Unity', unit: 'deg', intrinsic: ['YXZ'], leftHanded: true, call: (seq, a) => `Quaternion.Euler(${a.x}, ${a.y}, ${a.z})` },
  { name: 'ROS (tf2)', unit: 'rad', intrinsic: ['ZYX'], call: (seq, a) => `q.setRPY(${a.x}, ${a.y}, ${a.z}) // roll, pitch, yaw` },
];

/** The intrinsic sequence equal to `seq`, and which of seq's angles (0, 1, 2) is its first, second and third. */
export function asIntrinsic(seq) {
  if (seq === seq.toUpperCase()) return { seq, from: [0, 1, 2] };
  return { seq: [...seq].reverse().join('').toUpperCase(), from: [2, 1, 0] };
}

/**
 * The calls of the libraries that name `seq` (scipy's notation), with the
 * angles `angles` (three strings, seq's order, already in each library's
 * unit when `angles` is a function of the unit: unit => [a1, a2, a3]).
 * Returns [{ library, unit, leftHanded, order (the intrinsic sequence), args ({ x, y, z }: the angle about each axis), code }].
 */
export function libraryCalls(seq, angles) {
  const { seq: intrinsic, from } = asIntrinsic(seq);
  const out = [];
  for (const lib of eulerLibraries) {
    if (!lib.intrinsic.includes(intrinsic)) continue;
    const values = typeof angles === 'function' ? angles(lib.unit) : angles;
    const byAxis = {};
    from.forEach((k, i) => (byAxis[intrinsic[i].toLowerCase()] = values[k]));
    out.push({ library: lib.name, unit: lib.unit, leftHanded: lib.leftHanded === true, order: intrinsic, args: byAxis, code: lib.call(intrinsic, byAxis) });
  }
  return out;
}
