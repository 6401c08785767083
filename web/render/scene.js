// The 3-D view, drawn on a 2-D canvas: draw(ctx, view) is pure — it paints
// exactly what `view` describes (built by main.js from the state through
// quatkit) and nothing else, so an unchanged view gives identical pixels.
//
// view = {
//   width, height, dpr, camera: { yaw, pitch }, t,
//   subject: { m },                       M_q of the solid object (column-major)
//   ghosts:  [{ m, label }],              wireframes for q₁ and q₂
//   paths:   [{ method, mats, current }]  M_q at t = i/n, and at the current t
// }
// The object is a box with coloured faces, its body axes x, y, z and a
// yellow pointer p; every point is moved by M_q (so a non-unit q visibly
// stretches it), then projected by the orbit camera.
import { makeCamera, transform } from './camera.js';
import { palette, pointer } from './palette.js';

const half = [0.5, 0.3, 0.13];
const corners = [];
for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) corners.push([sx * half[0], sy * half[1], sz * half[2]]);
const cornerIndex = (sx, sy, sz) => (sx > 0 ? 4 : 0) + (sy > 0 ? 2 : 0) + (sz > 0 ? 1 : 0);
// Faces wound counter-clockwise seen from outside.
const faces = [
  { name: '+x', idx: [cornerIndex(1, -1, -1), cornerIndex(1, 1, -1), cornerIndex(1, 1, 1), cornerIndex(1, -1, 1)] },
  { name: '-x', idx: [cornerIndex(-1, -1, -1), cornerIndex(-1, -1, 1), cornerIndex(-1, 1, 1), cornerIndex(-1, 1, -1)] },
  { name: '+y', idx: [cornerIndex(-1, 1, -1), cornerIndex(-1, 1, 1), cornerIndex(1, 1, 1), cornerIndex(1, 1, -1)] },
  { name: '-y', idx: [cornerIndex(-1, -1, -1), cornerIndex(1, -1, -1), cornerIndex(1, -1, 1), cornerIndex(-1, -1, 1)] },
  { name: '+z', idx: [cornerIndex(-1, -1, 1), cornerIndex(1, -1, 1), cornerIndex(1, 1, 1), cornerIndex(-1, 1, 1)] },
  { name: '-z', idx: [cornerIndex(-1, -1, -1), cornerIndex(-1, 1, -1), cornerIndex(1, 1, -1), cornerIndex(1, -1, -1)] },
];
const edges = [];
for (let a = 0; a < 8; ++a) for (let b = a + 1; b < 8; ++b) if ([1, 2, 4].includes(a ^ b)) edges.push([a, b]);
const circle = (f, n = 96) => Array.from({ length: n + 1 }, (_, i) => f((2 * Math.PI * i) / n));

/** Adds a 3-D polyline to the display list, split into depth-sorted pieces. */
function polyline(list, cam, points, style) {
  const p = points.map((v) => cam.project(v));
  for (let i = 0; i + 1 < p.length; ++i) {
    const depth = (p[i].depth + p[i + 1].depth) / 2;
    const s = typeof style === 'function' ? style(i, depth) : style;
    if (s) list.push({ depth, kind: 'line', a: p[i], b: p[i + 1], ...s });
  }
}

function segment(list, cam, a, b, style, pieces = 6) {
  const pts = Array.from({ length: pieces + 1 }, (_, i) => {
    const u = i / pieces;
    return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
  });
  polyline(list, cam, pts, style);
}

function label(list, cam, v, text, color, font = '600 13px system-ui, sans-serif') {
  const p = cam.project(v);
  list.push({ depth: p.depth + 0.01, kind: 'text', p, text, color, font });
}

function dot(list, cam, v, r, fill, stroke = null) {
  const p = cam.project(v);
  list.push({ depth: p.depth + 0.005, kind: 'dot', p, r, fill, stroke });
}

function addSphere(list, cam) {
  const style = (i, depth) => ({ color: depth >= 0 ? palette.grid : palette.gridBack, width: 1 });
  polyline(list, cam, circle((a) => [Math.cos(a), Math.sin(a), 0]), style);
  polyline(list, cam, circle((a) => [Math.cos(a), 0, Math.sin(a)]), style);
  polyline(list, cam, circle((a) => [0, Math.cos(a), Math.sin(a)]), style);
}

function addWorldAxes(list, cam) {
  const axes = [[1, 0, 0, 'X'], [0, 1, 0, 'Y'], [0, 0, 1, 'Z']];
  for (const [x, y, z, name] of axes) {
    segment(list, cam, [-1.25 * x, -1.25 * y, -1.25 * z], [0, 0, 0], { color: palette.gridBack, width: 1, dash: [3, 4] });
    segment(list, cam, [0, 0, 0], [1.25 * x, 1.25 * y, 1.25 * z], { color: palette.world, width: 1, dash: [5, 4] });
    label(list, cam, [1.36 * x, 1.36 * y, 1.36 * z], name, palette.world, '500 13px system-ui, sans-serif');
  }
}

function addObject(list, cam, m) {
  const pts = corners.map((c) => transform(m, c));
  const proj = pts.map((v) => cam.project(v));
  for (const f of faces) {
    const poly = f.idx.map((i) => proj[i]);
    let area = 0;
    for (let i = 0; i < 4; ++i) {
      const a = poly[i];
      const b = poly[(i + 1) % 4];
      area += a.x * b.y - b.x * a.y;
    }
    if (area >= 0) continue; // back-facing (canvas y points down)
    const depth = poly.reduce((s, p) => s + p.depth, 0) / 4;
    list.push({ depth, kind: 'poly', pts: poly, fill: palette.faces[f.name], stroke: 'rgba(15, 23, 42, 0.9)' });
  }
  const body = [[1, 0, 0, 'x', palette.x], [0, 1, 0, 'y', palette.y], [0, 0, 1, 'z', palette.z]];
  for (const [x, y, z, name, color] of body) {
    const tip = transform(m, [x, y, z]);
    segment(list, cam, [0, 0, 0], tip, { color, width: 3 }, 10);
    label(list, cam, transform(m, [1.12 * x, 1.12 * y, 1.12 * z]), name, color, '700 15px system-ui, sans-serif');
  }
  const tip = transform(m, pointer);
  segment(list, cam, [0, 0, 0], tip, { color: palette.pointer, width: 2 }, 10);
  dot(list, cam, tip, 5, palette.pointer, palette.background);
  label(list, cam, transform(m, pointer.map((c) => c * 1.13)), 'p', palette.pointer, 'italic 700 14px system-ui, sans-serif');
}

function addGhost(list, cam, m, name) {
  const pts = corners.map((c) => transform(m, c));
  for (const [a, b] of edges) segment(list, cam, pts[a], pts[b], { color: palette.ghost, width: 1 }, 2);
  const tip = transform(m, pointer);
  segment(list, cam, [0, 0, 0], tip, { color: palette.ghost, width: 1, dash: [2, 3] }, 4);
  dot(list, cam, tip, 4, palette.background, palette.ghost);
  label(list, cam, transform(m, pointer.map((c) => c * 1.2)), name, palette.ghost, '600 13px system-ui, sans-serif');
}

function addPath(list, cam, path, t) {
  const color = palette.methods[path.method];
  const n = path.mats.length - 1;
  // A null matrix is a t where the method is undefined (lerp through 0): a gap.
  const pts = path.mats.map((m) => (m ? transform(m, pointer) : null));
  const width = path.method === 'slerp' ? 3 : 2;
  const dash = path.method === 'lerp' ? [4, 4] : path.method === 'nlerp' ? [10, 4] : null;
  const solid = pts.map((p) => p ?? [0, 0, 0]);
  polyline(list, cam, solid, (i) => {
    if (!pts[i] || !pts[i + 1]) return null;
    return i / n < t ? { color, width, dash } : { color, width: 1, dash, alpha: 0.45 };
  });
  for (let i = 0; i <= n; i += n / 16) if (pts[i]) dot(list, cam, pts[i], path.method === 'slerp' ? 3 : 2.5, color);
  if (path.current) dot(list, cam, transform(path.current, pointer), 6, color, '#ffffff');
}

function paint(ctx, item) {
  ctx.globalAlpha = item.alpha ?? 1;
  if (item.kind === 'line') {
    ctx.strokeStyle = item.color;
    ctx.lineWidth = item.width;
    ctx.setLineDash(item.dash ?? []);
    ctx.beginPath();
    ctx.moveTo(item.a.x, item.a.y);
    ctx.lineTo(item.b.x, item.b.y);
    ctx.stroke();
  } else if (item.kind === 'poly') {
    ctx.setLineDash([]);
    ctx.fillStyle = item.fill;
    ctx.strokeStyle = item.stroke;
    ctx.lineWidth = 1;
    ctx.beginPath();
    item.pts.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
    ctx.closePath();
    ctx.globalAlpha = 0.92;
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.stroke();
  } else if (item.kind === 'dot') {
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.arc(item.p.x, item.p.y, item.r, 0, 2 * Math.PI);
    ctx.fillStyle = item.fill;
    ctx.fill();
    if (item.stroke) {
      ctx.strokeStyle = item.stroke;
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
  } else if (item.kind === 'text') {
    ctx.font = item.font;
    ctx.fillStyle = item.color;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(item.text, item.p.x, item.p.y);
  }
}

export function draw(ctx, view) {
  const { width, height, dpr } = view;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.globalAlpha = 1;
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const cam = makeCamera(view.camera, width, height);

  // The unit sphere's disc, lit from the upper left.
  const [cx, cy] = cam.center;
  const r = cam.sphereRadius;
  const g = ctx.createRadialGradient(cx - r * 0.35, cy - r * 0.4, r * 0.1, cx, cy, r);
  g.addColorStop(0, 'rgba(148, 163, 184, 0.20)');
  g.addColorStop(1, 'rgba(148, 163, 184, 0.04)');
  ctx.fillStyle = g;
  ctx.beginPath();
  ctx.arc(cx, cy, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = palette.grid;
  ctx.lineWidth = 1;
  ctx.stroke();

  const list = [];
  addSphere(list, cam);
  addWorldAxes(list, cam);
  for (const path of view.paths) addPath(list, cam, path, view.t);
  for (const ghost of view.ghosts) addGhost(list, cam, ghost.m, ghost.label);
  if (view.subject.m) addObject(list, cam, view.subject.m);
  list.sort((a, b) => a.depth - b.depth);
  for (const item of list) paint(ctx, item);
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);

  // Legend and t, in screen space.
  ctx.font = '600 13px system-ui, sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = palette.text;
  ctx.fillText(`t = ${view.t.toFixed(3)}`, 12, 18);
  view.paths.forEach((path, i) => {
    const y = 40 + i * 18;
    ctx.strokeStyle = palette.methods[path.method];
    ctx.lineWidth = 3;
    ctx.setLineDash(path.method === 'lerp' ? [4, 4] : path.method === 'nlerp' ? [10, 4] : []);
    ctx.beginPath();
    ctx.moveTo(12, y);
    ctx.lineTo(36, y);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = palette.text;
    ctx.fillText(path.method, 42, y);
  });
}
