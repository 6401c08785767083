// The skinning demo, on the plot canvas in the rigid-motion mode: the same
// two-bone cylinder skinned by linear blending (left) and by dual quaternions
// (right), drawn as rings and lengthwise lines, the bones over it.  The
// vertices come from quatkit's skinning kernels (model/skinning-demo.js).
//
// demo = { width, height, dpr, rings, around, panels: [{ title, method, vertices, caption }], bones: [[x, y, z] ×3] }
import { palette } from './palette.js';
import { createSketch } from './sketch.js';

const camera = { yaw: -1.2, pitch: 0.45 };
const vertex = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

export function draw(ctx, demo) {
  const { width, height, dpr, rings, around } = demo;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const half = width / 2;
  demo.panels.forEach((p, n) => {
    const sk = createSketch(ctx, { left: n * half, top: 10, width: half, height: height - 10 }, camera, { zoom: 1.5, center: [1, 0, 0.3] });
    for (let r = 0; r < rings; ++r) {
      const ring = Array.from({ length: around + 1 }, (_, k) => vertex(p.vertices, r * around + (k % around)));
      const joint = r === (rings - 1) / 2;
      sk.line(ring, joint ? palette.pointer : palette.methods[p.method], joint ? 2.5 : 1.2);
    }
    for (let k = 0; k < around; k += 2) sk.line(Array.from({ length: rings }, (_, r) => vertex(p.vertices, r * around + k)), palette.grid, 1);
    sk.line(demo.bones, palette.text, 3);
    for (const b of demo.bones) sk.dot(b, 3.5, palette.text);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.font = '600 13px system-ui, sans-serif';
    ctx.fillStyle = palette.methods[p.method];
    ctx.fillText(p.title, n * half + 12, 18);
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillStyle = palette.text;
    ctx.fillText(p.caption, n * half + 12, height - 14);
  });
  ctx.strokeStyle = palette.grid;
  ctx.beginPath();
  ctx.moveTo(half, 0);
  ctx.lineTo(half, height);
  ctx.stroke();
}
