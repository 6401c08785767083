// Line drawing in one panel of a canvas, for the rigid-motion mode's two
// side-by-side views: the orbit camera of camera.js placed in a rectangle of
// the canvas, world points scaled by `zoom` about `center` before projection
// (drawing only: the points themselves come from quatkit).
import { makeCamera } from './camera.js';

export function createSketch(ctx, { left, top, width, height }, camera, { zoom = 1, center = [0, 0, 0] } = {}) {
  const cam = makeCamera(camera, width, height);
  const project = (v) => {
    const p = cam.project([(v[0] - center[0]) * zoom, (v[1] - center[1]) * zoom, (v[2] - center[2]) * zoom]);
    return { x: left + p.x, y: top + p.y, depth: p.depth };
  };
  return {
    project,
    /** A polyline (null points break it). */
    line(points, color, width = 1, dash = [], alpha = 1) {
      ctx.strokeStyle = color;
      ctx.lineWidth = width;
      ctx.setLineDash(dash);
      ctx.globalAlpha = alpha;
      ctx.beginPath();
      let open = false;
      for (const v of points) {
        if (!v) {
          open = false;
          continue;
        }
        const p = project(v);
        if (open) ctx.lineTo(p.x, p.y);
        else ctx.moveTo(p.x, p.y);
        open = true;
      }
      ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.setLineDash([]);
    },
    dot(v, r, fill, stroke = null) {
      const p = project(v);
      ctx.fillStyle = fill;
      ctx.beginPath();
      ctx.arc(p.x, p.y, r, 0, 2 * Math.PI);
      ctx.fill();
      if (stroke) {
        ctx.strokeStyle = stroke;
        ctx.lineWidth = 1.5;
        ctx.stroke();
      }
    },
    text(v, text, color, font = '600 12px system-ui, sans-serif') {
      const p = project(v);
      ctx.fillStyle = color;
      ctx.font = font;
      ctx.fillText(text, p.x, p.y);
    },
    /** Filled polygons (arrays of 3-D points), far to near, back faces (clockwise on screen) skipped. */
    solids(polys) {
      const items = [];
      for (const { pts, fill } of polys) {
        const p = pts.map(project);
        let area = 0;
        for (let i = 0; i < p.length; ++i) area += p[i].x * p[(i + 1) % p.length].y - p[(i + 1) % p.length].x * p[i].y;
        if (area >= 0) continue;
        items.push({ p, fill, depth: p.reduce((s, q) => s + q.depth, 0) / p.length });
      }
      items.sort((x, y) => x.depth - y.depth);
      ctx.strokeStyle = 'rgba(15, 23, 42, 0.9)';
      ctx.lineWidth = 1;
      for (const { p, fill } of items) {
        ctx.fillStyle = fill;
        ctx.beginPath();
        p.forEach((q, i) => (i === 0 ? ctx.moveTo(q.x, q.y) : ctx.lineTo(q.x, q.y)));
        ctx.closePath();
        ctx.fill();
        ctx.stroke();
      }
    },
  };
}
