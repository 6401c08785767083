// The animation clock: moves t through [0, 1] at `speed` passes per
// `secondsPerPass`, wrapping (loop) or bouncing (ping-pong).  Pure: returns
// the next { t, direction }.

export const secondsPerPass = 2.5;

export function advance({ t, direction }, dt, speed, mode) {
  let next = t + (direction * dt * speed) / secondsPerPass;
  let dir = direction;
  if (mode === 'loop') {
    if (dir < 0) dir = 1;
    if (next > 1) next -= Math.floor(next);
  } else {
    while (next > 1 || next < 0) {
      if (next > 1) next = 2 - next;
      else next = -next;
      dir = -dir;
    }
  }
  return { t: Math.min(1, Math.max(0, next)), direction: dir };
}

/**
 * Where { t, direction } stands in the clock's period, in passes: t in a
 * loop or going up, 2 − t coming back in ping-pong.  A Web Animation of one
 * pass (alternating in ping-pong) at currentTime phase × pass duration shows
 * the same t as advance() does (web/render/plot-cursor.js runs the plot's
 * cursor that way).
 */
export function phase({ t, direction }, mode) {
  return mode === 'loop' || direction > 0 ? t : 2 - t;
}
