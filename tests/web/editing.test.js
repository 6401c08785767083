// The editing model of the playground (issue 9), in real Chromium, driven
// as a person drives it: keys typed, Tab and clicks to move between
// fields, the mouse on the sliders.  Each editor group keeps the user's
// own entry while it is in use; an edit that changes nothing changes
// nothing.  Every resulting q is checked against quaternions computed
// here from their definitions (support/rotations.js), not by quatkit.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { servedPlayground } from './support/served-playground.js';
import { frame, rawQ, readQ, value, shownNumber, hidden, search, screenshot as shot, assertQuiet as quiet } from './support/page-reading.js';
import { deg, euler, axisAngle, difference, rotationAngle } from './support/rotations.js';
import { createRng } from '../wasm/support/rng.js';

let qk;
const playground = servedPlayground();
before(async () => {
  qk = await createQuatkit();
});

const closeQ = (a, b, tol, what) => assert.ok(difference(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)} (sign included)`);

/** Clicks a field, selects what it holds and types `text` key by key. */
async function typeInto(page, selector, text) {
  await page.click(selector);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
}
/** Types values into fields one after the other, moving on with Tab, then leaves with Tab. */
async function typeByTab(page, first, texts) {
  await page.click(first);
  for (let i = 0; i < texts.length; ++i) {
    if (i > 0) await page.keyboard.press('Tab');
    await page.keyboard.press('Control+A');
    await page.keyboard.type(texts[i]);
  }
  await page.keyboard.press('Tab');
  await frame(page);
}
const eulerFields = (k) => [0, 1, 2].map((i) => `#${k}-euler-${i}`);
const typeEuler = (page, k, angles) => typeByTab(page, `#${k}-euler-0`, angles.map(String));

test('Euler angles typed one field at a time give the rotation typed (ZYX 30, 100, 45), and stay as typed', async () => {
  const { page, seen } = await playground.open('?seq=ZYX');
  await typeEuler(page, 'q1', [30, 100, 45]);
  const typed = euler([deg(30), deg(100), deg(45)], 'ZYX');
  closeQ(await readQ(page), typed, 1e-12, 'ZYX 30, 100, 45');
  // Left as typed (not rewritten as the canonical −150, 80, −135).
  assert.deepEqual(await Promise.all(eulerFields('q1').map((s) => value(page, s))), ['30', '100', '45']);
  // Editing one field again edits the triple typed.
  await typeInto(page, '#q1-euler-1', '60');
  await page.keyboard.press('Tab');
  await frame(page);
  closeQ(await readQ(page), euler([deg(30), deg(60), deg(45)], 'ZYX'), 1e-12, 'ZYX 30, 60, 45');
  await shot(page, '10-euler-typed.png');
  quiet(seen);
  await page.close();
});

test('proper-Euler sequences and gimbal lock, typed field by field, give the rotation typed', async () => {
  const { page, seen } = await playground.open();
  const cases = [
    ['ZXZ', [30, 100, 45]],
    ['zyz', [-120, 150, 60]],
    ['XYX', [170, 5, -170]],
    ['ZYX', [10, 90, 20]], // gimbal lock: only a1 − a3 is defined, the triple typed still gives its rotation
    ['ZYX', [10, 89.9999, 20]],
    ['ZXZ', [40, 0, 25]],
    ['ZXZ', [40, 180, 25]],
  ];
  for (const [seq, angles] of cases) {
    await page.selectOption('#euler-seq', seq);
    await typeEuler(page, 'q2', angles);
    closeQ(await readQ(page, 'q2'), euler(angles.map(deg), seq), 1e-12, `${seq} ${angles}`);
  }
  assert.equal(await hidden(page, '#editor-q2 [data-slot="gimbal"]'), false, 'ZXZ (40, 180, 25) is gimbal-locked: the note says so');
  quiet(seen);
  await page.close();
});

test('every Euler convention: random triples typed field by field give the rotation they define', async () => {
  const { page, seen } = await playground.open();
  const rng = createRng(9024);
  for (const seq of qk.eulerConventions) {
    await page.selectOption('#euler-seq', seq);
    for (let k = 0; k < 2; ++k) {
      const angles = [0, 1, 2].map(() => Number((rng.float() * 360 - 180).toFixed(3)));
      await typeEuler(page, 'q1', angles);
      closeQ(await readQ(page), euler(angles.map(deg), seq), 1e-12, `${seq} ${angles}`);
    }
  }
  quiet(seen);
  await page.close();
});

test('from the identity, an axis typed while the angle is 0 stays the editor\'s own; a zero axis is an error only when committed with a non-zero angle', async () => {
  const { page, seen } = await playground.open('?q1=1,0,0,0');
  const error = '#editor-q1 [data-slot="axis-error"]';
  assert.equal(await value(page, '#q1-angle'), '0');
  // x = 0 first: the axis is (0, 0, 0) for a moment, and nothing complains.
  await typeInto(page, '#q1-axis-x', '0');
  await frame(page);
  assert.equal(await hidden(page, error), true, 'no message mid-entry');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('0');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('1');
  await typeInto(page, '#q1-angle', '90'); // a click on the angle field
  await page.keyboard.press('Tab');
  await frame(page);
  assert.deepEqual(await Promise.all(['x', 'y', 'z'].map((c) => value(page, `#q1-axis-${c}`))), ['0', '0', '1'], 'the axis did not snap back to (1, 0, 0)');
  closeQ(await readQ(page), axisAngle([0, 0, 1], deg(90)), 1e-15, '90° about z');
  assert.equal(await hidden(page, error), true);
  // A zero axis committed with a non-zero angle: said, and nothing changes.
  const before = await rawQ(page);
  const url = await search(page);
  await typeInto(page, '#q1-axis-z', '0');
  await frame(page);
  assert.equal(await hidden(page, error), true, 'not while the axis is being typed');
  await page.click('#q1-text'); // leave the group: the edit is committed
  await frame(page);
  assert.equal(await hidden(page, error), false, 'committed: the message is shown');
  assert.match(await page.textContent(error), /axis must not be zero/);
  assert.equal(await rawQ(page), before, 'q unchanged');
  assert.equal(await search(page), url, 'URL unchanged');
  await shot(page, '11-zero-axis-committed.png');
  quiet(seen);
  await page.close();
});

test('re-typing the displayed angle changes nothing: not q, its sign, q₁·q₂, the paths drawn, nor the URL', async () => {
  // w < 0: the 0–180° form would describe −q.
  const { page, seen } = await playground.open('?q1=-0.5,0.5,0.5,0.5');
  const q = await readQ(page);
  const angle = await value(page, '#q1-angle');
  const shownAxis = await Promise.all(['x', 'y', 'z'].map(async (c) => Number((await value(page, `#q1-axis-${c}`)).replace('−', '-'))));
  closeQ(axisAngle(shownAxis, deg(Number(angle))), q, 1e-4, 'the axis and angle shown describe q itself');
  assert.ok(Number(angle) > 180, `the angle shown for w < 0 is over 180° (${angle})`);
  const drawn = () => page.evaluate(() => [document.getElementById('view').toDataURL(), document.getElementById('plot').toDataURL()]);
  const before = { q: await rawQ(page), dot: await page.$eval('#algebra [data-role="dot"]', (e) => e.dataset.value), url: await search(page), drawn: await drawn() };
  await typeInto(page, '#q1-angle', angle);
  await page.keyboard.press('Tab');
  await frame(page);
  const after = { q: await rawQ(page), dot: await page.$eval('#algebra [data-role="dot"]', (e) => e.dataset.value), url: await search(page), drawn: await drawn() };
  assert.deepEqual(after, before);
  quiet(seen);
  await page.close();
});

test('for random q and every editor group, typing the displayed values back one field at a time leaves q unchanged, sign included', async () => {
  const rng = createRng(909);
  const groups = {
    components: (k) => ['w', 'x', 'y', 'z'].map((c) => `#${k}-${c}`),
    axis: (k) => [...['x', 'y', 'z'].map((c) => `#${k}-axis-${c}`), `#${k}-angle`],
    euler: eulerFields,
    text: (k) => [`#${k}-text`],
  };
  for (const norm of ['1', '0']) {
    for (let n = 0; n < 3; ++n) {
      let q = qk.randomRotation(() => rng.float());
      if (rng.float() < 0.5) q = qk.negate(q); // both signs
      if (norm === '0') q = qk.scale(q, 0.5 + rng.float());
      const seq = rng.pick(qk.eulerConventions);
      const { page, seen } = await playground.open(`?norm=${norm}&seq=${seq}&q1=${qk.toArray(q).join(',')}`);
      const start = await rawQ(page);
      const url = await search(page);
      // What the angle groups show describes q/‖q‖ itself, sign included (to the shown rounding).
      const shown = await Promise.all([...groups.axis('q1'), ...groups.euler('q1')].map((sel) => shownNumber(page, sel)));
      const unitQ = qk.scale(q, 1 / Math.hypot(q.w, q.x, q.y, q.z));
      closeQ(axisAngle(shown.slice(0, 3), deg(shown[3])), unitQ, 1e-4, `axis and angle shown for ${start}`);
      closeQ(euler(shown.slice(4).map(deg), seq), unitQ, 1e-4, `Euler angles (${seq}) shown for ${start}`);
      for (const [name, selectors] of Object.entries(groups)) {
        for (const selector of selectors('q1')) {
          const shown = await value(page, selector);
          await typeInto(page, selector, shown);
          await page.keyboard.press('Tab');
          await frame(page);
          assert.equal(await rawQ(page), start, `${name}: ${selector} re-typed as "${shown}" (q = ${start}, norm ${norm}, ${seq})`);
        }
      }
      assert.equal(await search(page), url, 'URL unchanged');
      quiet(seen);
      await page.close();
    }
  }
});

test('component sliders: the dragged component stays under the pointer, the other three are rescaled, and the thumb does not jump on release', async () => {
  const { page, seen } = await playground.open();
  const q0 = await readQ(page);
  const box = await page.$eval('#q1-w-range', (el) => el.getBoundingClientRect().toJSON());
  const thumb = box.x + ((q0.w + 1) / 2) * box.width;
  const y = box.y + box.height / 2;
  await page.mouse.move(thumb, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, y, { steps: 5 });
  const dragged = Number(await value(page, '#q1-w-range'));
  const during = await readQ(page);
  await page.mouse.up();
  await frame(page);
  const after = await readQ(page);
  assert.equal(Number(await value(page, '#q1-w-range')), dragged, 'the thumb stays where it was released');
  assert.equal(after.w, dragged, 'w is the value under the pointer');
  assert.deepEqual(after, during, 'releasing changes nothing');
  assert.ok(Math.abs(dragged - 0.2) < 0.05, `the pointer at 60 % of [−1, 1] is w ≈ 0.2 (${dragged})`);
  // The other three: rescaled, same direction, unit norm.
  const k = Math.sqrt(1 - dragged * dragged) / Math.hypot(q0.x, q0.y, q0.z);
  for (const c of ['x', 'y', 'z']) assert.ok(Math.abs(after[c] - q0[c] * k) < 1e-12, `${c} rescaled`);
  assert.ok(Math.abs(Math.hypot(after.w, after.x, after.y, after.z) - 1) < 1e-15, 'unit');
  assert.equal(Number((await value(page, '#q1-w')).replace('−', '-')), dragged, 'the number field follows');
  quiet(seen);
  await page.close();
});

test('component sliders by keyboard move by a visible step (0.01 an arrow, 0.1 with Shift)', async () => {
  const { page, seen } = await playground.open();
  const w0 = (await readQ(page)).w; // 0.966 (30° about x): 100 × ArrowLeft used to end at 0.954
  await page.focus('#q1-w-range');
  for (let i = 0; i < 100; ++i) await page.keyboard.press('ArrowLeft');
  await frame(page);
  const w1 = (await readQ(page)).w;
  assert.ok(Math.abs(w0 - 1 - w1) <= 0.01, `100 × ArrowLeft: ${w0} → ${w1}`);
  await page.keyboard.press('Shift+ArrowRight');
  await frame(page);
  const w2 = (await readQ(page)).w;
  assert.ok(Math.abs(w2 - w1 - 0.1) < 1e-9, `Shift+ArrowRight: ${w1} → ${w2}`);
  assert.ok(Math.abs(Math.hypot(...Object.values(await readQ(page))) - 1) < 1e-15, 'still unit');
  quiet(seen);
  await page.close();
});

test('a decimal comma is read in every field, in English and in French (45,5 is 45.5)', async () => {
  for (const lang of ['en', 'fr']) {
    const { page, seen } = await playground.open(`?lang=${lang}&seq=ZYX&norm=0`);
    await typeEuler(page, 'q1', ['45,5', '0', '0']);
    closeQ(await readQ(page), euler([deg(45.5), 0, 0], 'ZYX'), 1e-12, `${lang}: Euler 45,5`);
    await typeInto(page, '#q1-angle', '12,25');
    await page.keyboard.press('Tab');
    await frame(page);
    closeQ(await readQ(page), axisAngle([0, 0, 1], deg(12.25)), 1e-12, `${lang}: angle 12,25`);
    await typeInto(page, '#q1-axis-x', '0,5');
    await page.keyboard.press('Tab');
    await frame(page);
    closeQ(await readQ(page), axisAngle([0.5, 0, 1], deg(12.25)), 1e-12, `${lang}: axis x 0,5`);
    await typeInto(page, '#q1-w', '1,5');
    await page.keyboard.press('Tab');
    await frame(page);
    assert.equal((await readQ(page)).w, 1.5, `${lang}: w 1,5`);
    await typeInto(page, '#t-number', '0,25');
    await page.keyboard.press('Tab');
    await frame(page);
    assert.equal(await page.$eval('#t-range', (el) => el.value), '0.25', `${lang}: t 0,25`);
    quiet(seen);
    await page.close();
  }
});

test('an emptied field gets its last value back on blur; its message goes away once the field is valid', async () => {
  const { page, seen } = await playground.open();
  const before = await rawQ(page);
  const angle = await value(page, '#q1-angle');
  const error = '#editor-q1 [data-slot="axis-error"]';
  await page.click('#q1-angle');
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Backspace');
  await frame(page);
  assert.equal(await hidden(page, error), false, 'empty: a message');
  assert.equal(await rawQ(page), before, 'nothing changed');
  await page.keyboard.press('Tab');
  await frame(page);
  assert.equal(await value(page, '#q1-angle'), angle, 'the last value is back');
  assert.equal(await hidden(page, error), true, 'valid again: the message is gone');
  assert.equal(await rawQ(page), before);
  // Same for a component, left by a click elsewhere.
  const w = await value(page, '#q1-w');
  await page.click('#q1-w');
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Delete');
  await page.click('#q1-text');
  await frame(page);
  assert.equal(await value(page, '#q1-w'), w);
  assert.equal(await hidden(page, '#editor-q1 [data-slot="components-error"]'), true);
  assert.equal(await rawQ(page), before);
  quiet(seen);
  await page.close();
});

test('very large and very small values display correctly, never "−0", one minus sign; the text field takes "-" and "−"', async () => {
  const { page, seen } = await playground.open('?norm=0');
  await typeInto(page, '#q1-text', '[1e50, (0, 0, 1e-50)]');
  await page.keyboard.press('Tab');
  await frame(page);
  assert.equal(await value(page, '#q1-w'), '1e50');
  assert.equal(await value(page, '#q1-z'), '1e−50');
  assert.deepEqual(await readQ(page), { w: 1e50, x: 0, y: 0, z: 1e-50 });
  // −0 is shown as 0; the text field reads both minus signs.
  await typeInto(page, '#q1-text', '[-0, (−0.5, 0.5, -0.25)]');
  await page.click('h1'); // leave the text group
  await frame(page);
  assert.deepEqual(await readQ(page), { w: 0, x: -0.5, y: 0.5, z: -0.25 }); // (the readout's JSON spells −0 as 0)
  assert.equal(await value(page, '#q1-w'), '0');
  assert.equal(await value(page, '#q1-x'), '−0.5');
  const texts = await page.$$eval('#editor-q1 input:not([type="range"])', (els) => els.map((e) => e.value));
  for (const t of texts) {
    assert.ok(!t.includes('-'), `one minus sign (U+2212) on display: ${t}`);
    assert.ok(!/^−0$|[^\d.e]−0(?![.\de])/.test(t), `never −0: ${t}`);
  }
  quiet(seen);
  await page.close();
});

test('undo and redo (Ctrl+Z, Ctrl+Shift+Z and the buttons) over every state change', async () => {
  const { page, seen } = await playground.open('?seq=ZYX');
  const states = [{ q: await rawQ(page), seq: 'ZYX', url: await search(page) }];
  const record = async (seq) => {
    await frame(page);
    states.push({ q: await rawQ(page), seq, url: await search(page) });
  };
  await typeEuler(page, 'q1', [30, 100, 45]); // three field commits
  await record('ZYX');
  await page.click('#editor-q1 [data-slot="negate"]');
  await record('ZYX');
  await page.selectOption('#euler-seq', 'xyz');
  await record('xyz');
  const now = async () => {
    await frame(page);
    return { q: await rawQ(page), seq: await value(page, '#euler-seq'), url: await search(page) };
  };
  assert.deepEqual(await now(), states[3]);
  await page.keyboard.press('Control+Z');
  assert.deepEqual(await now(), states[2], 'undo the sequence');
  await page.click('#undo');
  assert.deepEqual(await now(), states[1], 'undo −q (button)');
  for (let i = 0; i < 3; ++i) await page.keyboard.press('Control+Z'); // the three Euler fields
  assert.deepEqual(await now(), states[0], 'back to the start');
  assert.equal(await page.$eval('#undo', (b) => b.disabled), true, 'nothing left to undo');
  // The fields follow: the Euler fields show the start again.
  closeQ(euler((await Promise.all(eulerFields('q1').map((s) => value(page, s)))).map((v) => deg(Number(v.replace('−', '-')))), 'ZYX'), qk.fromWXYZ(JSON.parse(states[0].q)), 1e-5, 'Euler fields after undo');
  await page.keyboard.press('Control+Shift+Z');
  await page.keyboard.press('Control+Shift+Z');
  await page.keyboard.press('Control+Shift+Z');
  assert.deepEqual(await now(), states[1], 'redo the Euler fields');
  await page.click('#redo');
  assert.deepEqual(await now(), states[2], 'redo −q (button)');
  await page.keyboard.press('Control+Shift+Z');
  assert.deepEqual(await now(), states[3]);
  // Ctrl+Z inside a field undoes the page's state (not only the field's text).
  await typeInto(page, '#q1-angle', '10');
  await page.keyboard.press('Control+Z');
  assert.deepEqual(await now(), states[3], 'Ctrl+Z in a field');
  quiet(seen);
  await page.close();
});

test('undo and redo cover the switches too: keep normalized, the arc, t and the language', async () => {
  const { page, seen } = await playground.open('?norm=0&q1=2,0,0,0');
  const now = async () => {
    await frame(page);
    return {
      q: await rawQ(page),
      norm: await page.isChecked('#keep-normalized'),
      short: await page.isChecked('#shortest'),
      t: await value(page, '#t-range'),
      lang: await page.getAttribute('html', 'lang'),
    };
  };
  const states = [await now()];
  await page.check('#keep-normalized'); // normalizes q₁ too: one step
  states.push(await now());
  await page.uncheck('#shortest');
  states.push(await now());
  await typeInto(page, '#t-number', '0.75');
  await page.keyboard.press('Enter');
  states.push(await now());
  await page.selectOption('#lang', 'fr');
  states.push(await now());
  assert.equal(states[1].q, '[1,0,0,0]');
  for (let i = states.length - 2; i >= 0; --i) {
    await page.click('#undo');
    assert.deepEqual(await now(), states[i], `undo to state ${i}`);
  }
  for (let i = 1; i < states.length; ++i) {
    await page.click('#redo');
    assert.deepEqual(await now(), states[i], `redo to state ${i}`);
  }
  quiet(seen);
  await page.close();
});

test('the default pair: a 30° turn about x is what the angle field shows and re-typing it is a no-op', async () => {
  const { page, seen } = await playground.open();
  assert.ok(rotationAngle(await readQ(page), axisAngle([1, 0, 0], 0)) - deg(30) < 1e-12);
  assert.equal(await value(page, '#q1-angle'), '30');
  const before = await rawQ(page);
  await typeInto(page, '#q1-angle', '30');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await rawQ(page), before);
  quiet(seen);
  await page.close();
});
