// Issue 14, "Pictures" in the 3-D view: the vector v and its image q v q⁻¹
// (equal to quatkit's rotate computed here in Node from dist/, and drawn
// where the camera puts it), v dragged by its handle, the ghosts of q₁q₂
// and q₂q₁, the gimbal rings while an Euler field is edited (two aligning
// near lock, the freedom lost said in both languages), the auto-fit and the
// normalized ghost of a stretched q, labels that never collide, Shoemake's
// arcball (the quaternion a drag defines, computed here from its two
// points), wheel zoom and keyboard access.  Screenshots: build/screenshots/pictures-view-*.png.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { servedPlayground } from './support/served-playground.js';
import { root } from '../../scripts/native.mjs';
import { frame, readQ, screenshot } from './support/page-reading.js';
import { coloursNear, shareDrawn, viewCamera } from './support/canvas-pixels.js';
import { multiply, axisAngle, deg, difference } from './support/rotations.js';
import { colours } from '../../web/render/pictures.js';

const playground = servedPlayground();
let qk;
const shots = path.join(root, 'build', 'screenshots');
before(async () => {
  mkdirSync(shots, { recursive: true });
  qk = await createQuatkit();
});

async function open(query = '') {
  const opened = await playground.open(query);
  await opened.page.$eval('#view', (c) => c.scrollIntoView({ block: 'nearest' }));
  await frame(opened.page);
  return opened;
}
const quiet = (seen) => assert.deepEqual(seen.errors, [], 'console errors');
const dataOf = (page, selector, key) => page.$eval(selector, (el, key) => el.dataset[key], key);
const q = (w, x, y, z) => ({ w, x, y, z });
const query = (v) => [v.w, v.x, v.y, v.z].join(',');
const viewShot = async (page, name) => {
  await page.locator('#view').screenshot({ path: path.join(shots, name) });
};
/** Points along the segment a → b (3-D) between fractions from and to, projected. */
const along = (cam, a, b, from = 0.3, to = 0.85, n = 8) =>
  Array.from({ length: n }, (_, i) => {
    const s = from + ((to - from) * i) / (n - 1);
    const p = cam.project([0, 1, 2].map((k) => a[k] + (b[k] - a[k]) * s));
    return [p.x, p.y];
  });
/** The labels drawn on the view: [text, x, y, w, h]; no two may share a pixel. */
async function assertLabelsApart(page, what) {
  const boxes = JSON.parse(await dataOf(page, '#view', 'labels'));
  assert.ok(boxes.length >= 8, `${what}: labels drawn`);
  for (let i = 0; i < boxes.length; ++i) {
    for (let j = i + 1; j < boxes.length; ++j) {
      const [ta, xa, ya, wa, ha] = boxes[i];
      const [tb, xb, yb, wb, hb] = boxes[j];
      // (rounded to whole pixels: one pixel of slack)
      const overlap = Math.abs(xa - xb) < (wa + wb) / 2 - 1 && Math.abs(ya - yb) < (ha + hb) / 2 - 1;
      assert.equal(overlap, false, `${what}: labels "${ta}" and "${tb}" collide`);
    }
  }
}

test('pictures: the image of v is quatkit’s rotate(q, v) of the quaternion shown, drawn where the camera puts it; typing v moves both', async () => {
  const q1 = qk.fromAxisAngle([1, 0, 0], deg(30));
  const q2 = qk.fromAxisAngle([-1, 2, 1], deg(150));
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&t=0.35&show=slerp&cam=0.62,0.38`);
  const check = async (v) => {
    const shown = qk.slerp(q1, q2, 0.35, 'shortest');
    const expected = qk.rotate(shown, v);
    assert.deepEqual(JSON.parse(await dataOf(page, '#vector-image', 'v')), v);
    assert.deepEqual(JSON.parse(await dataOf(page, '#vector-image', 'image')), [expected.x, expected.y, expected.z]);
    assert.match(await page.textContent('#vector-image'), new RegExp(expected.x.toFixed(4).replace('-', '−')));
    const { cam } = await viewCamera(page);
    const image = [expected.x, expected.y, expected.z];
    assert.ok((await shareDrawn(page, '#view', along(cam, [0, 0, 0], image), colours.image)) >= 0.6, 'the image arrow is drawn along 0 → q v q⁻¹');
    assert.ok((await shareDrawn(page, '#view', along(cam, [0, 0, 0], v), colours.vector)) >= 0.6, 'the arrow v is drawn along 0 → v');
  };
  await check([0.9, 0.1, 0.45]);
  await page.fill('#vector-x', '-0.3');
  await page.fill('#vector-y', '0.8');
  await page.fill('#vector-z', '0.2');
  await frame(page);
  await check([-0.3, 0.8, 0.2]);
  await viewShot(page, 'pictures-view-vector.png');
  quiet(seen);
});

test('pictures: the rotation axis n and the angle θ of the quaternion shown: the axis drawn along ±n, θ written as quatkit’s angle', async () => {
  const axis = [1, 1, 0.3];
  const shown = axisAngle(axis, deg(120));
  const { page, seen } = await open(`?q1=${query(shown)}&show=q1&cam=0.62,0.38`);
  const { cam } = await viewCamera(page);
  const n = axis.map((v) => v / Math.hypot(...axis));
  // the dash-dotted axis (dashes cover 10 of every 16 px): most points along it, both sides of the origin
  for (const side of [1, -1]) {
    const end = n.map((v) => side * 1.3 * v);
    assert.ok((await shareDrawn(page, '#view', along(cam, [0, 0, 0], end, 0.55, 0.98, 12), colours.axis, { radius: 3 })) >= 0.5, `the axis towards ${side > 0 ? '+' : '−'}n`);
  }
  const labels = JSON.parse(await dataOf(page, '#view', 'labels'));
  const theta = labels.find((l) => l[0].startsWith('θ = '));
  assert.equal(theta[0], `θ = ${qk.angle(shown, { degrees: true }).toFixed(1)}°`);
  const label = labels.find((l) => l[0] === 'n');
  const at = cam.project(n.map((v) => 1.42 * v));
  assert.ok(Math.hypot(label[1] - at.x, label[2] - at.y) < 30, 'the label n sits at the axis’s end');
  // The same quaternion with the axis toggled off: no axis pixels there.
  await page.uncheck('#show-axis');
  await frame(page);
  assert.ok((await shareDrawn(page, '#view', along(cam, [0, 0, 0], n.map((v) => 1.3 * v), 0.75, 0.98, 8), colours.axis, { radius: 1 })) < 0.3, 'gone when toggled off');
  quiet(seen);
});

test('pictures: dragging the ringed tip of v moves v under the pointer, on the sphere of its length', async () => {
  const { page, seen } = await open('?cam=0.62,0.38');
  const box = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
  const { cam } = await viewCamera(page);
  const v0 = JSON.parse(await dataOf(page, '#vector-image', 'v'));
  const tip = cam.project(v0);
  await page.mouse.move(box.x + tip.x, box.y + tip.y);
  await page.mouse.down();
  await page.mouse.move(box.x + tip.x + 40, box.y + tip.y - 30, { steps: 4 });
  await page.mouse.up();
  await frame(page);
  const v1 = JSON.parse(await dataOf(page, '#vector-image', 'v'));
  const p = cam.project(v1);
  assert.ok(Math.hypot(p.x - tip.x - 40, p.y - tip.y + 30) < 1, `v's tip is under the pointer (${p.x - tip.x}, ${p.y - tip.y})`);
  assert.ok(Math.abs(Math.hypot(...v1) - Math.hypot(...v0)) < 1e-3, 'v keeps its length');
  assert.equal(await dataOf(page, '#view', 'ball').then((b) => b.split(' ').length), 3);
  quiet(seen);
});

test('pictures: the arcball drag sets q₁ to (b a*) q₁ for the drag’s two points a, b on the ball, in one undo step; Shift-drag still orbits', async () => {
  const start = axisAngle([1, 2, 0.5], deg(40));
  const { page, seen } = await open(`?q1=${query(start)}&cam=0.5,0.3`);
  await page.selectOption('#drag-mode', 'q1');
  await frame(page);
  assert.equal(await page.inputValue('#subject'), 'q1', 'the object shown is the q being turned');
  const before = await readQ(page, 'q1');
  const box = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
  const [cx, cy, r] = (await dataOf(page, '#view', 'ball')).split(' ').map(Number);
  const { cam, width, height } = await viewCamera(page);
  assert.deepEqual([cx, cy], [width / 2, height / 2], 'the ball is centred on the origin');
  assert.ok(Math.abs(r - cam.sphereRadius) < 1e-9, 'the ball is the unit sphere drawn in the view');
  // Whole client pixels (pointer coordinates are single floats), given here in the canvas's own pixels.
  const client = (x, y) => [Math.round(box.x + x), Math.round(box.y + y)];
  const [fx, fy] = client(cx + 0.2 * r, cy - 0.3 * r);
  const [tx, ty] = client(cx + 0.7 * r, cy + 0.25 * r);
  const from = [fx - box.x, fy - box.y];
  const to = [tx - box.x, ty - box.y];
  await page.mouse.move(fx, fy);
  await page.mouse.down();
  await page.mouse.move((fx + tx) / 2 + 17, (fy + ty) / 2 - 9, { steps: 3 }); // a detour: only the ends count
  await page.mouse.move(tx, ty, { steps: 3 });
  await page.mouse.up();
  await frame(page);
  // Shoemake's lift, written out here: the disc point (x, −y)/r gets z = √(1 − x² − y²), in the camera's axes.
  const { right, up, back } = cam.basis;
  const lift = ([sx, sy]) => {
    const x = (sx - cx) / r;
    const y = -(sy - cy) / r;
    const z = Math.sqrt(Math.max(0, 1 - x * x - y * y));
    return [0, 1, 2].map((i) => right[i] * x + up[i] * y + back[i] * z);
  };
  const a = lift(from);
  const b = lift(to);
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const drag = q(dot, ...cross); // b a* for pure unit a, b: [a·b, a×b]
  const expected = multiply(drag, before);
  const after = await readQ(page, 'q1');
  assert.ok(difference(after, expected) < 1e-12, `q₁ = (b a*) q₁: ${JSON.stringify(after)} vs ${JSON.stringify(expected)}`);
  // The drag is one undo step.
  await page.click('#undo');
  await frame(page);
  assert.deepEqual(await readQ(page, 'q1'), before);
  // Shift-drag orbits the camera and leaves q₁ alone.
  const camBefore = await page.evaluate(() => new URLSearchParams(location.search).get('cam'));
  await page.keyboard.down('Shift');
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  await page.mouse.move(box.x + cx + 60, box.y + cy + 10, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await page.waitForTimeout(250);
  assert.notEqual(await page.evaluate(() => new URLSearchParams(location.search).get('cam')), camBefore);
  assert.deepEqual(await readQ(page, 'q1'), before);
  await viewShot(page, 'pictures-view-arcball.png');
  quiet(seen);
});

test('pictures: q₁q₂ and q₂q₁ are drawn as two ghosts beside the object, each turned by its own product', async () => {
  const q1 = axisAngle([1, 0, 0], deg(90));
  const q2 = axisAngle([0, 0, 1], deg(90));
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&show=q1&cam=0.62,0.38`);
  await page.focus('#show-compose');
  await page.keyboard.press('Space'); // keyboard access
  await frame(page);
  assert.equal(await page.isChecked('#show-compose'), true);
  const { cam } = await viewCamera(page);
  const sideOf = (s) => cam.basis.right.map((v) => v * s);
  for (const [i, product, side] of [[0, multiply(q1, q2), -1.6], [1, multiply(q2, q1), 1.6]]) {
    // the ghost's body x axis, drawn from its centre: M x for the product, here by the product's own rotation of (0.7, 0, 0)
    const { w, x, y, z } = product;
    const mx = [1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y].map((c) => c * 0.7 * 0.6);
    const o = sideOf(side);
    // the box's edges: the corners of the box (±0.5, ±0.3, ±0.13) turned and scaled by 0.6, one edge along x
    const corner = (sx, sy, sz) => {
      const v = [sx * 0.5, sy * 0.3, sz * 0.13];
      const r = [
        (1 - 2 * y * y - 2 * z * z) * v[0] + (2 * x * y - 2 * w * z) * v[1] + (2 * x * z + 2 * w * y) * v[2],
        (2 * x * y + 2 * w * z) * v[0] + (1 - 2 * x * x - 2 * z * z) * v[1] + (2 * y * z - 2 * w * x) * v[2],
        (2 * x * z - 2 * w * y) * v[0] + (2 * y * z + 2 * w * x) * v[1] + (1 - 2 * x * x - 2 * y * y) * v[2],
      ];
      return r.map((c, k) => o[k] + c * 0.6);
    };
    const edge = along(cam, corner(-1, 1, 1), corner(1, 1, 1), 0.15, 0.85, 6);
    assert.ok((await shareDrawn(page, '#view', edge, colours.compose[i])) >= 0.5, `ghost ${i + 1}: an edge of its box`);
    assert.ok((await shareDrawn(page, '#view', along(cam, o, o.map((c, k) => c + mx[k]), 0.2, 0.7, 5), '#ef4444')) >= 0.6, `ghost ${i + 1}: its x axis`);
  }
  const labels = JSON.parse(await dataOf(page, '#view', 'labels')).map((l) => l[0]);
  assert.ok(labels.includes('q₁q₂') && labels.includes('q₂q₁'));
  await assertLabelsApart(page, 'compose');
  await viewShot(page, 'pictures-view-compose.png');
  quiet(seen);
});

test('pictures: while an Euler field is edited (typed in) the three rings of the sequence are drawn; near lock two align and the page says which freedom is lost, in both languages', async () => {
  const { page, seen } = await open('?show=q1&seq=ZYX&cam=0.62,0.38');
  assert.equal(await page.isHidden('#q1-gimbal-rings'), true);
  await page.click('#q1-euler-1');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('89');
  await frame(page);
  const note = await page.textContent('#q1-gimbal-rings');
  assert.match(note, /rings 1 \(Z\) and 3 \(X\) are 1\.0° from aligned/); // ZYX: the pivots of rings 1 and 3 are 90° − |a₂| apart
  assert.match(note, /one freedom is lost/);
  // The freedom lost: about axis₁ × axis₂ = Z × (Rz(a₁) Y), computed here from the angles the fields hold.
  const a1 = deg(Number((await page.inputValue('#q1-euler-0')).replace('−', '-')));
  const lost = [-Math.cos(a1), -Math.sin(a1), 0];
  assert.ok(note.includes(`(${lost.map((v) => v.toFixed(3).replace('-', '−').replace(/^−(0\.000)$/, '$1')).join(', ')})`), note);
  // Ring 1 turns about world Z: its circle (radius 1.5) lies in the XY plane whatever a₁; ring 3 (radius 1.14) about X″, within 1° of Z.
  const { cam } = await viewCamera(page);
  // (the near half of each ring: the far half is drawn faint)
  const ring = (radius, n = 36) =>
    Array.from({ length: n }, (_, i) => cam.project([radius * Math.cos((2 * Math.PI * i) / n), radius * Math.sin((2 * Math.PI * i) / n), 0]))
      .filter((p) => p.depth > 0.1)
      .map((p) => [p.x, p.y]);
  assert.ok((await shareDrawn(page, '#view', ring(1.5), colours.rings[0], { radius: 2 })) >= 0.7, 'ring 1 in the XY plane');
  assert.ok((await shareDrawn(page, '#view', ring(1.14), colours.rings[2], { radius: 4 })) >= 0.7, 'ring 3 almost in the same plane');
  await assertLabelsApart(page, 'gimbal');
  await viewShot(page, 'pictures-view-gimbal.png');
  await page.selectOption('#lang', 'fr');
  await page.click('#q1-euler-1');
  await frame(page);
  assert.equal(await page.isHidden('#q1-gimbal-rings'), true, 'focusing an Euler field draws nothing new');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('89');
  await frame(page);
  assert.match(await page.textContent('#q1-gimbal-rings'), /les anneaux 1 \(Z\) et 3 \(X\) sont à 1\.0° de s’aligner.*un degré de liberté est perdu/);
  await viewShot(page, 'pictures-view-gimbal-fr.png');
  // Away from lock the note only names the rings; leaving the Euler fields hides them.
  await page.keyboard.press('Control+A');
  await page.keyboard.type('20');
  await frame(page);
  assert.match(await page.textContent('#q1-gimbal-rings'), /^Cardan de ZYX : l’anneau 1 tourne autour de Z/);
  await page.focus('#show-axis');
  await frame(page);
  assert.equal(await page.isHidden('#q1-gimbal-rings'), true);
  quiet(seen);
});

test('pictures: a stretched q is fitted into the view (the ball shrinks by the fit the page states) and its normalized ghost drawn', async () => {
  const stretched = q(0.9, 0.5, 0.6, 0.2);
  const unit = await open('?cam=0.62,0.38&show=q1');
  const r1 = Number((await dataOf(unit.page, '#view', 'ball')).split(' ')[2]);
  const { page, seen } = await open(`?q1=${query(stretched)}&norm=0&show=q1&cam=0.62,0.38`);
  const note = await page.textContent('#stretch-note');
  const norm = Math.hypot(0.9, 0.5, 0.6, 0.2);
  assert.match(note, new RegExp(`‖q‖ = ${norm.toFixed(4)}`));
  const fit = Number(/×([\d.]+)/.exec(note)[1]);
  const r2 = Number((await dataOf(page, '#view', 'ball')).split(' ')[2]);
  assert.ok(fit < 1 && Math.abs(r2 / r1 - fit) < 0.006, `drawn at ×${fit}: ball ${r2} vs ${r1}`);
  // The normalized ghost: the box of q/‖q‖ (its x edge at y = z = +), at the fitted zoom.
  const { cam } = await viewCamera(page, '#view', r2 / r1);
  const n = q(0.9 / norm, 0.5 / norm, 0.6 / norm, 0.2 / norm);
  const turn = (v) => {
    const { w, x, y, z } = n;
    return [
      (1 - 2 * y * y - 2 * z * z) * v[0] + (2 * x * y - 2 * w * z) * v[1] + (2 * x * z + 2 * w * y) * v[2],
      (2 * x * y + 2 * w * z) * v[0] + (1 - 2 * x * x - 2 * z * z) * v[1] + (2 * y * z - 2 * w * x) * v[2],
      (2 * x * z - 2 * w * y) * v[0] + (2 * y * z + 2 * w * x) * v[1] + (1 - 2 * x * x - 2 * y * y) * v[2],
    ];
  };
  const edges = [
    [[-0.5, 0.3, 0.13], [0.5, 0.3, 0.13]], [[-0.5, -0.3, 0.13], [0.5, -0.3, 0.13]],
    [[-0.5, 0.3, -0.13], [0.5, 0.3, -0.13]], [[-0.5, -0.3, -0.13], [0.5, -0.3, -0.13]],
  ].map(([a, b]) => along(cam, turn(a), turn(b), 0.1, 0.9, 6));
  const hits = await Promise.all(edges.map((e) => shareDrawn(page, '#view', e, colours.normalized, { radius: 2 })));
  assert.ok(Math.max(...hits) >= 0.5, `an edge of the normalized ghost is drawn (${hits})`);
  await assertLabelsApart(page, 'stretched');
  await viewShot(page, 'pictures-view-stretched.png');
  quiet(seen);
  quiet(unit.seen);
});

test('pictures: keyboard — the toggles, v’s fields, the drag mode and + / − zoom on the focused view; the wheel zooms too', async () => {
  const { page, seen } = await open('?cam=0.62,0.38');
  const ball = async () => Number((await dataOf(page, '#view', 'ball')).split(' ')[2]);
  const r0 = await ball();
  await page.focus('#view');
  await page.keyboard.press('+');
  await frame(page);
  assert.ok(Math.abs((await ball()) / r0 - 1.15) < 1e-9, '+ zooms in');
  await page.keyboard.press('-');
  await frame(page);
  assert.ok(Math.abs((await ball()) / r0 - 1) < 1e-9, '− zooms back');
  const box = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
  await page.mouse.move(box.x + 20, box.y + box.height - 60);
  await page.mouse.wheel(0, -200);
  await frame(page);
  assert.ok((await ball()) > r0 * 1.2, 'the wheel zooms in');
  // Tab order: the toggles, v's three fields, the drag mode.
  await page.focus('#show-axis');
  await page.keyboard.press('Space');
  await frame(page);
  assert.equal(await page.isChecked('#show-axis'), false);
  const labels = JSON.parse(await dataOf(page, '#view', 'labels')).map((l) => l[0]);
  assert.ok(!labels.includes('n') && !labels.some((l) => l.startsWith('θ')), 'the axis and its angle are gone');
  const order = [];
  await page.focus('#show-axis');
  for (let i = 0; i < 6; ++i) {
    await page.keyboard.press('Tab');
    order.push(await page.evaluate(() => document.activeElement.id));
  }
  assert.deepEqual(order, ['show-vector', 'show-compose', 'vector-x', 'vector-y', 'vector-z', 'drag-mode']);
  await page.keyboard.press('ArrowDown');
  await frame(page);
  assert.equal(await page.inputValue('#drag-mode'), 'q1');
  assert.equal(await page.getAttribute('#drag-q1', 'aria-pressed'), 'true', 'the switch over the view shows the same choice');
  // The switch over the view, by keyboard: Tab from the view reaches it.
  await page.focus('#view');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'drag-orbit');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await page.inputValue('#drag-mode'), 'q2');
  assert.equal(await page.inputValue('#subject'), 'q2');
  assert.deepEqual(await page.$$eval('.drag-switch button', (bs) => bs.map((b) => b.getAttribute('aria-pressed'))), ['false', 'false', 'true']);
  quiet(seen);
});

test('pictures: labels never collide in the default view and in the screenshots of the card, in both languages', async () => {
  for (const lang of ['en', 'fr']) {
    const { page, seen } = await open(`?lang=${lang}`);
    await assertLabelsApart(page, `default ${lang}`);
    await viewShot(page, `pictures-view-default-${lang}.png`);
    await page.locator('#pictures').screenshot({ path: path.join(shots, `pictures-card-${lang}.png`) });
    quiet(seen);
  }
  const { page } = await open('?lang=fr');
  await screenshot(page, 'pictures-page-fr.png');
});

test('pictures: a two-finger pinch zooms the view by the ratio of the fingers’ spans, and does not orbit', async () => {
  const { page, seen } = await open('?cam=0.62,0.38');
  const box = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
  const r0 = Number((await dataOf(page, '#view', 'ball')).split(' ')[2]);
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 2 });
  const fingers = (d) => [{ x: cx - d, y: cy, id: 1 }, { x: cx + d, y: cy, id: 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(40) });
  for (const d of [50, 60, 70]) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(d) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(250);
  const r1 = Number((await dataOf(page, '#view', 'ball')).split(' ')[2]);
  assert.ok(Math.abs(r1 / r0 - 70 / 40) < 1e-9, `zoomed ×${r1 / r0}`);
  assert.equal(await page.evaluate(() => new URLSearchParams(location.search).get('cam')), '0.62,0.38', 'the camera did not orbit');
  quiet(seen);
});
