// The 3-D view, drawn on a 2-D canvas: draw(ctx, view) paints exactly what
// `view` describes (built by main.js from the state through quatkit) and
// nothing else, so an unchanged view gives identical pixels.
//
// view = {
//   width, height, dpr, camera: { yaw, pitch }, t,
//   subject: { m },                       M_q of the solid object (column-major), or null where undefined
//   ghosts:  [{ m, label }],              wireframes for q₁ and q₂
//   paths:   [{ method, mats, current, label? }]  M_q at t = i/n (null where undefined), and at the current t; the legend's name (default: method)
//   labels:  []                           optional: the text labels are pushed here instead of painted
// }
// The object is a box with coloured faces, its body axes x, y, z and a
// yellow pointer p; every point is moved by M_q (so a non-unit q visibly
// stretches it), then projected by the orbit camera.
//
// Per frame only the moving object is projected anew: the sphere and world
// axes are projected once per camera and canvas size (their far halves
// painted once into a backdrop bitmap), a path or a ghost once
// per camera and per matrices array (main.js keeps those arrays while q₁, q₂
// and the arc stay the same).  Line segments share their style objects, so
// consecutive segments of one style (after the depth sort) are stroked as
// one path: a few dozen strokes a frame instead of several hundred.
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
const sphereCircles = [
  circle((a) => [Math.cos(a), Math.sin(a), 0]),
  circle((a) => [Math.cos(a), 0, Math.sin(a)]),
  circle((a) => [0, Math.cos(a), Math.sin(a)]),
];
const scaled = (v, s) => [v[0] * s, v[1] * s, v[2] * s];

// Styles are shared objects: equal style ⇔ same object, which is what lets the painter merge strokes.
const style = (color, width, dash = null, alpha = 1) => ({ color, width, dash: dash ?? [], alpha });
const styles = {
  sphereFront: style(palette.grid, 1),
  sphereBack: style(palette.gridBack, 1),
  axisBack: style(palette.gridBack, 1, [3, 4]),
  axisFront: style(palette.world, 1, [5, 4]),
  ghost: style(palette.ghost, 1),
  ghostPointer: style(palette.ghost, 1, [2, 3]),
  body: { x: style(palette.x, 3), y: style(palette.y, 3), z: style(palette.z, 3) },
  pointer: style(palette.pointer, 2),
};
const methodDash = { slerp: null, nlerp: [10, 4], lerp: [4, 4], squad: [10, 4], spline: null }; // (squad, spline: the keyframe mode)
const pathStyles = Object.fromEntries(
  Object.keys(methodDash).map((m) => {
    const width = m === 'slerp' ? 3 : 2;
    return [m, { done: style(palette.methods[m], width, methodDash[m]), ahead: style(palette.methods[m], 1, methodDash[m], 0.45) }];
  }),
);

const noDash = [];
const cameraKey = (view) => `${view.camera.yaw},${view.camera.pitch},${view.camera.zoom ?? 1},${view.width},${view.height}`;

/** Segments of a 3-D polyline as display items (depth = the mean of its ends); `styleOf(i, depth)` may return null to skip one. */
function polylineItems(out, cam, points, styleOf) {
  const p = points.map((v) => (v ? cam.project(v) : null));
  for (let i = 0; i + 1 < p.length; ++i) {
    if (!p[i] || !p[i + 1]) continue;
    const depth = (p[i].depth + p[i + 1].depth) / 2;
    const s = styleOf(i, depth);
    if (s) out.push({ depth, kind: 'line', a: p[i], b: p[i + 1], style: s, index: i });
  }
  return p;
}

function segmentItems(out, cam, a, b, s, pieces = 6) {
  const pts = [];
  for (let i = 0; i <= pieces; ++i) {
    const u = i / pieces;
    pts.push([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u]);
  }
  polylineItems(out, cam, pts, () => s);
}

function labelItem(out, cam, v, text, color, font = '600 13px system-ui, sans-serif') {
  const p = cam.project(v);
  out.push({ depth: p.depth + 0.01, kind: 'text', p, text, color, font });
}

function dotItem(out, cam, v, r, fill, stroke = null) {
  const p = cam.project(v);
  out.push({ depth: p.depth + 0.005, kind: 'dot', p, r, fill, stroke });
}

/** The sphere's three great circles and the world axes: they move only with the camera. */
function staticItems(cam) {
  const out = [];
  for (const c of sphereCircles) polylineItems(out, cam, c, (i, depth) => (depth >= 0 ? styles.sphereFront : styles.sphereBack));
  for (const [x, y, z, name] of [[1, 0, 0, 'X'], [0, 1, 0, 'Y'], [0, 0, 1, 'Z']]) {
    segmentItems(out, cam, [-1.25 * x, -1.25 * y, -1.25 * z], [0, 0, 0], styles.axisBack);
    segmentItems(out, cam, [0, 0, 0], [1.25 * x, 1.25 * y, 1.25 * z], styles.axisFront);
    labelItem(out, cam, [1.36 * x, 1.36 * y, 1.36 * z], name, palette.world, '500 13px system-ui, sans-serif');
  }
  return out;
}

/** A path's items for both halves (done before t, ahead after), projected once per camera. */
function pathItems(cam, path) {
  const n = path.mats.length - 1;
  const pts = path.mats.map((m) => (m ? transform(m, pointer) : null));
  const { done, ahead } = pathStyles[path.method];
  const lines = [];
  polylineItems(lines, cam, pts, () => done);
  const dots = [];
  const color = palette.methods[path.method];
  for (let i = 0; i <= n; i += n / 16) if (pts[i]) dotItem(dots, cam, pts[i], path.method === 'slerp' ? 3 : 2.5, color);
  return { n, lines: lines.map((l) => ({ done: l, ahead: { ...l, style: ahead } })), dots };
}

function ghostItems(cam, m, name) {
  const out = [];
  const pts = corners.map((c) => transform(m, c));
  for (const [a, b] of edges) segmentItems(out, cam, pts[a], pts[b], styles.ghost, 2);
  const tip = transform(m, pointer);
  segmentItems(out, cam, [0, 0, 0], tip, styles.ghostPointer, 4);
  dotItem(out, cam, tip, 4, palette.background, palette.ghost);
  labelItem(out, cam, transform(m, scaled(pointer, 1.2)), name, palette.ghost);
  return out;
}

function objectItems(out, cam, m) {
  const proj = corners.map((c) => cam.project(transform(m, c)));
  for (const f of faces) {
    const poly = f.idx.map((i) => proj[i]);
    let area = 0;
    for (let i = 0; i < 4; ++i) {
      const a = poly[i];
      const b = poly[(i + 1) % 4];
      area += a.x * b.y - b.x * a.y;
    }
    if (area >= 0) continue; // back-facing (canvas y points down)
    const depth = (poly[0].depth + poly[1].depth + poly[2].depth + poly[3].depth) / 4;
    out.push({ depth, kind: 'poly', pts: poly, fill: palette.faces[f.name], stroke: 'rgba(15, 23, 42, 0.9)' });
  }
  for (const [x, y, z, name, color] of [[1, 0, 0, 'x', palette.x], [0, 1, 0, 'y', palette.y], [0, 0, 1, 'z', palette.z]]) {
    segmentItems(out, cam, [0, 0, 0], transform(m, [x, y, z]), styles.body[name], 10);
    labelItem(out, cam, transform(m, [1.12 * x, 1.12 * y, 1.12 * z]), name, color, '700 15px system-ui, sans-serif');
  }
  const tip = transform(m, pointer);
  segmentItems(out, cam, [0, 0, 0], tip, styles.pointer, 10);
  dotItem(out, cam, tip, 5, palette.pointer, palette.background);
  labelItem(out, cam, transform(m, scaled(pointer, 1.13)), 'p', palette.pointer, 'italic 700 14px system-ui, sans-serif');
}

// What does not change from frame to frame is drawn once into a bitmap and
// copied each frame (drawImage): the backdrop, each label, the legend.  New
// static drawing belongs there too, through paintBitmap / labelSprite, not
// in the per-frame list.

/**
 * A bitmap of width × height device pixels painted once by paint(ctx): an
 * ImageBitmap where the browser has OffscreenCanvas (copying it takes no
 * snapshot of a canvas each frame), else a canvas.
 */
function paintBitmap(width, height, opaque, paint) {
  const canvas = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(width, height) : Object.assign(document.createElement('canvas'), { width, height });
  paint(canvas.getContext('2d', { alpha: !opaque }));
  return canvas.transferToImageBitmap ? canvas.transferToImageBitmap() : canvas;
}

const sprites = new Map(); // `${dpr} ${font} ${color} ${text}` → { bitmap, x, y, width, height }
/**
 * A label (centred on its point, as fillText with textAlign centre and
 * textBaseline middle draws it) rendered once: its bitmap, and the point's
 * place in it (device pixels).  Shaping and rasterizing text each frame
 * cost more than copying its pixels.
 */
function labelSprite(text, font, color, dpr) {
  const key = `${dpr} ${font} ${color} ${text}`;
  let sprite = sprites.get(key);
  if (sprite) return sprite;
  const pad = 2;
  const measure = (typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1) : document.createElement('canvas')).getContext('2d');
  measure.font = font;
  measure.textAlign = 'center';
  measure.textBaseline = 'middle';
  const m = measure.measureText(text);
  const x = Math.ceil(m.actualBoundingBoxLeft * dpr) + pad;
  const y = Math.ceil(m.actualBoundingBoxAscent * dpr) + pad;
  const width = x + Math.ceil(m.actualBoundingBoxRight * dpr) + pad;
  const height = y + Math.ceil(m.actualBoundingBoxDescent * dpr) + pad;
  const bitmap = paintBitmap(width, height, false, (c) => {
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.font = font;
    c.fillStyle = color;
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    c.fillText(text, x / dpr, y / dpr);
  });
  sprites.set(key, (sprite = { bitmap, x, y, width, height }));
  return sprite;
}

/**
 * Paints display items far to near, batched: the line segments and the
 * plain dots met between two "solid" items (a face, a label, an outlined
 * dot) are gathered per style and stroked (filled) as one path each,
 * together when the next solid item comes, so that a frame makes a few
 * dozen strokes instead of one per segment (about 370 before, the main
 * cost of rasterizing the view).  Depth order is kept exactly between
 * solid items and everything else — a face hides the lines behind it and is
 * crossed by the ones in front; only where two thin lines of different
 * styles cross between the same two solid items may the other be on top.
 * Each segment stays its own subpath (moveTo + lineTo), so dashes restart
 * per segment as before.  Canvas state is set only when it changes (a font
 * or colour string is parsed each time it is assigned).
 */
function createPainter(ctx, dpr = 1, labelSink = null) {
  let font = null;
  let fill = null;
  let stroke = null;
  let width = null;
  let alpha = null;
  let dash = null;
  // What is gathered, as flat coordinate lists (no Path2D to allocate):
  // style → [ax, ay, bx, by, …] in the order styles were first met, and
  // fill colour → [x, y, r, …] of plain dots.  The lists are reused.
  const lines = new Map();
  const dots = new Map();
  const gather = (map, key) => {
    let list = map.get(key);
    if (!list) map.set(key, (list = []));
    return list;
  };
  const setFont = (f) => {
    if (f !== font) ctx.font = font = f;
  };
  const setFill = (c) => {
    if (c !== fill) ctx.fillStyle = fill = c;
  };
  const setStroke = (c, w) => {
    if (c !== stroke) ctx.strokeStyle = stroke = c;
    if (w !== width) ctx.lineWidth = width = w;
  };
  const setAlpha = (a) => {
    if (a !== alpha) ctx.globalAlpha = alpha = a;
  };
  const setDash = (d) => {
    if (d !== dash) ctx.setLineDash((dash = d));
  };
  const flush = () => {
    for (const [s, xy] of lines) {
      if (xy.length === 0) continue;
      setAlpha(s.alpha);
      setStroke(s.color, s.width);
      setDash(s.dash);
      ctx.beginPath();
      for (let i = 0; i < xy.length; i += 4) {
        ctx.moveTo(xy[i], xy[i + 1]);
        ctx.lineTo(xy[i + 2], xy[i + 3]);
      }
      ctx.stroke();
      xy.length = 0;
    }
    for (const [color, xyr] of dots) {
      if (xyr.length === 0) continue;
      setAlpha(1);
      setFill(color);
      ctx.beginPath();
      for (let i = 0; i < xyr.length; i += 3) {
        ctx.moveTo(xyr[i] + xyr[i + 2], xyr[i + 1]);
        ctx.arc(xyr[i], xyr[i + 1], xyr[i + 2], 0, 2 * Math.PI);
      }
      ctx.fill();
      xyr.length = 0;
    }
  };
  return {
    item(item) {
      if (item.kind === 'line') {
        gather(lines, item.style).push(item.a.x, item.a.y, item.b.x, item.b.y);
        return;
      }
      if (item.kind === 'dot' && !item.stroke) {
        gather(dots, item.fill).push(item.p.x, item.p.y, item.r);
        return;
      }
      flush();
      setAlpha(1);
      setDash(noDash);
      if (item.kind === 'poly') {
        setFill(item.fill);
        setStroke(item.stroke, 1);
        ctx.beginPath();
        ctx.moveTo(item.pts[0].x, item.pts[0].y);
        for (let i = 1; i < item.pts.length; ++i) ctx.lineTo(item.pts[i].x, item.pts[i].y);
        ctx.closePath();
        setAlpha(0.92);
        ctx.fill();
        setAlpha(1);
        ctx.stroke();
      } else if (item.kind === 'dot') {
        ctx.beginPath();
        ctx.arc(item.p.x, item.p.y, item.r, 0, 2 * Math.PI);
        setFill(item.fill);
        ctx.fill();
        setStroke(item.stroke, 1.5);
        ctx.stroke();
      } else if (item.kind === 'text' && labelSink) {
        labelSink.push(item); // placed with the others' labels, so that none collide (render/labels.js)
      } else if (item.kind === 'text') {
        const s = labelSprite(item.text, item.font, item.color, dpr);
        // At whole device pixels: the sprite is copied, not resampled.
        ctx.drawImage(s.bitmap, Math.round(item.p.x * dpr - s.x) / dpr, Math.round(item.p.y * dpr - s.y) / dpr, s.width / dpr, s.height / dpr);
      }
    },
    /** Paints what is gathered and leaves the context opaque and undashed. */
    flush() {
      flush();
      setAlpha(1);
      setDash(noDash);
    },
    setFont,
    setFill,
  };
}

// What is projected once per camera and canvas size (and per matrices array).
let projected = { key: '', cam: null, items: null, bitmap: null, ctx: null };
let perArray = new WeakMap(); // mats array or ghost matrix → its items, for projected.key
function cached(source, make) {
  let entry = perArray.get(source);
  if (!entry) perArray.set(source, (entry = make()));
  return entry;
}

// The background — sphere, world axes, paths and ghosts — moves only with the
// camera or when q₁, q₂ change: its items are depth-sorted once, and each
// frame only the object's few dozen items are sorted and merged into it.
// A path segment is stored as its two styles (done before t, ahead after).
let background = { sources: [], items: [] };
function backgroundOf(cam, view) {
  const sources = [projected.key, ...view.paths.map((p) => p.mats), ...view.ghosts.map((g) => g.m)];
  if (sources.length === background.sources.length && sources.every((x, i) => x === background.sources[i])) return background.items;
  const items = [...projected.items];
  for (const path of view.paths) {
    const p = cached(path.mats, () => pathItems(cam, path));
    for (const l of p.lines) items.push({ depth: l.done.depth, kind: 'pair', pair: l, at: l.done.index / p.n });
    items.push(...p.dots);
  }
  for (const ghost of view.ghosts) items.push(...cached(ghost.m, () => ghostItems(cam, ghost.m, ghost.label)));
  items.sort((a, b) => a.depth - b.depth);
  background = { sources, items };
  return items;
}
const moving = []; // the object's items and the current points, reused from frame to frame

/**
 * The backdrop for one camera and canvas size, painted once into its own
 * bitmap: the background, the sphere's lit disc, and the far halves of the
 * sphere's circles and of the world axes (faint lines behind the origin,
 * drawn under everything).  Returns the bitmap and the near static items,
 * which stay in the depth-sorted list.
 */
function paintBackdrop(view, cam) {
  const { width, height, dpr } = view;
  const all = staticItems(cam);
  const far = (item) => item.kind === 'line' && (item.style === styles.sphereBack || item.style === styles.axisBack);
  const bitmap = paintBitmap(Math.round(width * dpr), Math.round(height * dpr), true, (b) => {
    b.setTransform(dpr, 0, 0, dpr, 0, 0);
    b.fillStyle = palette.background;
    b.fillRect(0, 0, width, height);
    const [cx, cy] = cam.center;
    const r = cam.sphereRadius;
    const gradient = b.createRadialGradient(cx - r * 0.35, cy - r * 0.4, r * 0.1, cx, cy, r);
    gradient.addColorStop(0, 'rgba(148, 163, 184, 0.20)');
    gradient.addColorStop(1, 'rgba(148, 163, 184, 0.04)');
    b.fillStyle = gradient;
    b.beginPath();
    b.arc(cx, cy, r, 0, 2 * Math.PI);
    b.fill();
    b.strokeStyle = palette.grid;
    b.lineWidth = 1;
    b.stroke();
    const painter = createPainter(b, dpr);
    for (const item of all.filter(far).sort((x, y) => x.depth - y.depth)) painter.item(item);
    painter.flush();
  });
  return { bitmap, near: all.filter((item) => !far(item)) };
}

export function draw(ctx, view) {
  const { dpr } = view;
  const key = cameraKey(view);
  if (key !== projected.key || projected.ctx !== ctx) {
    const cam = makeCamera(view.camera, view.width, view.height);
    const { bitmap, near } = paintBackdrop(view, cam);
    projected.bitmap?.close?.(); // (an ImageBitmap's memory is freed now, not at the next collection)
    projected = { key, cam, items: near, bitmap, ctx };
    perArray = new WeakMap();
    background = { sources: [], items: [] };
  }
  const { cam } = projected;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.setLineDash(noDash);
  ctx.drawImage(projected.bitmap, 0, 0);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);

  const items = backgroundOf(cam, view);
  moving.length = 0;
  for (const path of view.paths) if (path.current) dotItem(moving, cam, transform(path.current, pointer), 6, palette.methods[path.method], '#ffffff');
  if (view.subject.m) objectItems(moving, cam, view.subject.m);
  moving.sort((a, b) => a.depth - b.depth);

  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const painter = createPainter(ctx, dpr, view.labels ?? null);
  // Merge the two depth-sorted lists, far to near.
  let j = 0;
  for (const item of items) {
    while (j < moving.length && moving[j].depth < item.depth) painter.item(moving[j++]);
    painter.item(item.kind === 'pair' ? (item.at < view.t ? item.pair.done : item.pair.ahead) : item);
  }
  while (j < moving.length) painter.item(moving[j++]);
  painter.flush();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);

  // Legend and t, in screen space.
  painter.setFont(legendFont);
  ctx.textAlign = 'left';
  painter.setFill(palette.text);
  ctx.fillText(`t = ${view.t.toFixed(3)}`, 12, 18);
  const legend = legendOf(view.paths.map((p) => [p.method, p.label ?? p.method]), dpr);
  if (legend) ctx.drawImage(legend.bitmap, 0, legend.top, legend.bitmap.width / dpr, legend.bitmap.height / dpr);
}

const legendFont = '600 13px system-ui, sans-serif';
let legendCache = { key: '', legend: null };
/** The paths' legend (a line in each path's style, its name), painted once per set of paths shown and dpr. */
function legendOf(entries, dpr) {
  const key = `${dpr} ${entries.map(([method, label]) => `${method}=${label}`).join()}`;
  if (key === legendCache.key) return legendCache.legend;
  legendCache.legend?.bitmap.close?.();
  const top = 28; // CSS pixels: the rows are centred at y = 40 + 18 i
  const legend =
    entries.length === 0
      ? null
      : {
          top,
          bitmap: paintBitmap(Math.ceil(160 * dpr), Math.ceil((entries.length * 18 + 6) * dpr), false, (c) => {
            c.setTransform(dpr, 0, 0, dpr, 0, -top * dpr);
            c.font = legendFont;
            c.fillStyle = palette.text;
            c.textAlign = 'left';
            c.textBaseline = 'middle';
            entries.forEach(([method, label], i) => {
              const y = 40 + i * 18;
              const s = pathStyles[method].done;
              c.strokeStyle = s.color;
              c.lineWidth = 3;
              c.setLineDash(s.dash);
              c.beginPath();
              c.moveTo(12, y);
              c.lineTo(36, y);
              c.stroke();
              c.setLineDash([]);
              c.fillText(label, 42, y);
            });
          }),
        };
  legendCache = { key, legend };
  return legend;
}
