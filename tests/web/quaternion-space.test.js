// Issue 14, quaternion space: the unit 3-sphere drawn by stereographic
// projection from −1 (web/render/stereographic.js).  In Node: what the
// projection promises — the identity at the centre, q on its own axis at
// tan(θ/4), −q at the inversion −p/|p|² of q's point, slerp's and nlerp's
// points on one circle (a great circle's image), lerp's points on the
// straight segment between its ends — for quatkit's values.  In Chromium:
// the points drawn are the projections of quatkit's slerp, nlerp and lerp
// values computed here (the canvas's pixels at those places), the current t
// is marked on all three and moves with t, hover and the arrow keys show
// the quaternion.  Screenshots: build/screenshots/pictures-qspace-*.png.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { servedPlayground } from './support/served-playground.js';
import { root } from '../../scripts/native.mjs';
import { frame } from './support/page-reading.js';
import { coloursNear, shareDrawn } from './support/canvas-pixels.js';
import { deg } from './support/rotations.js';
import { project, reach } from '../../web/render/stereographic.js';
import { spaceCamera } from '../../web/render/quaternion-space.js';
import { palette } from '../../web/render/palette.js';

const playground = servedPlayground();
let qk;
const shots = path.join(root, 'build', 'screenshots');
before(async () => {
  mkdirSync(shots, { recursive: true });
  qk = await createQuatkit();
});

function random(seed) {
  let s = seed;
  return () => (s = (s * 48271) % 2147483647) / 2147483647 - 0.5;
}
const sub = (a, b) => a.map((v, i) => v - b[i]);
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len = (a) => Math.hypot(...a);
/** The centre of the circle through three points of space. */
function circumcentre(a, b, c) {
  const u = sub(b, a);
  const v = sub(c, a);
  const w = cross(u, v);
  const k = 1 / (2 * dot3(w, w));
  const t = cross(w, u).map((x) => x * dot3(v, v));
  const s = cross(v, w).map((x) => x * dot3(u, u));
  return a.map((x, i) => x + (t[i] + s[i]) * k);
}
/** lerp as the page computes it, from quatkit's add, scale, subtract (towards −q₂ when q₁·q₂ < 0, on the shortest arc). */
const lerp = (a, b, t) => {
  const end = qk.dot(a, b) < 0 ? qk.negate(b) : b;
  return qk.add(a, qk.scale(qk.subtract(end, a), t));
};
const methods = { slerp: (a, b, t) => qk.slerp(a, b, t, 'shortest'), nlerp: (a, b, t) => qk.nlerp(a, b, t, 'shortest'), lerp };
const query = (v) => [v.w, v.x, v.y, v.z].join(',');

test('quaternion space (Node): the identity at the centre, q at tan(θ/4) on its axis, −q at the inversion −p/|p|² of q’s point', () => {
  assert.deepEqual(project(qk.identity()), [0, 0, 0]);
  assert.equal(project(qk.negate(qk.identity())), null, '−1 is the pole, at infinity');
  const r = random(7);
  for (let i = 0; i < 200; ++i) {
    const axis = [r(), r(), r()];
    const angle = (r() + 0.5) * 2 * Math.PI * 0.999;
    const q = qk.fromAxisAngle(axis, angle);
    const p = project(q);
    const n = axis.map((v) => v / len(axis));
    const expected = n.map((v) => v * Math.tan(angle / 4));
    assert.ok(len(sub(p, expected)) < 1e-12 * Math.max(1, len(expected)), `q at tan(θ/4) n: ${p} vs ${expected}`);
    const m = project(qk.negate(q));
    const inversion = p.map((v) => -v / dot3(p, p));
    assert.ok(len(sub(m, inversion)) < 1e-9 * Math.max(1, len(inversion)), '−q at −p/|p|²');
  }
});

test('quaternion space (Node): quatkit’s slerp and nlerp points lie on one circle through q₁, q₂, −q₁; lerp’s on the straight segment between its ends', () => {
  const r = random(11);
  for (let k = 0; k < 30; ++k) {
    const q1 = qk.normalize(qk.fromWXYZ([r() + 0.9, r(), r(), r()])); // w > 0.4: every point in reach of the formula
    const q2 = qk.normalize(qk.fromWXYZ([r() + 0.9, r(), r(), r()]));
    const a = project(q1);
    const b = project(q2);
    const c = project(qk.negate(q1));
    const centre = circumcentre(a, b, c);
    const radius = len(sub(a, centre));
    for (let i = 1; i < 16; ++i) {
      for (const m of ['slerp', 'nlerp']) {
        const p = project(methods[m](q1, q2, i / 16));
        assert.ok(Math.abs(len(sub(p, centre)) - radius) < 1e-7 * Math.max(1, radius), `${m} on the circle (pair ${k}, t = ${i}/16)`);
      }
      const p = project(lerp(q1, q2, i / 16));
      const ab = sub(b, a);
      const s = dot3(sub(p, a), ab) / dot3(ab, ab);
      assert.ok(len(cross(sub(p, a), ab)) < 1e-9 * Math.max(1, len(ab)) && s > 0 && s < 1, `lerp on the chord's image (pair ${k}, t = ${i}/16)`);
    }
  }
});

async function open(query) {
  const opened = await playground.open(query);
  await opened.page.$eval('#qspace', (c) => c.scrollIntoView({ block: 'center' }));
  await frame(opened.page);
  return opened;
}
/** The camera the page draws quaternion space with, and the canvas's box in the page. */
async function spaceView(page) {
  const { width, height, x, y, cam } = await page.$eval('#qspace', (c) => {
    const r = c.getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height), x: r.x, y: r.y, cam: new URLSearchParams(location.search).get('cam') };
  });
  const [yaw, pitch] = cam.split(',').map(Number);
  return { box: { x, y }, cam: spaceCamera({ yaw, pitch }, width, height) };
}
const screen = (cam, q) => {
  const p = project(q);
  if (!p || len(p) > reach) return null;
  const s = cam.project(p);
  return [s.x, s.y];
};

test('quaternion space (Chromium): the points drawn are the projections of quatkit’s slerp, nlerp and lerp values; t is marked on all three and moves with t; hover and ← → show the quaternion', async () => {
  // 150° about x and about y, seen from above: the arc and the chord are apart in the picture.
  const q1 = qk.fromAxisAngle([1, 0, 0], deg(150));
  const q2 = qk.fromAxisAngle([0, 1, 0], deg(150));
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&t=0.3&cam=0.62,1.2`);
  const { cam } = await spaceView(page);
  // The sixteen ticks of each path (t = 4i/64), inner ones (the ends are shared by all three), where
  // no tick or marker drawn later (nlerp's over slerp's, lerp's over both, the t markers) covers them.
  const order = Object.keys(methods);
  const ticks = Object.fromEntries(order.map((m) => [m, Array.from({ length: 15 }, (_, i) => screen(cam, methods[m](q1, q2, (i + 1) / 16))).filter(Boolean)]));
  const markers = order.map((m) => screen(cam, methods[m](q1, q2, 0.3)));
  for (const [k, m] of order.entries()) {
    const free = ticks[m].filter(
      ([x, y]) =>
        order.slice(k + 1).every((n) => ticks[n].every(([u, v]) => Math.hypot(u - x, v - y) > 3)) && // a later tick (r ≤ 3)
        markers.every(([u, v]) => Math.hypot(u - x, v - y) > 9), // a t marker (r = 6)
    );
    assert.ok(free.length >= 6, `${m}: ${free.length} ticks apart from the others`);
    const share = await shareDrawn(page, '#qspace', free, palette.methods[m], { radius: 2 });
    assert.ok(share >= 0.85, `${m}: ${share} of its ticks drawn where quatkit's values project`);
  }
  // nlerp's ticks are not slerp's: the same arc, spaced unevenly.
  const apart = ticks.slerp.map(([x, y], i) => Math.hypot(x - ticks.nlerp[i][0], y - ticks.nlerp[i][1]));
  assert.ok(Math.max(...apart) > 4, `nlerp's ticks differ from slerp's (${Math.max(...apart).toFixed(1)} px)`);
  // The path between ticks: the chord is straight, the arc is not (its midpoint chord misses it).
  const chordMiddle = screen(cam, lerp(q1, q2, 0.53));
  assert.deepEqual(await coloursNear(page, '#qspace', [chordMiddle], palette.methods.lerp, { radius: 2 }), [true]);
  // The current t on all three, and after t changes.
  const marked = async (t) => {
    for (const [m, f] of Object.entries(methods)) {
      const s = screen(cam, f(q1, q2, t));
      assert.deepEqual(await coloursNear(page, '#qspace', [s], palette.methods[m], { radius: 3 }), [true], `${m}(${t}) marked`);
    }
  };
  await marked(0.3);
  await page.fill('#t-number', '0.8');
  await page.press('#t-number', 'Enter');
  await page.$eval('#qspace', (c) => c.scrollIntoView({ block: 'center' }));
  await frame(page);
  await marked(0.8);
  // q₁, q₂ filled, −q₂ hollow: its centre is the background, its ring the text colour.
  const [mx, my] = screen(cam, qk.negate(q2));
  assert.deepEqual(await coloursNear(page, '#qspace', [[mx, my]], palette.background, { radius: 0, tolerance: 8 }), [true], '−q₂ hollow');
  assert.deepEqual(await coloursNear(page, '#qspace', [[mx + 5, my]], palette.text, { radius: 1 }), [true], '−q₂ ringed');
  // Hover: the quaternion under the pointer, as quatkit formats it.
  const { box: b2 } = await spaceView(page);
  for (const m of ['slerp', 'lerp']) {
    const [sx, sy] = screen(cam, methods[m](q1, q2, 0.8));
    await page.mouse.move(b2.x + sx + 1, b2.y + sy - 1);
    await frame(page);
    const tip = await page.textContent('#qspace-tip');
    const value = methods[m](q1, q2, 0.8);
    assert.ok(tip.startsWith(`${m}(t) = ${qk.format(value, 'sheet', 4)}`), tip);
    if (m === 'lerp') assert.ok(tip.includes(`‖q‖ = ${qk.norm(value).toFixed(4)} (not unit)`), tip);
  }
  await page.locator('.qspace-card').screenshot({ path: path.join(shots, 'pictures-qspace-en.png') });
  await page.mouse.move(5, 5);
  await frame(page);
  assert.equal(await page.isHidden('#qspace-tip'), true);
  // The keyboard: ← → step through the marked points.
  await page.focus('#qspace');
  const keys = [];
  for (let i = 0; i < 3; ++i) {
    await page.keyboard.press('ArrowRight');
    keys.push(await page.$eval('#qspace-tip', (el) => el.dataset.key));
  }
  assert.deepEqual(keys, ['identity', 'q1', 'q2']);
  assert.ok((await page.textContent('#qspace-tip')).startsWith(`q₂ = ${qk.format(q2, 'sheet', 4)}`));
  await page.keyboard.press('Escape');
  assert.equal(await page.isHidden('#qspace-tip'), true);
  await frame(page);
  await page.selectOption('#lang', 'fr');
  await page.$eval('#qspace', (c) => c.scrollIntoView({ block: 'center' }));
  await frame(page);
  const [lx, ly] = screen(cam, lerp(q1, q2, 0.8));
  const { box: b3 } = await spaceView(page);
  await page.mouse.move(b3.x + lx, b3.y + ly);
  await frame(page);
  assert.match(await page.textContent('#qspace-tip'), /\(non unitaire\)$/);
  await page.locator('.qspace-card').screenshot({ path: path.join(shots, 'pictures-qspace-fr.png') });
  assert.deepEqual(seen.errors, []);
});
