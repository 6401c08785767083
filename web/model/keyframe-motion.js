// The three interpolants of the keyframe mode, every value from quatkit's
// motion functions (model/motion-api.js):
//   slerp  — piecewise slerp (sampleTrack): C⁰, its speed jumps at the keys;
//   squad  — squad through the timed keys (sampleTrack, method 'squad'): C¹,
//            its acceleration jumps at the keys;
//   spline — the C² rotation spline (rotationSpline): rotation, angular
//            velocity and acceleration, continuous at the keys.
// Angular velocity ω (rad/s, body frame) of slerp and squad comes from
// angularVelocities over samples of one segment at a time (so a jump at a key
// is not smoothed over); their acceleration is the difference quotient of
// those ω — the one derivative the package does not return for them, taken
// with quatkit's own vector arithmetic (pure quaternions).  The spline's ω and
// α are the package's.
export const motionMethods = ['slerp', 'squad', 'spline'];

/** The track as the package reads it: times and unit rotations [w, x, y, z]…, both Float64Array. */
export function trackArrays(qk, keys) {
  const times = Float64Array.from(keys.times);
  const rots = new Float64Array(4 * keys.rots.length);
  keys.rots.forEach((q, i) => rots.set(qk.toArray(qk.normalize(q)), 4 * i));
  return { times, rots };
}

const quatAt = (qk, a, i) => qk.fromWXYZ(a.subarray(4 * i, 4 * i + 4));
const pure = (qk, a, i) => qk.fromScalarVector(0, a.subarray(3 * i, 3 * i + 3));
/** |v| of the i-th 3-vector of `a` (quatkit's norm of the pure quaternion). */
const length3 = (qk, a, i) => qk.norm(pure(qk, a, i));

/** The rotations of `method` at the times `at` (Float64Array), 4 numbers each. */
function rotationsAt(qk, api, track, method, at) {
  if (method === 'spline') return api.rotationSpline(track.times, track.rots, at).rotations;
  return api.sampleTrack(track.times, track.rots, at, { method });
}

/**
 * |ω| and |α| along times `at` inside one segment, from the rotations of
 * slerp or squad there: ω by angularVelocities, α by differences of ω
 * (central inside, one-sided at the ends).  Returns { speeds, accels } (rad/s, rad/s²).
 */
function ratesFromRotations(qk, api, at, rotations) {
  const omega = api.angularVelocities(at, rotations);
  const n = at.length;
  const speeds = [];
  const accels = [];
  for (let k = 0; k < n; ++k) {
    speeds.push(length3(qk, omega, k));
    const a = Math.max(0, k - 1);
    const b = Math.min(n - 1, k + 1);
    const dw = qk.subtract(pure(qk, omega, b), pure(qk, omega, a));
    accels.push(qk.norm(dw) / (at[b] - at[a]));
  }
  return { speeds, accels };
}

/**
 * Everything the mode draws for one track: the paths (M_q at `pathSamples` + 1
 * times evenly spread over [t₀, t_N], for the 3-D view) and the rates of each
 * method at `perSegment` + 1 times in every segment (for the plots; a key time
 * appears twice, as the end of one segment and the start of the next).
 */
export function sampleMotion(qk, api, keys, { pathSamples = 128, perSegment = 32 } = {}) {
  const track = trackArrays(qk, keys);
  const { times } = track;
  const t0 = times[0];
  const span = times.at(-1) - t0;
  const even = Float64Array.from({ length: pathSamples + 1 }, (_, i) => t0 + (span * i) / pathSamples);
  const out = { track, n: pathSamples, paths: {}, rates: {}, keyTimes: [...times] };
  for (const method of motionMethods) {
    const r = rotationsAt(qk, api, track, method, even);
    const mats = qk.toMat3Array(r);
    out.paths[method] = Array.from({ length: pathSamples + 1 }, (_, i) => mats.subarray(9 * i, 9 * i + 9));
  }
  for (const method of motionMethods) out.rates[method] = { t: [], speeds: [], accels: [] };
  for (let i = 0; i + 1 < times.length; ++i) {
    const h = times[i + 1] - times[i];
    const at = Float64Array.from({ length: perSegment + 1 }, (_, k) => (k === perSegment ? times[i + 1] : times[i] + (h * k) / perSegment));
    for (const method of motionMethods) {
      const rates = out.rates[method];
      let speeds, accels;
      if (method === 'spline') {
        const m = api.rotationSpline(track.times, track.rots, at);
        speeds = Array.from(at, (_, k) => length3(qk, m.angularVelocities, k));
        accels = Array.from(at, (_, k) => length3(qk, m.angularAccelerations, k));
      } else ({ speeds, accels } = ratesFromRotations(qk, api, at, rotationsAt(qk, api, track, method, at)));
      rates.t.push(...at);
      rates.speeds.push(...speeds);
      rates.accels.push(...accels);
    }
  }
  return out;
}

/**
 * Each method at one track time: { q, speed, accel } (rad/s, rad/s²).  The
 * spline's from rotationSpline at that time; slerp's and squad's from five
 * samples δ apart (δ = 10⁻⁵ of the segment: the differences' error, O(δ²), stays under 10⁻⁹) inside the segment that starts at
 * or before `time`, so at a key the values are those of the segment after it
 * (of the last segment at the end).
 */
export function motionAt(qk, api, track, time, segment) {
  const out = {};
  const spline = api.rotationSpline(track.times, track.rots, time);
  out.spline = {
    q: spline.rotation,
    speed: qk.norm(qk.fromScalarVector(0, spline.angularVelocity)),
    accel: qk.norm(qk.fromScalarVector(0, spline.angularAcceleration)),
  };
  const a = track.times[segment];
  const b = track.times[segment + 1];
  const d = (b - a) * 1e-5;
  // Five samples around `time` that stay inside the segment: centred, or one-sided near an end.
  const first = time - 2 * d < a ? 0 : time + 2 * d > b ? -4 : -2;
  const at = Float64Array.from({ length: 5 }, (_, k) => (k + first === 0 ? time : time + (k + first) * d));
  const index = -first;
  for (const method of ['slerp', 'squad']) {
    const rotations = rotationsAt(qk, api, track, method, at);
    const { speeds, accels } = ratesFromRotations(qk, api, at, rotations);
    out[method] = { q: quatAt(qk, rotations, index), speed: speeds[index], accel: accels[index] };
  }
  return out;
}
