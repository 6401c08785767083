// The presets the page offers for q₁ or q₂: the identity, quarter and half
// turns about each axis, an oblique 120° turn, a gimbal-lock pose of the
// chosen Euler sequence, and the sheet's own cases (note 8's s > 1, and
// the counterexample to its criterion).  Each is made by quatkit when
// chosen; `unit: false` marks the two that must stay un-normalized.

const axes = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const turn = (axis, degrees) => (qk) => qk.fromAxisAngle(axis, qk.radiansFromDegrees(degrees));

/** The middle angle that locks a sequence: 90° for Tait–Bryan (three different axes), 0 for proper Euler (first axis = third). */
export const lockAngle = (seq) => (seq[0].toLowerCase() === seq[2].toLowerCase() ? 0 : 90);

export const presets = [
  { id: 'identity', make: (qk) => qk.identity() },
  ...Object.keys(axes).flatMap((a) => [
    { id: `${a}90`, label: { axis: a, angle: 90 }, make: turn(axes[a], 90) },
    { id: `${a}180`, label: { axis: a, angle: 180 }, make: turn(axes[a], 180) },
  ]),
  { id: 'oblique120', make: turn([1, 1, 1], 120) },
  // 30° and 40° about the outer axes, the middle one at its lock angle.
  { id: 'gimbalLock', make: (qk, { eulerSeq }) => qk.fromEuler([30, lockAngle(eulerSeq), 40].map((d) => qk.radiansFromDegrees(d)), eulerSeq) },
  { id: 'sheetDefaultStart', make: turn([1, 0, 0], 30) },
  { id: 'sheetDefaultEnd', make: turn([-1, 2, 1], 150) },
  // Note 8: s > 1 stretches (‖q‖ = 1.3) …
  { id: 'note8Large', unit: false, make: (qk) => qk.fromWXYZ([1.2, 0, 0, 0.5]) },
  // … but so does s = 0.9 ≤ 1, with ‖q‖ = √(0.81 + 0.75) ≈ 1.249: the criterion |s| > 1 is not the test, ‖q‖ ≠ 1 is.
  { id: 'note8Counter', unit: false, make: (qk) => qk.fromWXYZ([0.9, 0.5, 0.5, 0.5]) },
];

export const presetById = (id) => presets.find((p) => p.id === id) ?? null;
