// What the 3-D view draws over the scene (render/scene.js) to teach the
// sheet: the rotation axis and angle arc of the current q, a vector v and
// its image q v q⁻¹ (with the cone it turns on), q₁q₂ and q₂q₁ applied to the
// object as two ghosts side by side, the gimbal rings of the Euler
// convention being edited, the normalized ghost of a stretched object, a
// legend telling world axes from body axes, and every label of the view
// placed so that none collide (render/labels.js).  It only projects and
// strokes: each point it is given was computed by quatkit (ui/pictures.js).
//
// overlay = {
//   width, height, cam,                     the scene's camera (render/camera.js)
//   labels: [],                             the scene's own text items, placed with these
//   axis:    { n, arc, tip, text } | null   axis n (unit), the angle arc's points, its label
//   vector:  { v, image, cone } | null      v, rotate(q, v), the points rotate(q^s, v)
//   compose: [{ m, label, offset }] | null  M of q₁q₂ and q₂q₁, drawn beside the object
//   normalized: { m, text } | null          M of q/‖q‖ for a stretched q
//   caption: text | null                    top right: the auto-fit of a stretched q
//   keepOff: { x, y, w, h } | null          a box over the canvas (the drag switch) no label may cover
//   gimbal:  { rings: [{ points, tick, letter }], aligned, near } | null
//   legend:  { world, body, paths }         the legend's two lines, translated (body null: no object drawn); how many paths the scene's legend lists
// }
import { transform } from './camera.js';
import { palette } from './palette.js';
import { paintLabels, textBox } from './labels.js';

const half = [0.5, 0.3, 0.13];
const corners = [];
for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) corners.push([sx * half[0], sy * half[1], sz * half[2]]);
const edges = [];
for (let a = 0; a < 8; ++a) for (let b = a + 1; b < 8; ++b) if ([1, 2, 4].includes(a ^ b)) edges.push([a, b]);

export const colours = {
  axis: '#f8fafc',
  arc: '#fde047',
  vector: '#f8fafc',
  image: '#fb7185',
  compose: ['#a3e635', '#38bdf8'],
  normalized: '#4ade80',
  rings: ['#f97316', '#a855f7', '#14b8a6'],
};
const font = '600 13px system-ui, sans-serif';
const small = '600 12px system-ui, sans-serif';

/** Strokes a 3-D polyline, its far half (behind the origin's depth plane) faint. */
function stroke3d(ctx, cam, points, color, width, dash = []) {
  const p = points.map((v) => cam.project(v));
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  for (const front of [false, true]) {
    ctx.globalAlpha = front ? 1 : 0.35;
    ctx.beginPath();
    for (let i = 0; i + 1 < p.length; ++i) {
      if ((p[i].depth + p[i + 1].depth >= 0) !== front) continue;
      ctx.moveTo(p[i].x, p[i].y);
      ctx.lineTo(p[i + 1].x, p[i + 1].y);
    }
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  return p;
}

function arrow(ctx, cam, from, to, color, width) {
  const [a, b] = stroke3d(ctx, cam, [from, to], color, width);
  arrowHead(ctx, a, b, color, 10, 0.4);
  return b;
}

/** A filled arrowhead at screen point b, pointing away from a. */
function arrowHead(ctx, a, b, color, size, spread) {
  const angle = Math.atan2(b.y - a.y, b.x - a.x);
  ctx.fillStyle = color;
  ctx.beginPath();
  ctx.moveTo(b.x, b.y);
  ctx.lineTo(b.x - size * Math.cos(angle - spread), b.y - size * Math.sin(angle - spread));
  ctx.lineTo(b.x - size * Math.cos(angle + spread), b.y - size * Math.sin(angle + spread));
  ctx.closePath();
  ctx.fill();
}

function wireframe(ctx, cam, m, offset, scale, color, dash = []) {
  const pts = corners.map((c) => {
    const p = transform(m, c);
    return [offset[0] + p[0] * scale, offset[1] + p[1] * scale, offset[2] + p[2] * scale];
  });
  const p = pts.map((v) => cam.project(v));
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (const [a, b] of edges) {
    ctx.moveTo(p[a].x, p[a].y);
    ctx.lineTo(p[b].x, p[b].y);
  }
  ctx.stroke();
  ctx.setLineDash([]);
}

const text = (labels, cam, v, t, color, f = font) => labels.push({ p: cam.project(v), text: t, color, font: f });

/** Paints the overlay; returns the label boxes drawn (their centres and sizes, CSS pixels). */
export function drawOverlay(ctx, overlay) {
  const { cam } = overlay;
  const labels = overlay.labels;
  ctx.globalAlpha = 1;
  if (overlay.gimbal) {
    overlay.gimbal.rings.forEach((ring, i) => {
      const width = overlay.gimbal.near && (i === 0 || i === 2) ? 4 : 2.5;
      stroke3d(ctx, cam, ring.points, colours.rings[i], width);
      const tick = cam.project(ring.tick);
      ctx.fillStyle = colours.rings[i];
      ctx.beginPath();
      ctx.arc(tick.x, tick.y, 4, 0, 2 * Math.PI);
      ctx.fill();
      labels.push({ p: tick, text: `${i + 1}: ${ring.letter}`, color: colours.rings[i], font: small });
    });
  }
  if (overlay.normalized) {
    wireframe(ctx, cam, overlay.normalized.m, [0, 0, 0], 1, colours.normalized, [6, 3]);
    text(labels, cam, transform(overlay.normalized.m, [half[0] * 1.3, -half[1] * 1.3, 0]), overlay.normalized.text, colours.normalized, small);
  }
  if (overlay.axis) {
    const { n, arc } = overlay.axis;
    stroke3d(ctx, cam, [[-1.3 * n[0], -1.3 * n[1], -1.3 * n[2]], [1.3 * n[0], 1.3 * n[1], 1.3 * n[2]]], colours.axis, 1.5, [8, 3, 2, 3]);
    text(labels, cam, [1.42 * n[0], 1.42 * n[1], 1.42 * n[2]], 'n', colours.axis, 'italic 700 14px system-ui, sans-serif');
    if (arc.length > 1) {
      stroke3d(ctx, cam, arc, colours.arc, 2.5);
      arrowHead(ctx, cam.project(arc[arc.length - 2]), cam.project(arc[arc.length - 1]), colours.arc, 9, 0.45);
      text(labels, cam, arc[Math.floor(arc.length / 2)], overlay.axis.text, colours.arc, small);
    }
  }
  if (overlay.vector) {
    const { v, image, cone } = overlay.vector;
    if (cone.length > 1) stroke3d(ctx, cam, cone, colours.image, 1, [3, 3]);
    arrow(ctx, cam, [0, 0, 0], v, colours.vector, 2.5);
    arrow(ctx, cam, [0, 0, 0], image, colours.image, 2.5);
    const tip = cam.project(v);
    ctx.strokeStyle = colours.vector;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(tip.x, tip.y, 7, 0, 2 * Math.PI); // the handle to drag
    ctx.stroke();
    text(labels, cam, v.map((c) => c * 1.12), 'v', colours.vector, 'italic 700 14px system-ui, sans-serif');
    text(labels, cam, image.map((c) => c * 1.12), 'q v q⁻¹', colours.image, 'italic 700 14px system-ui, sans-serif');
  }
  if (overlay.compose) {
    overlay.compose.forEach((g, i) => {
      wireframe(ctx, cam, g.m, g.offset, 0.6, colours.compose[i]);
      const x = transform(g.m, [0.7, 0, 0]);
      arrow(ctx, cam, g.offset, [0, 1, 2].map((k) => g.offset[k] + x[k] * 0.6), palette.x, 2);
      text(labels, cam, [g.offset[0], g.offset[1], g.offset[2] - 0.55], g.label, colours.compose[i]);
    });
  }
  // The legend: world axes (fixed, dashed grey, capitals) and body axes (turning with q, solid colours),
  // bottom left; the scene's own (t and the paths) is top left: no label goes on either.
  const { world, body } = overlay.legend;
  const y0 = overlay.height - 34;
  const legendBoxes = [
    { x: 60, y: 18 + 9 * overlay.legend.paths, w: 120, h: 26 + 18 * overlay.legend.paths },
    ...[[world, y0], [body ?? '', y0 + 18]].map(([t, y]) => {
      const b = textBox(ctx, small, t, 42, y);
      return { ...b, x: (12 + b.x + b.w / 2) / 2, w: b.x + b.w / 2 - 12 };
    }),
  ];
  if (overlay.keepOff) legendBoxes.push(overlay.keepOff); // the drag switch over the canvas
  if (overlay.caption) {
    // top right: what the view does to show a stretched q (an obstacle for the labels too)
    const b = textBox(ctx, small, overlay.caption, 0, 16);
    legendBoxes.push({ ...b, x: overlay.width - 12 - b.w / 2 });
  }
  const boxes = paintLabels(ctx, labels, { width: overlay.width, height: overlay.height }, legendBoxes);
  if (overlay.caption) {
    ctx.font = small;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = colours.normalized;
    ctx.fillText(overlay.caption, overlay.width - 12, 16);
  }
  ctx.font = small;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.strokeStyle = palette.world;
  ctx.lineWidth = 1;
  ctx.setLineDash([5, 4]);
  ctx.beginPath();
  ctx.moveTo(12, y0);
  ctx.lineTo(36, y0);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = palette.world;
  ctx.fillText(world, 42, y0);
  if (body === null) return boxes; // no object drawn (q undefined there): no body axes to tell apart
  [palette.x, palette.y, palette.z].forEach((c, i) => {
    ctx.strokeStyle = c;
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(12 + i * 8, y0 + 18);
    ctx.lineTo(18 + i * 8, y0 + 18);
    ctx.stroke();
  });
  ctx.fillStyle = palette.text;
  ctx.fillText(body, 42, y0 + 18);
  return boxes;
}
