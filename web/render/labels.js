// A label placer for the canvases: labels anchored at projected points are
// moved, when they overlap, to the nearest free place, so that no two labels
// ever share a pixel.  Labels are placed one by one in the order given (the
// first keep their anchor); a label that overlaps one already placed is
// pushed outwards along rings of candidate offsets around its anchor until
// it is free.  The rings grow without bound, so a free place is always
// found: the result never collides, whatever the input.
//
// label = { x, y (the anchor: the box's centre), w, h (the box, CSS pixels) }
// Returns [{ x, y, moved }], the centres to draw at, in the input's order.

const gap = 2; // pixels kept free between two labels

const overlaps = (a, b) => Math.abs(a.x - b.x) * 2 < a.w + b.w + 2 * gap && Math.abs(a.y - b.y) * 2 < a.h + b.h + 2 * gap;

/** The candidate offsets of ring r (r ≥ 1): the square ring at distance r·step, nearest to the anchor first, vertical moves before horizontal at equal distance. */
function ring(r, step) {
  const out = [];
  for (let i = -r; i <= r; ++i) {
    out.push([i, -r], [i, r]);
    if (i !== -r && i !== r) out.push([-r, i], [r, i]);
  }
  out.sort((a, b) => Math.hypot(a[0], a[1]) - Math.hypot(b[0], b[1]) || Math.abs(a[0]) - Math.abs(b[0]) || a[1] - b[1] || a[0] - b[0]);
  return out.map(([i, j]) => [i * step, j * step]);
}
const rings = [];
const ringOf = (r, step) => {
  const key = `${r} ${step}`;
  return (rings[key] ??= ring(r, step));
};

/**
 * Places `labels` so that no two overlap; `bounds` ({ width, height }, optional)
 * keeps a label inside the canvas when a free place inside exists nearby, and
 * no label is put on an `obstacle` (a box drawn in screen space: a legend).
 */
export function placeLabels(labels, bounds = null, obstacles = []) {
  const placed = [...obstacles];
  const inside = (b) => !bounds || (b.x - b.w / 2 >= 0 && b.y - b.h / 2 >= 0 && b.x + b.w / 2 <= bounds.width && b.y + b.h / 2 <= bounds.height);
  const free = (b) => placed.every((p) => !overlaps(b, p));
  for (const label of labels) {
    const step = Math.max(2, Math.round(Math.min(label.w, label.h) / 3));
    let box = { x: label.x, y: label.y, w: label.w, h: label.h };
    let fallback = null; // the first free place found outside the bounds
    for (let r = 1; !(free(box) && inside(box)); ++r) {
      if (free(box) && fallback === null) fallback = box;
      if (fallback !== null && r > 40) {
        box = fallback; // no free place inside the canvas near the anchor: keep the free one outside
        break;
      }
      let found = null;
      for (const [dx, dy] of ringOf(r, step)) {
        const b = { x: label.x + dx, y: label.y + dy, w: label.w, h: label.h };
        if (free(b)) {
          if (inside(b)) {
            found = b;
            break;
          }
          fallback ??= b;
        }
      }
      if (found) box = found;
    }
    placed.push(box);
  }
  return placed.slice(obstacles.length).map((b, i) => ({ x: b.x, y: b.y, moved: b.x !== labels[i].x || b.y !== labels[i].y }));
}

/** Whether any two of the boxes (centres and sizes) overlap: what the placer guarantees never happens. */
export function anyOverlap(boxes) {
  for (let i = 0; i < boxes.length; ++i) for (let j = i + 1; j < boxes.length; ++j) if (overlaps(boxes[i], boxes[j])) return true;
  return false;
}

const widths = new Map(); // font + text → measured width (text changes rarely; measureText is not free)
function measure(ctx, font, text) {
  const key = `${font}\n${text}`;
  let w = widths.get(key);
  if (w === undefined) {
    ctx.font = font;
    w = ctx.measureText(text).width;
    if (widths.size > 2000) widths.clear();
    widths.set(key, w);
  }
  return w;
}
/** A screen-space text's box from its left edge (x, y middle), for `obstacles`. */
export const textBox = (ctx, font, text, left, y) => {
  const w = measure(ctx, font, text);
  return { x: left + w / 2, y, w, h: heightOf(font) };
};
const heightOf = (font) => Number(/(\d+)px/.exec(font)?.[1] ?? 13) + 3;

/**
 * Paints text labels ({ p: { x, y }, text, color, font }) where the placer
 * puts them, over everything else; a label moved away from its anchor gets
 * a thin leader line back to it; `obstacles` are boxes left free.  Returns the boxes drawn (for the tests).
 */
export function paintLabels(ctx, labels, bounds, obstacles = []) {
  const boxes = labels.map((l) => ({ x: l.p.x, y: l.p.y, w: measure(ctx, l.font, l.text) + 2, h: heightOf(l.font) }));
  const at = placeLabels(boxes, bounds, obstacles);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  let font = null;
  labels.forEach((l, i) => {
    const { x, y, moved } = at[i];
    if (moved && Math.hypot(x - l.p.x, y - l.p.y) > boxes[i].h) {
      ctx.strokeStyle = l.color;
      ctx.lineWidth = 0.75;
      ctx.beginPath();
      ctx.moveTo(l.p.x, l.p.y);
      ctx.lineTo(x, y);
      ctx.stroke();
    }
    if (l.font !== font) ctx.font = font = l.font;
    ctx.fillStyle = l.color;
    ctx.fillText(l.text, x, y);
  });
  return at.map((a, i) => ({ x: a.x, y: a.y, w: boxes[i].w, h: boxes[i].h, text: labels[i].text }));
}
