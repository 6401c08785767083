// The angular-speed plot: draw(ctx, plot) is pure.
//
// plot = {
//   width, height, dpr, t,
//   n,                         samples per unit t
//   steps: { slerp, nlerp, lerp } | subset,  angle turned per step (rad, from quatkit's angularDistance)
//   lerpNorms: [‖lerp(i/n)‖] | null,         from quatkit's norm
//   total,                     angularDistance(q₁, q₂): slerp's constant speed per unit t
//   totalText,                 that speed, written for the axis ("150°")
//   labels: { speed, norm }
// }
import { palette } from './palette.js';

const dashes = { slerp: [], nlerp: [10, 4], lerp: [4, 4] };

export function draw(ctx, plot) {
  const { width, height, dpr, n } = plot;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  const left = 52;
  const right = width - 30;
  const top = 24;
  const bottom = height - 26;
  const xOf = (t) => left + (right - left) * t;

  // Vertical scale: slerp's constant speed at 1/2.2 of the height, others clipped at the top.
  const slerpStep = plot.total / n;
  const ymax = slerpStep > 0 ? slerpStep * 2.2 : 1;
  const yOf = (v) => bottom - (bottom - top) * Math.min(1.04, v / ymax);

  // Frame, t ticks.
  ctx.strokeStyle = palette.grid;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.strokeRect(left, top, right - left, bottom - top);
  ctx.fillStyle = palette.text;
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const t of [0, 0.25, 0.5, 0.75, 1]) {
    ctx.fillText(String(t), xOf(t), bottom + 6);
    ctx.strokeStyle = palette.gridBack;
    ctx.beginPath();
    ctx.moveTo(xOf(t), top);
    ctx.lineTo(xOf(t), bottom);
    ctx.stroke();
  }
  // Left axis: ω, with slerp's value marked.
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.fillText('0', left - 6, bottom);
  if (slerpStep > 0) ctx.fillText(plot.totalText, left - 6, yOf(slerpStep));
  ctx.textAlign = 'left';
  ctx.fillText(plot.labels.speed, 8, 11);

  // Curves: the speed of step i is drawn at its midpoint t = (i + ½)/n.
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top - 2, right - left, bottom - top + 4);
  ctx.clip();
  for (const [method, steps] of Object.entries(plot.steps)) {
    ctx.strokeStyle = palette.methods[method];
    ctx.lineWidth = method === 'slerp' ? 3 : 2;
    ctx.setLineDash(dashes[method]);
    ctx.beginPath();
    steps.forEach((v, i) => {
      if (v === null) return; // undefined there (lerp through 0): a gap
      const x = xOf((i + 0.5) / n);
      const y = yOf(v);
      if (i === 0 || steps[i - 1] === null) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    ctx.stroke();
  }
  // ‖lerp(t)‖ on the right axis (0…1).
  if (plot.lerpNorms) {
    const nOf = (v) => bottom - (bottom - top) * Math.min(1.04, v / 1.1);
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
  // Current t.
  ctx.setLineDash([]);
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(xOf(plot.t), top);
  ctx.lineTo(xOf(plot.t), bottom);
  ctx.stroke();
}
