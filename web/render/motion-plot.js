// The keyframe mode's plots: angular speed |ω| (°/s) above, angular
// acceleration |α| (°/s²) below, over the track's time, for slerp, squad and
// the C² spline; the key times are the vertical grid.  draw(ctx, plot) is
// pure and returns the scales and frames it used (for the page's text and
// the tests).  Slerp's acceleration is zero inside each segment and an impulse
// at each inner key (its speed jumps there): those are drawn as marks.
//
// plot = {
//   width, height, dpr,
//   keyTimes: [t₀ … t_N],
//   rates: { slerp|squad|spline: { t: [], speeds: [] (°/s), accels: [] (°/s²) } },
//   labels: { speed, accel, impulse }
// }
import { palette } from './palette.js';
import { niceScale } from './plot.js';

const margins = { left: 62, right: 16, top: 26, bottom: 24, gap: 36 };
const dashes = { slerp: [], squad: [10, 4], spline: [] };
const widths = { slerp: 3, squad: 2, spline: 2 };
const trim = (x) => String(Number(x.toPrecision(6)));
const finiteMax = (xs) => xs.reduce((m, v) => (Number.isFinite(v) && v > m ? v : m), 0);

function frames(plot) {
  const { width, height } = plot;
  const inner = (height - margins.top - margins.bottom - margins.gap) / 2;
  const speed = { left: margins.left, right: width - margins.right, top: margins.top, bottom: margins.top + inner };
  const accel = { left: margins.left, right: width - margins.right, top: speed.bottom + margins.gap, bottom: height - margins.bottom };
  return { speed, accel };
}

function panel(ctx, plot, box, scale, values, title, unit) {
  const t0 = plot.keyTimes[0];
  const span = plot.keyTimes.at(-1) - t0;
  const xOf = (t) => box.left + ((box.right - box.left) * (t - t0)) / span;
  const yOf = (v) => box.bottom - (box.bottom - box.top) * Math.min(1, v / scale.top);
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.strokeStyle = palette.gridBack;
  ctx.fillStyle = palette.text;
  ctx.font = '12px system-ui, sans-serif';
  ctx.beginPath();
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let k = 0; k * scale.step <= scale.top + 1e-9; ++k) {
    const v = k * scale.step;
    ctx.fillText(`${trim(v)}${unit}`, box.left - 6, yOf(v));
    ctx.moveTo(box.left, yOf(v));
    ctx.lineTo(box.right, yOf(v));
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const t of plot.keyTimes) {
    ctx.moveTo(xOf(t), box.top);
    ctx.lineTo(xOf(t), box.bottom);
    ctx.fillText(trim(t), xOf(t), box.bottom + 5);
  }
  ctx.stroke();
  ctx.strokeStyle = palette.grid;
  ctx.strokeRect(box.left, box.top, box.right - box.left, box.bottom - box.top);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  ctx.fillText(title, box.left, box.top - 7); // right of the tick labels, above the frame
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.left, box.top - 2, box.right - box.left, box.bottom - box.top + 4);
  ctx.clip();
  for (const [method, rates] of Object.entries(plot.rates)) {
    const v = rates[values];
    ctx.strokeStyle = palette.methods[method];
    ctx.lineWidth = widths[method];
    ctx.setLineDash(dashes[method]);
    ctx.beginPath();
    rates.t.forEach((t, i) => (i === 0 ? ctx.moveTo(xOf(t), yOf(v[i])) : ctx.lineTo(xOf(t), yOf(v[i]))));
    ctx.stroke();
  }
  ctx.restore();
  return xOf;
}

export function draw(ctx, plot) {
  const { width, height, dpr } = plot;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const box = frames(plot);
  const all = (key) => Object.values(plot.rates).flatMap((r) => r[key]);
  const speed = niceScale(finiteMax(all('speeds')) * 1.08);
  const accel = niceScale(finiteMax(all('accels')) * 1.08);
  panel(ctx, plot, box.speed, speed, 'speeds', plot.labels.speed, '°');
  const xOf = panel(ctx, plot, box.accel, accel, 'accels', plot.labels.accel, '°');
  // Slerp's impulses: its speed jumps at each inner key.
  if (plot.rates.slerp) {
    ctx.strokeStyle = palette.methods.slerp;
    ctx.fillStyle = palette.methods.slerp;
    ctx.lineWidth = 2;
    ctx.setLineDash([3, 3]);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.beginPath();
    for (const t of plot.keyTimes.slice(1, -1)) {
      ctx.moveTo(xOf(t), box.accel.bottom);
      ctx.lineTo(xOf(t), box.accel.top + 14);
    }
    ctx.stroke();
    ctx.setLineDash([]);
    for (const t of plot.keyTimes.slice(1, -1)) ctx.fillText('↑', xOf(t), box.accel.top + 1);
    ctx.textAlign = 'right';
    ctx.fillText(plot.labels.impulse, box.accel.right - 4, box.accel.top + 3);
  }
  return { speed, accel, box };
}
