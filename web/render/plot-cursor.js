// The plot's t cursor: an element laid over the plot's canvas.  Paused, it
// is placed by its transform.  Playing, a Web Animation of that transform
// moves it — one pass from t = 0 to t = 1, alternating in ping-pong, timed
// from model/timeline.js — which the compositor runs on its own thread: no
// style recalc, layerization or paint on the page's main thread per frame
// (setting the transform every frame cost about 0.35 ms of it, measured
// with bench/web/trace.mjs).  Each frame only compares the animation's t with
// the state's (both follow the frame clock; the compositor starts a new or
// re-timed animation a frame late, hence a tolerance of three frames'
// motion) and re-times it when they part: a seek, a frame longer than
// advance()'s 0.1 s step.  A change of speed, mode or size makes a new one.
import { phase, secondsPerPass } from '../model/timeline.js';


export function createPlotCursor(element) {
  let animation = null;
  let key = '';
  const stop = () => {
    animation?.cancel();
    animation = null;
    key = '';
  };
  return {
    element,
    /** Ends the animation: the element stays where its own transform puts it (a mode of the page places it itself). */
    stop,
    /**
     * Shows t between x0 (t = 0) and x1 (t = 1), at `top`, `height` high (CSS
     * pixels in the card); motion = { playing, speed, mode, direction }.
     */
    place({ x0, x1, top, height, t, motion }) {
      const h = `${height}px`;
      if (element.style.height !== h) element.style.height = h;
      const at = (u) => `translate(${(x0 + (x1 - x0) * u).toFixed(1)}px, ${top}px)`;
      if (!motion.playing || !(motion.speed > 0) || typeof element.animate !== 'function') {
        stop();
        const transform = at(t);
        if (element.style.transform !== transform) element.style.transform = transform;
        return;
      }
      const duration = (secondsPerPass * 1000) / motion.speed;
      const wanted = `${x0} ${x1} ${top} ${duration} ${motion.mode}`;
      if (wanted !== key) {
        animation?.cancel();
        key = wanted;
        animation = element.animate([{ transform: at(0) }, { transform: at(1) }], {
          duration,
          iterations: Infinity,
          direction: motion.mode === 'loop' ? 'normal' : 'alternate',
          easing: 'linear',
        });
        animation.currentTime = phase(motion, motion.mode) * duration;
        return;
      }
      if (animation.pending) return; // not started yet: its time does not run
      // The t it shows, from its time (cheaper than getComputedTiming, which builds a dictionary).
      const passes = (Number(animation.currentTime) / duration) % 2;
      const shown = motion.mode === 'loop' ? passes % 1 : passes <= 1 ? passes : 2 - passes;
      const apart = Math.abs(shown - t);
      const tolerance = (3 * 1000) / 60 / duration;
      if (!(Math.min(apart, motion.mode === 'loop' ? 1 - apart : apart) <= tolerance)) animation.currentTime = phase(motion, motion.mode) * duration;
    },
  };
}
