// Reading a canvas's own pixels at points given in CSS pixels (the browser
// suites check that what is drawn is where the state puts it).
import { makeCamera } from '../../../web/render/camera.js';

/** '#rrggbb' → [r, g, b] */
export const rgbOf = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));

/**
 * For each point [x, y] (CSS pixels in the canvas), whether a pixel within
 * `radius` of it has colour `hex` (each channel within `tolerance`).
 */
export function coloursNear(page, selector, points, hex, { radius = 2, tolerance = 40 } = {}) {
  const rgb = rgbOf(hex);
  return page.$eval(
    selector,
    (canvas, { points, rgb, radius, tolerance }) => {
      const dpr = canvas.width / canvas.getBoundingClientRect().width;
      const ctx = canvas.getContext('2d');
      return points.map(([x, y]) => {
        const r = Math.ceil(radius * dpr);
        const x0 = Math.round(x * dpr) - r;
        const y0 = Math.round(y * dpr) - r;
        const data = ctx.getImageData(x0, y0, 2 * r + 1, 2 * r + 1).data;
        for (let i = 0; i < data.length; i += 4) {
          if (Math.abs(data[i] - rgb[0]) <= tolerance && Math.abs(data[i + 1] - rgb[1]) <= tolerance && Math.abs(data[i + 2] - rgb[2]) <= tolerance) return true;
        }
        return false;
      });
    },
    { points, rgb, radius, tolerance },
  );
}

/** The share of `points` near which `hex` is drawn. */
export async function shareDrawn(page, selector, points, hex, options) {
  const hits = await coloursNear(page, selector, points, hex, options);
  return hits.filter(Boolean).length / hits.length;
}

/** The canvas's CSS size and the camera the page draws it with (yaw, pitch from the URL's cam; zoom as given). */
export async function viewCamera(page, selector = '#view', zoom = 1) {
  const { width, height, cam } = await page.$eval(selector, (c) => {
    const r = c.getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height), cam: new URLSearchParams(location.search).get('cam') };
  });
  const [yaw, pitch] = cam.split(',').map(Number);
  return { width, height, yaw, pitch, cam: makeCamera({ yaw, pitch, zoom }, width, height) };
}
