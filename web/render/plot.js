// The angular-speed plot: draw(ctx, plot) is pure, and returns the scale
// it used (so the page can state it and the tests can check the picture).
//
// plot = {
//   width, height, dpr, t,
//   n,                         samples per unit t
//   speeds: { slerp, nlerp, lerp } | subset,  speed of step i (° per unit t: quatkit's
//                              angularDistance between samples i and i + 1, times n), null where undefined
//   lerpNorms: [‖lerp(i/n)‖] | null,          from quatkit's norm, null where undefined
//   reference,                 slerp's speed (° per unit t), shown or not: the scale never hides it
//   labels: { speed, norm, peak }             axis titles; peak: "{value}" → text for a clipped peak
// }
//
// The vertical scale comes from the curves drawn: the largest speed shown,
// rounded up to a grid step, but at most 3.5× slerp's speed (under 5× once
// rounded) so that a spike
// (nlerp or lerp close to the zero quaternion) does not flatten slerp to
// the floor; a spike above the top is clipped and its peak written there.
// The current t is an element over the canvas, not a line on it (see draw).
import { palette } from './palette.js';

const dashes = { slerp: [], nlerp: [10, 4], lerp: [4, 4] };
const margins = { left: 58, right: 34, top: 24, bottom: 26 };

/** The smallest round step (1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10ᵏ) with at most `count` steps up to `max`, and the top: a multiple of it. */
export function niceScale(max, count = 4) {
  if (!(max > 0) || !Number.isFinite(max)) return { step: 45, top: 180 };
  const raw = max / count;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10].map((m) => m * p).find((s) => s >= raw);
  return { step, top: Math.ceil(max / step - 1e-9) * step };
}

const finiteMax = (xs) => xs.reduce((m, v) => (v !== null && Number.isFinite(v) && v > m ? v : m), 0);

/** The speed axis for the curves drawn: { step, top } in ° per unit t, and the cap applied to spikes. */
export function speedScale(speeds, reference) {
  const drawn = Math.max(0, ...Object.values(speeds).map(finiteMax));
  const cap = reference > 0 ? 3.5 * reference : Infinity;
  const wanted = Math.max(reference, Math.min(drawn, cap));
  return niceScale(wanted * 1.08);
}

const trimZeros = (x) => String(Number(x.toPrecision(6)));

function layout(plot) {
  const { width, height } = plot;
  return { left: margins.left, right: width - margins.right, top: margins.top, bottom: height - margins.bottom };
}

function paintStatic(ctx, plot, box, scale) {
  const { width, height, dpr, n } = plot;
  const { left, right, top, bottom } = box;
  const xOf = (t) => left + (right - left) * t;
  const yOf = (v) => bottom - (bottom - top) * Math.min(1, v / scale.top);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);

  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillStyle = palette.text;
  // t ticks and vertical grid.
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  ctx.strokeStyle = palette.gridBack;
  ctx.beginPath();
  for (const t of [0, 0.25, 0.5, 0.75, 1]) {
    ctx.fillText(String(t), xOf(t), bottom + 6);
    ctx.moveTo(xOf(t), top);
    ctx.lineTo(xOf(t), bottom);
  }
  // Speed ticks (°/unit t) and horizontal grid.
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let k = 0; k * scale.step <= scale.top + 1e-9; ++k) {
    const v = k * scale.step;
    ctx.fillText(`${trimZeros(v)}°`, left - 6, yOf(v));
    ctx.moveTo(left, yOf(v));
    ctx.lineTo(right, yOf(v));
  }
  ctx.stroke();
  ctx.strokeStyle = palette.grid;
  ctx.strokeRect(left, top, right - left, bottom - top);
  ctx.textAlign = 'left';
  ctx.fillText(plot.labels.speed, 8, 11);

  // Curves: the speed of step i is drawn at its midpoint t = (i + ½)/n.
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top - 2, right - left, bottom - top + 4);
  ctx.clip();
  const peaks = [];
  for (const [method, speeds] of Object.entries(plot.speeds)) {
    ctx.strokeStyle = palette.methods[method];
    ctx.lineWidth = method === 'slerp' ? 3 : 2;
    ctx.setLineDash(dashes[method]);
    ctx.beginPath();
    let peak = null;
    speeds.forEach((v, i) => {
      if (v === null || !Number.isFinite(v)) return; // undefined there (through the zero quaternion): a gap
      const x = xOf((i + 0.5) / n);
      if (v > scale.top && (peak === null || v > peak.v)) peak = { v, x };
      if (i === 0 || speeds[i - 1] === null) ctx.moveTo(x, yOf(v));
      else ctx.lineTo(x, yOf(v));
    });
    ctx.stroke();
    if (peak) peaks.push({ method, ...peak });
  }
  // ‖lerp(t)‖ on the right axis, 0 to at least 1.
  let normTop = null;
  if (plot.lerpNorms) {
    normTop = Math.max(1.1, finiteMax(plot.lerpNorms) * 1.08);
    const nOf = (v) => bottom - (bottom - top) * (v / normTop);
    ctx.strokeStyle = palette.methods.lerp;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([1, 3]);
    ctx.beginPath();
    plot.lerpNorms.forEach((v, i) => {
      if (v === null) return;
      const x = xOf(i / n);
      if (i === 0 || plot.lerpNorms[i - 1] === null) ctx.moveTo(x, nOf(v));
      else ctx.lineTo(x, nOf(v));
    });
    ctx.stroke();
    ctx.restore();
    ctx.setLineDash([]);
    ctx.fillStyle = palette.methods.lerp;
    ctx.textAlign = 'left';
    ctx.fillText('1', right + 6, nOf(1));
    ctx.fillText('0', right + 6, bottom);
    ctx.textAlign = 'right';
    ctx.fillText(plot.labels.norm, width - 8, 11);
  } else {
    ctx.restore();
  }
  // A clipped spike: its peak, written at the top.
  ctx.setLineDash([]);
  ctx.textBaseline = 'top';
  for (const p of peaks) {
    ctx.fillStyle = palette.methods[p.method];
    ctx.textAlign = p.x > (left + right) / 2 ? 'right' : 'left';
    ctx.fillText(plot.labels.peak.replace('{value}', `${Math.round(p.v)}°`), p.x, top + 3);
  }
  return { normTop, peaks };
}

const cache = { key: null, result: null, ctx: null };

/** The canvas was drawn by something else (another mode of the page): repaint it whole next time. */
export function forget() {
  cache.key = null;
}

/**
 * Draws the plot; returns { top, step, box, normTop, peaks } — the speed at
 * the top of the frame and between grid lines (° per unit t), the frame in
 * CSS pixels, the top of the norm axis, the clipped peaks.  The canvas is
 * repainted only when what it shows changed; the current t is not on it but
 * on `cursor` (render/plot-cursor.js), an element laid over the canvas (at
 * `offset` from the canvas's corner) that only moves — so playing changes no
 * pixel of the plot and the browser has nothing to repaint or upload for it;
 * plot.motion = { playing, speed, mode, direction } lets the compositor move it.
 */
export function draw(ctx, plot, cursor, offset = { left: 0, top: 0 }) {
  const { width, height, dpr } = plot;
  const box = layout(plot);
  const scale = speedScale(plot.speeds, plot.reference);
  const key = [plot.speeds, plot.lerpNorms, width, height, dpr, plot.labels.speed, plot.labels.norm, plot.labels.peak, scale.top];
  if (cache.ctx !== ctx || !cache.key || key.some((k, i) => k !== cache.key[i])) {
    Object.assign(cache, { key, ctx, result: paintStatic(ctx, plot, box, scale) });
  }
  cursor.place({
    x0: offset.left + box.left,
    x1: offset.left + box.right,
    top: offset.top + box.top,
    height: box.bottom - box.top,
    t: plot.t,
    motion: plot.motion,
  });
  return { ...scale, box, ...cache.result };
}
