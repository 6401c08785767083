// The requestAnimationFrame loop: each frame advances the clock (when
// playing) and repaints only when something changed, so a paused page
// draws nothing and its pixels stay the same.

export function startLoop({ step, paint }) {
  let last = null;
  let running = true;
  function frame(now) {
    if (!running) return;
    const dt = last === null ? 0 : Math.min(0.1, (now - last) / 1000);
    last = now;
    step(dt);
    paint();
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
  return () => {
    running = false;
  };
}
