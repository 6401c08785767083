// The view's own drawing math: an orbit camera around the origin (z up) and
// a perspective projection of 3-D points to canvas pixels.  (The rotations
// of the object come from quatkit's M_q; this only places the camera.)

export const defaultCamera = { yaw: 0.62, pitch: 0.38 };
const distance = 6;

export function makeCamera({ yaw, pitch, zoom = 1 }, width, height) {
  const cy = Math.cos(yaw);
  const sy = Math.sin(yaw);
  const cp = Math.cos(pitch);
  const sp = Math.sin(pitch);
  const back = [cp * cy, cp * sy, sp]; // towards the eye
  const right = [-sy, cy, 0];
  const up = [-sp * cy, -sp * sy, cp];
  const focal = (Math.min(width, height) * 0.52 * distance * zoom) / 1.5; // zoom: the wheel, a pinch, an auto-fit
  const cx = width / 2;
  const cyPix = height / 2;
  const dot = (a, p) => a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
  return {
    focal,
    distance,
    /** The camera's unit axes in world coordinates: right, up, and back (towards the eye). */
    basis: { right, up, back },
    center: [cx, cyPix],
    /** [x, y, z] → { x, y (pixels), depth (larger = nearer), scale (pixels per unit) } */
    project(p) {
      const depth = dot(back, p);
      const scale = focal / (distance - depth);
      return { x: cx + dot(right, p) * scale, y: cyPix - dot(up, p) * scale, depth, scale };
    },
    /** Radius in pixels of the unit sphere's outline. */
    sphereRadius: focal / Math.sqrt(distance * distance - 1),
  };
}

/** M v for a column-major 3×3 matrix (M_q from quatkit applied to a model point). */
export function transform(m, v) {
  return [
    m[0] * v[0] + m[3] * v[1] + m[6] * v[2],
    m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
    m[2] * v[0] + m[5] * v[1] + m[8] * v[2],
  ];
}
