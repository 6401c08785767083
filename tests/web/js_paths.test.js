// The JS paths whose formulas call Math.sin, Math.cos or Math.atan2
// (fromAxisAngle, slerp; nlerp, which shares slerp's ends) equal the wasm
// core in Chromium too, whose Math is not Node's: the wasm's sin, cos and
// atan2 are the engine's own (wasm/src/js_math.c), so the bits must agree in
// every engine.  tests/wasm/js_path_identity.test.js proves it in Node on
// 10⁶ inputs each with its full edge-case mix; here the same comparison, bit
// for bit and error for error, on 3·10⁵ seeded inputs each in a page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';
import { launchChromium, serveStatic, watchPage } from '../browser/chromium.js';
import { ensureDist } from '../../scripts/web.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
let browser, server;
before(async () => {
  await ensureDist();
  browser = await launchChromium();
  server = await serveStatic(root, { files: { '/js-paths.html': '<!doctype html><meta charset="utf-8"><title>JS paths</title><link rel="icon" href="data:,">' } });
});
after(async () => {
  await browser?.close();
  await server?.close();
});

/** In the page: n seeded cases per function, through the API and the raw export; the counts of differing results. */
async function compareInPage(n) {
  const { createQuatkit } = await import('/dist/index.js');
  const qk = await createQuatkit();
  const core = qk[Symbol.for('quatkit.core')];
  let seed = 0x9e3779b9;
  const rnd = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const pick = (list) => list[Math.floor(rnd() * list.length)];
  const edges = [0, -0, 1, -1, 5e-324, 2 ** -1022, 1e-160, 1e154, 1.7976931348623157e308, NaN, Infinity, -Infinity];
  const value = (scale) => (rnd() < 0.9 ? scale * (2 * rnd() - 1) : pick(edges));
  const quat = () => {
    const scale = pick([1, 1, 1, 1e-150, 1e150]);
    return { w: value(scale), x: value(scale), y: value(scale), z: value(scale) };
  };
  const partner = (a) => {
    const r = rnd(), s = r < 0.5 ? 1 : -1, e = 2 ** -Math.floor(1 + 50 * rnd());
    return r < 0.3 ? quat() : { w: s * a.w + e * rnd(), x: s * a.x, y: s * a.y + e * rnd(), z: s * a.z };
  };
  const angle = () => (rnd() < 0.8 ? 8 * Math.PI * (rnd() - 0.5) : rnd() < 0.5 ? 2 ** (21 + 1000 * rnd()) : pick(edges));
  const t = () => (rnd() < 0.8 ? rnd() : pick([0, 1, -1, 2, 0.5, 1e300, NaN]));
  const arcs = ['shortest', 'longest', 'as_given'];
  const out = core.out();
  const f64 = new Float64Array(8), bits = new BigUint64Array(f64.buffer);
  /** 1 when the API's result (or error) differs from the export's, bit for bit. */
  const differs = (api, call, inputs) => {
    let r;
    try {
      r = api();
    } catch (error) {
      const argumentError = error instanceof TypeError || error instanceof RangeError;
      if (call() === 0) return 1;
      return argumentError === !inputs.every(Number.isFinite) ? 0 : 1;
    }
    if (call() !== 0) return 1;
    f64.set([r.w, r.x, r.y, r.z, out[0], out[1], out[2], out[3]]);
    return bits[0] === bits[4] && bits[1] === bits[5] && bits[2] === bits[6] && bits[3] === bits[7] ? 0 : 1;
  };
  const fromAxisAngle = core.raw('from_axis_angle'), slerp = core.raw('slerp'), nlerp = core.raw('nlerp');
  const counts = { fromAxisAngle: 0, slerp: 0, nlerp: 0 };
  for (let i = 0; i < n; ++i) {
    const v = { x: value(1), y: value(1), z: value(1) }, a = angle();
    counts.fromAxisAngle += differs(() => qk.fromAxisAngle(v, a), () => fromAxisAngle(v.x, v.y, v.z, a), [v.x, v.y, v.z, a]);
    const p = quat(), q = partner(p), s = t(), k = Math.floor(3 * rnd());
    const inputs = [p.w, p.x, p.y, p.z, q.w, q.x, q.y, q.z, s];
    counts.slerp += differs(() => qk.slerp(p, q, s, arcs[k]), () => slerp(...inputs, k), inputs);
    counts.nlerp += differs(() => qk.nlerp(p, q, s, arcs[k]), () => nlerp(...inputs, k), inputs);
  }
  return { ...counts, userAgent: navigator.userAgent };
}

test('fromAxisAngle, slerp, nlerp: the JS paths equal the wasm core in Chromium, bit for bit (3·10⁵ seeded inputs each)', async () => {
  const page = await browser.newPage();
  const seen = watchPage(page);
  await page.goto(`${server.url}/js-paths.html`);
  const r = await page.evaluate(compareInPage, 300_000);
  assert.deepEqual(seen.errors, []);
  assert.deepEqual({ fromAxisAngle: r.fromAxisAngle, slerp: r.slerp, nlerp: r.nlerp }, { fromAxisAngle: 0, slerp: 0, nlerp: 0 }, `results that differ in ${r.userAgent}`);
});
