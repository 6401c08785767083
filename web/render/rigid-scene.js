// The rigid-motion mode's 3-D view: two panels side by side, ScLERP on the
// left, slerp of the rotation with lerp of the translation on the right.
// Each shows the two poses (wireframes), the path of the body's tip over
// t ∈ [0, 1] (solid before t, faint after), the box at t, and the screw axis
// of the motion from pose 1 to pose 2 (ScLERP's path winds about it as a
// helix; the separate path does not).  draw(ctx, view) paints what `view`
// describes; every point in it comes from quatkit (model/rigid-motion.js).
//
// view = { width, height, dpr, camera, t, zoom, center,
//   panels: [{ title, color, ghosts: [{ corners, label }], path: [[x, y, z]…], box: corners | null, axes }],
//   screw: { from: [x, y, z], to: [x, y, z], label } | null }
// corners: the 8 box corners as placed by the pose (Float64Array, 3 each, the
// order of boxCorners); axes: the body's origin and axis tips placed by the pose.
import { palette } from './palette.js';
import { createSketch } from './sketch.js';

export const boxHalf = [0.5, 0.3, 0.13];
/** The box's corners in the body frame, x-major (index = 4 sx + 2 sy + sz, s = 1 for +). */
export const boxCorners = Float64Array.from(
  [-1, 1].flatMap((sx) => [-1, 1].flatMap((sy) => [-1, 1].flatMap((sz) => [sx * boxHalf[0], sy * boxHalf[1], sz * boxHalf[2]]))),
);
/** The body frame's origin and axis tips (0.8 long). */
export const bodyAxes = Float64Array.from([0, 0, 0, 0.8, 0, 0, 0, 0.8, 0, 0, 0, 0.8]);
/** The body point whose path is drawn. */
export const tip = [0.5, 0.3, 0.13];

const faceIndex = [
  { name: '+x', idx: [4, 6, 7, 5] },
  { name: '-x', idx: [0, 1, 3, 2] },
  { name: '+y', idx: [2, 3, 7, 6] },
  { name: '-y', idx: [0, 4, 5, 1] },
  { name: '+z', idx: [1, 5, 7, 3] },
  { name: '-z', idx: [0, 2, 6, 4] },
];
const edges = [];
for (let a = 0; a < 8; ++a) for (let b = a + 1; b < 8; ++b) if ([1, 2, 4].includes(a ^ b)) edges.push([a, b]);
const point = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

function panel(ctx, rect, view, p) {
  const sk = createSketch(ctx, rect, view.camera, { zoom: view.zoom, center: view.center });
  ctx.fillStyle = palette.background;
  ctx.fillRect(rect.left, rect.top, rect.width, rect.height);
  // World axes through the origin.
  for (const [v, color] of [[[1, 0, 0], palette.x], [[0, 1, 0], palette.y], [[0, 0, 1], palette.z]]) sk.line([[0, 0, 0], v], color, 1.5, [4, 4], 0.7);
  if (view.screw) {
    sk.line([view.screw.from, view.screw.to], palette.screw, 2, [8, 5]);
    ctx.textAlign = 'left';
    sk.text(view.screw.to, view.screw.label, palette.screw);
  }
  for (const g of p.ghosts) {
    for (const [a, b] of edges) sk.line([point(g.corners, a), point(g.corners, b)], palette.ghost, 1);
    ctx.textAlign = 'center';
    sk.text(point(g.corners, 7), g.label, palette.ghost);
  }
  const n = p.path.length - 1;
  const cut = Math.round(view.t * n);
  sk.line(p.path.slice(0, cut + 1), p.color, 3);
  sk.line(p.path.slice(cut), p.color, 1, [], 0.45);
  if (p.box) {
    sk.solids(faceIndex.map((f) => ({ pts: f.idx.map((i) => point(p.box, i)), fill: palette.faces[f.name] })));
    const o = point(p.axes, 0);
    for (const [i, color] of [[1, palette.x], [2, palette.y], [3, palette.z]]) sk.line([o, point(p.axes, i)], color, 3);
    sk.dot(p.path[Math.round(view.t * n)], 5, p.color, '#ffffff');
  }
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = p.color;
  ctx.font = '600 13px system-ui, sans-serif';
  ctx.fillText(p.title, rect.left + 12, rect.top + 18);
}

export function draw(ctx, view) {
  const { width, height, dpr } = view;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.globalAlpha = 1;
  const half = width / 2;
  view.panels.forEach((p, i) => panel(ctx, { left: i * half, top: 0, width: half, height }, view, p));
  ctx.strokeStyle = palette.grid;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(half, 0);
  ctx.lineTo(half, height);
  ctx.stroke();
  ctx.fillStyle = palette.text;
  ctx.textAlign = 'right';
  ctx.fillText(`t = ${view.t.toFixed(3)}`, width - 12, 18);
}
