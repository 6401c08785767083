// Colours shared by the 3-D view and the plot (style.css uses the same).
export const palette = {
  background: '#0f172a',
  grid: 'rgba(148, 163, 184, 0.35)',
  gridBack: 'rgba(148, 163, 184, 0.12)',
  text: '#e2e8f0',
  world: '#94a3b8',
  x: '#ef4444',
  y: '#22c55e',
  z: '#3b82f6',
  pointer: '#facc15',
  ghost: 'rgba(226, 232, 240, 0.55)',
  methods: {
    slerp: '#f59e0b', nlerp: '#22d3ee', lerp: '#e879f9',
    // the keyframe mode's (slerp as above) and the rigid-motion mode's
    squad: '#22d3ee', spline: '#a3e635',
    sclerp: '#a3e635', separate: '#f59e0b',
    linear: '#f87171', dualQuat: '#a3e635',
  },
  screw: '#f472b6',
  faces: {
    '+x': '#dc2626', '-x': '#7f1d1d',
    '+y': '#16a34a', '-y': '#14532d',
    '+z': '#2563eb', '-z': '#1e3a8a',
  },
};

/** The body-fixed point p whose path the view traces: (0.64, 0.48, 0.6), exactly unit. */
export const pointer = [0.64, 0.48, 0.6];
