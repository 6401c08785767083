// The second view: quaternion space, the unit 3-sphere drawn by its
// stereographic projection from −1 (render/stereographic.js), seen with the
// 3-D view's camera (the projection keeps each rotation on its own axis, so
// the two views agree on directions).  It draws the unit sphere (the 180°
// turns), the identity at the centre, q₁, q₂ and their antipodes −q₁, −q₂,
// slerp's great arc (evenly spaced ticks), nlerp's points on the same arc
// (unevenly spaced), lerp's chord (a straight segment, its points inside
// the ball), and the current t on all three.  The quaternions are quatkit's;
// `draw` returns the marked points with their screen positions, for hover.
//
// view = { width, height, dpr, camera, t, q1, q2, minus: { q1, q2 } (quatkit's −q₁, −q₂),
//         samples: { method: [q | null] }, current: { method: q | null }, labels: { pole } }
import { makeCamera } from './camera.js';
import { palette } from './palette.js';
import { project, reach } from './stereographic.js';
import { paintLabels, textBox } from './labels.js';

const zoom = 0.85; // the unit sphere (the 180° turns) fills about three fifths of the canvas' height, the reach fits around it
const circle = (f, n = 96) => Array.from({ length: n + 1 }, (_, i) => f((2 * Math.PI * i) / n));
const sphereCircles = [
  circle((a) => [Math.cos(a), Math.sin(a), 0]),
  circle((a) => [Math.cos(a), 0, Math.sin(a)]),
  circle((a) => [0, Math.cos(a), Math.sin(a)]),
];
const dashes = { slerp: [], nlerp: [10, 4], lerp: [4, 4] };
const font = '600 12px system-ui, sans-serif';

/** The point drawn for q: its projection, pulled in to the reach when further (with `far` set). */
function placed(q) {
  const p = project(q);
  if (p === null) return null;
  const r = Math.hypot(...p);
  return r > reach ? { p: p.map((v) => (v * reach) / r), far: true } : { p, far: false };
}

/** The camera this view draws with, for a canvas of width × height (CSS pixels). */
export const spaceCamera = (camera, width, height) => makeCamera({ yaw: camera.yaw, pitch: camera.pitch, zoom }, width, height);

function polyline(ctx, cam, qs) {
  ctx.beginPath();
  let open = false;
  for (const q of qs) {
    const at = q && placed(q);
    if (!at || at.far) {
      open = false;
      continue;
    }
    const s = cam.project(at.p);
    if (open) ctx.lineTo(s.x, s.y);
    else ctx.moveTo(s.x, s.y);
    open = true;
  }
  ctx.stroke();
}

function dot(ctx, x, y, r, fill, stroke) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  if (fill) {
    ctx.fillStyle = fill;
    ctx.fill();
  }
  if (stroke) {
    ctx.strokeStyle = stroke;
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }
}

/** Records (and paints on ctx) a marked point: a dot, its label, and what hover shows. */
function marker(ctx, cam, out, q, key, text, color, { r = 5, hollow = false } = {}) {
  const at = q && placed(q);
  if (!at) return;
  const s = cam.project(at.p);
  dot(ctx, s.x, s.y, r, hollow || at.far ? palette.background : color, hollow || at.far ? color : palette.background);
  out.marks.push({ x: s.x, y: s.y, q, key, far: at.far });
  if (text) out.labels.push({ p: { x: s.x + 10, y: s.y - 10 }, text: at.far ? `${text} →` : text, color, font });
}

/** What moves only with the camera, the canvas or q₁, q₂ (and the paths shown): painted once into a bitmap. */
function paintStatic(ctx, view, cam) {
  const { width, height } = view;
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  // The unit sphere: the image of w = 0, the 180° turns.
  const [cx, cy] = cam.center;
  ctx.strokeStyle = palette.grid;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.arc(cx, cy, cam.sphereRadius, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.strokeStyle = palette.gridBack;
  for (const c of sphereCircles) {
    ctx.beginPath();
    c.forEach((v, i) => {
      const s = cam.project(v);
      if (i === 0) ctx.moveTo(s.x, s.y);
      else ctx.lineTo(s.x, s.y);
    });
    ctx.stroke();
  }
  // The reach: points further out are drawn on it, hollow.
  ctx.setLineDash([2, 5]);
  ctx.beginPath();
  ctx.arc(cx, cy, cam.project([0, 0, 0]).scale * reach, 0, 2 * Math.PI);
  ctx.stroke();
  // q and −q: one line through the centre, on either side of it.
  ctx.setLineDash([1, 4]);
  ctx.strokeStyle = palette.ghost;
  for (const k of ['q1', 'q2']) {
    const a = placed(view[k]);
    const b = placed(view.minus[k]); // quatkit's negate
    if (!a || !b) continue;
    const sa = cam.project(a.p);
    const sb = cam.project(b.p);
    ctx.beginPath();
    ctx.moveTo(sa.x, sa.y);
    ctx.lineTo(sb.x, sb.y);
    ctx.stroke();
  }
  // The three paths, then their samples: slerp's evenly spaced, nlerp's not, lerp's inside the ball.
  for (const method of Object.keys(view.samples)) {
    ctx.strokeStyle = palette.methods[method];
    ctx.lineWidth = method === 'slerp' ? 3 : 2;
    ctx.setLineDash(dashes[method]);
    polyline(ctx, cam, view.samples[method]);
  }
  ctx.setLineDash([]);
  for (const method of Object.keys(view.samples)) {
    const qs = view.samples[method];
    const n = qs.length - 1;
    for (let i = 0; i <= n; i += n / 16) {
      const at = qs[i] && placed(qs[i]);
      if (!at || at.far) continue;
      const s = cam.project(at.p);
      dot(ctx, s.x, s.y, method === 'slerp' ? 3 : 2.5, palette.methods[method], null);
    }
  }
  const out = { marks: [], labels: [] };
  marker(ctx, cam, out, { w: 1, x: 0, y: 0, z: 0 }, 'identity', '1', palette.world, { r: 4 });
  marker(ctx, cam, out, view.q1, 'q1', 'q₁', palette.text);
  marker(ctx, cam, out, view.q2, 'q2', 'q₂', palette.text);
  marker(ctx, cam, out, view.minus.q1, '-q1', '−q₁', palette.text, { hollow: true });
  marker(ctx, cam, out, view.minus.q2, '-q2', '−q₂', palette.text, { hollow: true });
  ctx.font = font;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = palette.world;
  ctx.fillText(view.labels.pole, 10, height - 12);
  return out;
}

let backdrop = { sources: [], bitmap: null, cam: null, out: null };

export function draw(ctx, view) {
  const { width, height, dpr, t } = view;
  // The backdrop is repainted only when one of these changed (the sample arrays stay the same while q₁, q₂ do).
  const sources = [ctx, width, height, dpr, view.camera.yaw, view.camera.pitch, view.labels.pole, view.q1, view.q2, ...Object.entries(view.samples).flat()];
  if (sources.length !== backdrop.sources.length || sources.some((x, i) => x !== backdrop.sources[i])) {
    const cam = spaceCamera(view.camera, width, height);
    const bitmap = backdrop.bitmap ?? document.createElement('canvas');
    bitmap.width = Math.round(width * dpr);
    bitmap.height = Math.round(height * dpr);
    const b = bitmap.getContext('2d', { alpha: false });
    b.setTransform(dpr, 0, 0, dpr, 0, 0);
    backdrop = { sources, bitmap, cam, out: paintStatic(b, view, cam) };
  }
  const { cam } = backdrop;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.drawImage(backdrop.bitmap, 0, 0);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const out = { marks: [...backdrop.out.marks], labels: [...backdrop.out.labels] };
  for (const method of Object.keys(view.current)) {
    const q = view.current[method];
    if (q) marker(ctx, cam, out, q, method, `${method}(t)`, palette.methods[method], { r: 6 });
  }
  // t and the pole, in screen space: no label goes on them.
  ctx.font = font;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = palette.text;
  ctx.fillText(`t = ${t.toFixed(3)}`, 10, 14);
  const obstacles = [textBox(ctx, font, `t = ${t.toFixed(3)}`, 10, 14), textBox(ctx, font, view.labels.pole, 10, height - 12)];
  const boxes = paintLabels(ctx, out.labels, { width, height }, obstacles);
  return { marks: out.marks, boxes, cam };
}
