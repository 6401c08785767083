// The keyframe mode's keys: 3 to 6 timed rotations, one of them selected
// (the page's q₁ editor edits it).  Pure bookkeeping on the state, no
// rotation math: new keys take their rotation from quatkit (the caller's
// `valueAt`), times are checked to stay strictly increasing.

export const minKeys = 3;
export const maxKeys = 6;

/** The default track: four keys at uneven times (squad's and the spline's handling of uneven intervals shows), slerp's speed 82, 110 and 40 °/s on its segments. */
export function defaultKeys(qk, radians) {
  return {
    times: [0, 1, 2.5, 4],
    rots: [
      qk.fromAxisAngle([1, 0, 0], radians(20)),
      qk.fromAxisAngle([0, 0, 1], radians(80)),
      qk.fromAxisAngle([1, 1, 0], radians(160)),
      qk.fromAxisAngle([1, 2, 0], radians(110)),
    ],
    sel: 1,
  };
}

/** The track time the page's t ∈ [0, 1] stands for: t₀ + t (t_N − t₀). */
export const trackTime = (keys, t) => keys.times[0] + t * (keys.times.at(-1) - keys.times[0]);
/** The page's t for a track time (clamped to [0, 1]). */
export const pageT = (keys, time) => Math.min(1, Math.max(0, (time - keys.times[0]) / (keys.times.at(-1) - keys.times[0])));

/** The segment i with times[i] ≤ time < times[i + 1] (the last one at the end). */
export function segmentOf(keys, time) {
  let i = 0;
  while (i + 2 < keys.times.length && time >= keys.times[i + 1]) ++i;
  return i;
}

/** Keys with the selected key's time moved to `time`, or null when that breaks the strict order (or is not finite). */
export function withTime(keys, time) {
  const i = keys.sel;
  if (!Number.isFinite(time)) return null;
  if (i > 0 && !(time > keys.times[i - 1])) return null;
  if (i + 1 < keys.times.length && !(time < keys.times[i + 1])) return null;
  const times = [...keys.times];
  times[i] = time;
  return { ...keys, times };
}

/**
 * Keys with one more, after the selected one: halfway to the next key (or one
 * time unit after the last), its rotation `valueAt(time)`; it becomes the selected one.
 */
export function withKeyAdded(keys, valueAt) {
  if (keys.times.length >= maxKeys) return null;
  const i = keys.sel;
  const last = i + 1 === keys.times.length;
  const time = last ? keys.times[i] + 1 : (keys.times[i] + keys.times[i + 1]) / 2;
  const times = [...keys.times];
  const rots = [...keys.rots];
  times.splice(i + 1, 0, time);
  rots.splice(i + 1, 0, valueAt(time));
  return { times, rots, sel: i + 1 };
}

/** Keys without the selected one (never fewer than three); the one before it becomes selected. */
export function withKeyRemoved(keys) {
  if (keys.times.length <= minKeys) return null;
  const i = keys.sel;
  const times = keys.times.filter((_, j) => j !== i);
  const rots = keys.rots.filter((_, j) => j !== i);
  return { times, rots, sel: Math.max(0, i - 1) };
}

/** Whether `keys` is a track the mode can show: 3–6 keys, finite strictly increasing times, a rotation per time, a selected key. */
export function validKeys(keys) {
  const { times, rots, sel } = keys;
  if (!Array.isArray(times) || !Array.isArray(rots) || times.length !== rots.length) return false;
  if (times.length < minKeys || times.length > maxKeys) return false;
  if (!times.every(Number.isFinite) || !times.every((t, i) => i === 0 || t > times[i - 1])) return false;
  return Number.isInteger(sel) && sel >= 0 && sel < times.length;
}
