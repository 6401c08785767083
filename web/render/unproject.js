// From a screen point back into the 3-D view: where the eye's ray through
// pixel (x, y) meets the sphere of radius r about the origin (the near
// side), or, when it misses, the point of that sphere nearest the ray.
// Camera math only (render/camera.js's perspective, inverted).

export function pointOnSphere(cam, x, y, r) {
  const { right, up, back } = cam.basis;
  const a = (x - cam.center[0]) / cam.focal;
  const b = (cam.center[1] - y) / cam.focal;
  const d = [0, 1, 2].map((i) => right[i] * a + up[i] * b - back[i]);
  const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const D = cam.distance;
  const disc = D * D - dd * (D * D - r * r);
  const s = disc >= 0 ? (D - Math.sqrt(disc)) / dd : D / dd;
  const p = [0, 1, 2].map((i) => back[i] * D + d[i] * s);
  if (disc >= 0) return p;
  const n = Math.hypot(...p);
  return p.map((v) => (v * r) / n);
}
