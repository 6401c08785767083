// Issue 9, "explanations that match the picture": what the page says and
// draws is checked against a computation made here, independently of the
// page (the sheet's formulas written out in JavaScript, Math.acos, norms by
// hand), after doing what a user does — clicking, typing, pressing keys.
// Screenshots of the new states go to build/screenshots/ (2x-*.png).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { createQuatkit } from 'quatkit';
import { servedPlayground } from './support/served-playground.js';
import { frame, readQ, screenshot as shot, typeInto } from './support/page-reading.js';
import { sheetMatrix } from './support/rotations.js';
import { root } from '../../scripts/native.mjs';

const shots = path.join(root, 'build', 'screenshots');
const playground = servedPlayground();
let qk;

before(async () => {
  mkdirSync(shots, { recursive: true });
  qk = await createQuatkit();
});

const toDeg = (rad) => (rad * 180) / Math.PI;
const norm4 = (q) => Math.hypot(q.w, q.x, q.y, q.z);
const dot4 = (a, b) => a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
const query = (q) => [q.w, q.x, q.y, q.z].join(',');
const readMatrix = (page, id) =>
  page.$$eval(`#${id} table[data-role="m3"] td`, (tds) => {
    const m = [];
    for (const td of tds) m[Number(td.dataset.index)] = Number(td.dataset.value);
    return m;
  });
const text = (page, selector) => page.$eval(selector, (el) => (el.hidden || el.closest('[hidden]') ? null : el.textContent));

async function open(q = '', size) {
  const opened = await playground.open(q, size);
  return opened;
}

function assertQuiet(seen) {
  assert.deepEqual(seen.errors, [], 'console errors');
  assert.deepEqual(seen.failed, [], 'failed requests');
}

/** The plot's scale as the page drew it: top and step in ° per unit t, the frame in CSS pixels. */
async function plotScale(page) {
  const [top, step, left, boxTop, right, bottom] = (await page.$eval('#plot', (c) => c.dataset.scale)).split(' ').map(Number);
  return { top, step, left, boxTop, right, bottom };
}

/**
 * Whether the plot has a pixel of `rgb` within 3 px of the point for speed
 * `speed` (° per unit t) at time `t`, read from the canvas itself.
 */
async function plotHasColourAt(page, t, speed, rgb) {
  const s = await plotScale(page);
  const x = s.left + (s.right - s.left) * t;
  const y = s.bottom - ((s.bottom - s.boxTop) * speed) / s.top;
  return page.$eval(
    '#plot',
    (canvas, { x, y, rgb }) => {
      const k = canvas.width / canvas.getBoundingClientRect().width;
      const data = canvas.getContext('2d').getImageData(Math.round((x - 3) * k), Math.round((y - 3) * k), Math.round(7 * k), Math.round(7 * k)).data;
      for (let i = 0; i < data.length; i += 4) if (Math.abs(data[i] - rgb[0]) + Math.abs(data[i + 1] - rgb[1]) + Math.abs(data[i + 2] - rgb[2]) < 40) return true;
      return false;
    },
    { x, y, rgb },
  );
}
const slerpColour = [0xf5, 0x9e, 0x0b];

test('plot, the long way: as given with q₁·q₂ < 0, slerp turns 2·acos(q₁·q₂) per unit t, and the axis is scaled to show it there', async () => {
  const q1 = qk.identity();
  const q2 = { w: -0.5, x: 0, y: 0, z: Math.sqrt(0.75) }; // q₁·q₂ = −½: θ = 120°, the long way is 240°
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&t=0.1`);
  // The user turns the shortest path off (a click on its checkbox).
  await page.click('#shortest');
  await frame(page);
  const longWay = toDeg(2 * Math.acos(dot4(q1, q2) / (norm4(q1) * norm4(q2))));
  assert.ok(Math.abs(longWay - 240) < 1e-9);
  const s = await plotScale(page);
  assert.ok(s.top >= longWay, `the slerp line is inside the frame (top ${s.top}° < ${longWay}°)`);
  assert.ok(longWay >= s.top / 4, `the slerp line is not squashed to the floor (top ${s.top}°)`);
  assert.ok(Number.isInteger(Math.round(s.top / s.step)) && Math.abs(s.top / s.step - Math.round(s.top / s.step)) < 1e-9, 'the top is a grid line');
  assert.ok(s.top / s.step <= 8, 'a readable number of grid lines');
  assert.ok(await plotHasColourAt(page, 0.7, longWay, slerpColour), 'slerp is drawn at 240° per unit t');
  assert.ok(!(await plotHasColourAt(page, 0.7, longWay / 2, slerpColour)), 'and not at the short way\'s 120°');
  // The scale is stated, with its unit.
  const label = await page.getAttribute('#plot', 'aria-label');
  assert.match(label, new RegExp(`0 to ${s.top}° per unit t`));
  await shot(page, '20-long-way-plot.png');
  // Shortest path back on (keyboard: focus the checkbox, Space): the short way, 120°.
  await page.focus('#shortest');
  await page.keyboard.press('Space');
  await frame(page);
  const shortWay = toDeg(2 * Math.acos(Math.abs(dot4(q1, q2))));
  const s2 = await plotScale(page);
  assert.ok(s2.top >= shortWay && shortWay >= s2.top / 4, `short way inside the frame (top ${s2.top}°)`);
  assert.ok(await plotHasColourAt(page, 0.7, shortWay, slerpColour), 'slerp drawn at 120° per unit t');
  assertQuiet(seen);
  await page.close();
});

test('plot, q₂ = −q₁ as given: slerp turns a full 360° per unit t, and the line is drawn there, not near 0', async () => {
  const q1 = qk.fromAxisAngle([0, 0, 1], 0.5);
  const q2 = { w: -q1.w, x: -q1.x, y: -q1.y, z: -q1.z };
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&short=0&t=0.1`);
  // cos θ = q₁·q₂ = −1: θ = 180°, 2θ = 360° (the angle between the rotations is 0).
  const fullTurn = toDeg(2 * Math.acos(Math.max(-1, dot4(q1, q2))));
  assert.ok(Math.abs(fullTurn - 360) < 1e-4); // acos near −1 loses half the digits
  const s = await plotScale(page);
  assert.ok(s.top >= fullTurn && fullTurn >= s.top / 4, `top ${s.top}°`);
  assert.ok(await plotHasColourAt(page, 0.3, fullTurn, slerpColour), 'slerp drawn at 360° per unit t');
  assert.ok(!(await plotHasColourAt(page, 0.3, 0, slerpColour)), 'and not at 0');
  assertQuiet(seen);
  await page.close();
});

test('plot, near q₂ = −q₁ as given: nlerp\'s spike is clipped at 3.5× slerp\'s speed with its peak stated, slerp stays in sight', async () => {
  const q1 = qk.identity();
  const q2 = { w: -Math.cos(0.03), x: 0, y: 0, z: Math.sin(0.03) };
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&short=0&t=0.05`);
  const slerpSpeed = toDeg(2 * Math.acos(dot4(q1, q2)));
  // nlerp by hand at t = i/64, and the angle turned per step (2·acos|q(i)·q(i+1)|), per unit t.
  const at = (t) => {
    const q = { w: (1 - t) * q1.w + t * q2.w, x: (1 - t) * q1.x + t * q2.x, y: (1 - t) * q1.y + t * q2.y, z: (1 - t) * q1.z + t * q2.z };
    const n = norm4(q);
    return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
  };
  let peak = 0;
  for (let i = 0; i < 64; ++i) peak = Math.max(peak, toDeg(2 * Math.acos(Math.min(1, Math.abs(dot4(at(i / 64), at((i + 1) / 64)))))) * 64);
  assert.ok(peak > 4 * slerpSpeed, `a spike: ${peak}° against slerp's ${slerpSpeed}°`);
  const s = await plotScale(page);
  assert.ok(s.top >= slerpSpeed && s.top <= 5 * slerpSpeed, `top ${s.top}°: slerp (${slerpSpeed}°) not flattened by the spike`);
  assert.ok(await plotHasColourAt(page, 0.3, slerpSpeed, slerpColour), 'slerp drawn at its speed');
  const peaks = Object.fromEntries((await page.$eval('#plot', (c) => c.dataset.peaks)).split(' ').filter(Boolean).map((p) => p.split(':')));
  assert.ok(Math.abs(Number(peaks.nlerp) - peak) <= 1e-6 * peak, `the clipped nlerp peak ${peaks.nlerp}° vs ${peak}°`);
  assertQuiet(seen);
  await page.close();
});

test('note 8: a float32-rounded unit quaternion is unit within the stated tolerance, not "not a rotation"', async () => {
  const { page, seen } = await open('?show=q1');
  await page.click('#keep-normalized'); // off: the page keeps exactly what is typed
  await typeInto(page, '#q1-text', '[0.70710677, (0, 0, 0.70710677)]');
  const q = { w: 0.70710677, x: 0, y: 0, z: 0.70710677 };
  const offBy = Math.abs(norm4(q) - 1);
  assert.ok(offBy > 1e-9 && offBy <= 1e-6, `‖q‖ − 1 = ${offBy}: above double rounding, within float32's`);
  assert.deepEqual(JSON.parse(await page.$eval('#q1-readout', (el) => el.dataset.q)), [q.w, q.x, q.y, q.z], 'kept as typed');
  assert.equal(await page.$eval('#q1-readout', (el) => el.dataset.unit), 'true');
  assert.equal(await text(page, '#q1-readout [data-role="unit"]'), 'unit');
  assert.equal(await text(page, '#q1-readout [data-role="stretch"]'), null, 'no stretch explanation');
  assert.match(await text(page, '#q1-readout [data-role="unit-rule"]'), /\|‖q‖ − 1\| ≤ 10⁻⁶/, 'the tolerance is stated');
  // Just outside the tolerance it is not unit, and says why.
  await typeInto(page, '#q1-text', '[0.7072, (0, 0, 0.7072)]');
  assert.ok(Math.abs(Math.hypot(0.7072, 0.7072) - 1) > 1e-6);
  assert.equal(await page.$eval('#q1-readout', (el) => el.dataset.unit), 'false');
  assert.match(await text(page, '#q1-readout [data-role="stretch"]'), /note 8/);
  assertQuiet(seen);
  await page.close();
});

test('note 8: [1e-7, (0, 0, 1)] is a half-turn, M_q = diag(−1, −1, 1), and the page never calls q/‖q‖ the identity', async () => {
  const { page, seen } = await open('?show=q1');
  await page.click('#keep-normalized');
  for (const typed of ['[1e-7, (0, 0, 1)]', '[1e-7, (0, 0, 1.5)]']) {
    await typeInto(page, '#q1-text', typed);
    const q = qk.parse(typed);
    const expected = sheetMatrix(q);
    const shown = await readMatrix(page, 'q1-readout');
    shown.forEach((v, i) => assert.ok(Math.abs(v - expected[i]) <= 1e-12, `${typed}: M[${i}] = ${v}, the sheet gives ${expected[i]}`));
    const stretch = await text(page, '#q1-readout [data-role="stretch"]');
    assert.ok(stretch === null || !/identity/.test(stretch), `${typed}: ${stretch}`);
    if (Math.abs(norm4(q) - 1) > 1e-6) assert.match(stretch ?? '', /distort/, `${typed}: the general note-8 text`);
    else assert.equal(stretch, null, `${typed}: unit, no note`);
  }
  // diag(−1, −1, 1) for the first: a half-turn about z.
  await typeInto(page, '#q1-text', '[1e-7, (0, 0, 1)]');
  const m = await readMatrix(page, 'q1-readout');
  [-1, 0, 0, 0, -1, 0, 0, 0, 1].forEach((v, i) => assert.ok(Math.abs(m[i] - v) < 1e-6, `M[${i}] = ${m[i]}`));
  // The identity text only where q/‖q‖ really is the identity.
  await typeInto(page, '#q1-text', '[2, (0, 0, 0)]');
  assert.deepEqual(await readMatrix(page, 'q1-readout'), sheetMatrix({ w: 2, x: 0, y: 0, z: 0 }));
  assert.match(await text(page, '#q1-readout [data-role="stretch"]'), /identity/);
  assertQuiet(seen);
  await page.close();
});

/** Pixels of the view in the object's reds (its +x face and x axis; nothing else drawn is red). */
const redPixels = (page) =>
  page.$eval('#view', (c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 170 && d[i + 1] < 90 && d[i + 2] < 90) ++n;
    return n;
  });

test('lerp through zero: q₂ = −q₁ as given at t = ½ says the rotation is undefined there and draws no object', async () => {
  const q1 = qk.fromAxisAngle([1, 2, 3], 1.1);
  const q2 = { w: -q1.w, x: -q1.x, y: -q1.y, z: -q1.z };
  const { page, seen } = await open(`?q1=${query(q1)}&q2=${query(q2)}&short=0&show=lerp&t=0.4`);
  // lerp(0.4) = q₁ + 0.4(q₂ − q₁) = 0.2 q₁: an object is drawn (shrunk by M_q, but there).
  assert.equal(await text(page, '#current [data-role="stretch"]') !== null, true, 'lerp at 0.4 is explained as not unit');
  assert.match(await text(page, '#current [data-role="stretch-text"]'), /drops to 0\.200000/);
  assert.ok((await redPixels(page)) > 20, 'the object is drawn at t = 0.4');
  // The user types t = 0.5.
  await typeInto(page, '#t-number', '0.5');
  const atHalf = { w: q1.w + 0.5 * (q2.w - q1.w), x: q1.x + 0.5 * (q2.x - q1.x), y: q1.y + 0.5 * (q2.y - q1.y), z: q1.z + 0.5 * (q2.z - q1.z) };
  assert.equal(norm4(atHalf), 0, 'lerp(½) is the zero quaternion');
  const note = await page.$eval('#current p.note', (el) => (el.hidden ? null : el.textContent));
  assert.match(note ?? '', /zero quaternion/);
  assert.match(note, /no rotation/);
  assert.equal(await page.$eval('#current-readout', (el) => el.hidden), true, 'no matrix is shown for it');
  assert.equal(await redPixels(page), 0, 'and no object is drawn');
  await shot(page, '21-lerp-through-zero.png');
  assertQuiet(seen);
  await page.close();
});

test('lerp: "drops" below 1 and "grows" above 1 follow the actual norm', async () => {
  const { page, seen } = await open('?show=lerp&t=0.5');
  const shrinkText = await text(page, '#current [data-role="stretch-text"]');
  const q1 = JSON.parse(await page.$eval('#q1-readout', (el) => el.dataset.q));
  const q2 = JSON.parse(await page.$eval('#q2-readout', (el) => el.dataset.q));
  const d = q1.reduce((s, v, i) => s + v * q2[i], 0);
  const b = d < 0 ? q2.map((v) => -v) : q2; // the shortest path is on by default
  const n = Math.hypot(...q1.map((v, i) => (v + b[i]) / 2));
  assert.ok(n < 1);
  assert.match(shrinkText, new RegExp(`drops to ${n.toFixed(6)}`));
  assert.match(shrinkText, /below 1/);
  assert.match(shrinkText, /shrinks/);
  // Non-unit ends (keep-normalized off): lerp's norm goes above 1.
  await page.click('#keep-normalized');
  await typeInto(page, '#q1-text', '[1, (0, 0, 0)]');
  await typeInto(page, '#q2-text', '[0, (0, 0, 3)]');
  const grown = Math.hypot(0.5, 1.5);
  const growText = await text(page, '#current [data-role="stretch-text"]');
  assert.match(growText, new RegExp(`grows to ${grown.toFixed(6)}`));
  assert.match(growText, /above 1/);
  assert.doesNotMatch(growText, /shrink|drops/);
  assertQuiet(seen);
  await page.close();
});

test('q₁q₂ ≠ q₂q₁ is shown as information, not as an error', async () => {
  const { page, seen } = await open();
  const q1 = await readQ(page, 'q1');
  const q2 = await readQ(page, 'q2');
  // Hamilton products by hand: different rotations for the default pair.
  const mul = (a, b) => ({
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  });
  assert.ok(Math.abs(Math.abs(dot4(mul(q1, q2), mul(q2, q1))) - 1) > 1e-6, 'the products differ as rotations');
  const badge = await page.$eval('#algebra [data-role="commute"]', (el) => ({
    text: el.textContent,
    classes: [...el.classList],
    color: getComputedStyle(el).color,
    info: getComputedStyle(document.documentElement).getPropertyValue('--info').trim(),
    bad: getComputedStyle(document.documentElement).getPropertyValue('--bad').trim(),
  }));
  assert.equal(badge.text, 'different rotations');
  assert.ok(!badge.classes.includes('bad'), 'not styled as an error');
  assert.ok(badge.classes.includes('info'));
  const rgb = (hex) => `rgb(${[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(', ')})`;
  assert.equal(badge.color, rgb(badge.info));
  assert.notEqual(badge.color, rgb(badge.bad));
  assertQuiet(seen);
  await page.close();
});

test('the sheet\'s θ (section 7, cos θ = q₁·q₂) beside 2θ and the angle between the rotations, with the reason they differ', async () => {
  const { page, seen } = await open();
  const read = (role) => page.$eval(`#algebra [data-role="${role}"]`, (el) => Number(el.dataset.value));
  for (const q2text of [null, '[-0.5, (0, 0.6, 0.6244998)]']) {
    if (q2text) await typeInto(page, '#q2-text', q2text);
    await frame(page);
    const q1 = JSON.parse(await page.$eval('#q1-readout', (el) => el.dataset.q));
    const q2 = JSON.parse(await page.$eval('#q2-readout', (el) => el.dataset.q));
    const cos = q1.reduce((s, v, i) => s + v * q2[i], 0) / (Math.hypot(...q1) * Math.hypot(...q2));
    const theta = Math.acos(Math.max(-1, Math.min(1, cos)));
    const between = 2 * Math.acos(Math.min(1, Math.abs(cos)));
    assert.ok(Math.abs((await read('theta')) - theta) < 1e-9, `θ ${await read('theta')} vs ${theta}`);
    assert.ok(Math.abs((await read('two-theta')) - 2 * theta) < 2e-9, '2θ');
    assert.ok(Math.abs((await read('angle')) - between) < 2e-9, 'angle between the rotations');
    const why = await text(page, '#algebra [data-role="theta-why"]');
    assert.match(why, new RegExp(`θ = ${toDeg(theta).toFixed(1)}°`));
    assert.match(why, new RegExp(`2θ = ${toDeg(2 * theta).toFixed(1)}°`));
    if (cos < 0) {
      assert.match(why, /long way/);
      assert.match(why, new RegExp(`360° − 2θ = ${toDeg(between).toFixed(1)}°`));
    } else {
      assert.match(why, new RegExp(`angle between the rotations, ${toDeg(between).toFixed(1)}°`));
    }
  }
  assertQuiet(seen);
  await page.close();
});
