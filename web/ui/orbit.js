// Orbiting the 3-D view: drag with a mouse, pen or finger, or focus the
// canvas and use the arrow keys (Home resets).
import { defaultCamera } from '../render/camera.js';

const clampPitch = (p) => Math.max(-1.5, Math.min(1.5, p));

export function bindOrbit(canvas, app) {
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, camera: { ...app.state.camera } };
    canvas.setPointerCapture(e.pointerId);
    canvas.classList.add('dragging');
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const yaw = drag.camera.yaw - (e.clientX - drag.x) * 0.01;
    const pitch = clampPitch(drag.camera.pitch + (e.clientY - drag.y) * 0.01);
    app.update({ camera: { yaw, pitch } });
  });
  const end = () => {
    drag = null;
    canvas.classList.remove('dragging');
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('keydown', (e) => {
    const { yaw, pitch } = app.state.camera;
    const step = e.shiftKey ? 0.2 : 0.06;
    const moves = {
      ArrowLeft: { yaw: yaw + step, pitch },
      ArrowRight: { yaw: yaw - step, pitch },
      ArrowUp: { yaw, pitch: clampPitch(pitch + step) },
      ArrowDown: { yaw, pitch: clampPitch(pitch - step) },
      Home: { ...defaultCamera },
    };
    if (!(e.key in moves)) return;
    e.preventDefault();
    app.update({ camera: moves[e.key] });
  });
}
