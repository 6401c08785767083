// The playground (web/) in real Chromium (Debian's, through playwright-core
// and tests/browser/chromium.js), served from its static build (build/web)
// by the same server `npm start` uses.  The package is imported here too,
// so what the page shows is compared with what quatkit itself computes.
// Screenshots of the main states go to build/screenshots/.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { createQuatkit } from 'quatkit';
import { servedPlayground } from './support/served-playground.js';
import { root } from '../../scripts/native.mjs';
import { advance } from '../../web/model/timeline.js';

const shots = path.join(root, 'build', 'screenshots');
const deg = (d) => (d * Math.PI) / 180;

let qk;
const watched = []; // [{ page, seen }]
const playground = servedPlayground();

before(async () => {
  mkdirSync(shots, { recursive: true });
  qk = await createQuatkit();
});

/** Opens the page (with an optional query) and waits until it has drawn. */
async function open(query = '', size = {}) {
  const opened = await playground.open(query, size);
  watched.push(opened);
  return opened;
}

/** No console error or warning, no uncaught exception, no failed request. */
function assertQuiet(seen) {
  assert.deepEqual(seen.errors, [], 'console errors');
  assert.deepEqual(seen.console.filter((m) => /^(warning|warn|error)\b/.test(m)), [], 'console warnings');
  assert.deepEqual(seen.failed, [], 'failed requests');
  assert.deepEqual(seen.responses.filter((r) => r.status >= 400), [], 'HTTP errors');
}

/** The next painted frame (the page repaints in requestAnimationFrame). */
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const readQ = async (page, readoutId) => qk.fromWXYZ(await page.$eval(`#${readoutId}`, (el) => JSON.parse(el.dataset.q)));
const readMatrix = (page, readoutId, size = 3) =>
  page.$$eval(`#${readoutId} table[data-role="m${size}"] td`, (tds) => {
    const m = [];
    for (const td of tds) m[Number(td.dataset.index)] = Number(td.dataset.value);
    return m;
  });
const value = (page, selector) => page.$eval(selector, (el) => el.value);
const pixels = (page, id = 'view') => page.$eval(`#${id}`, (c) => c.toDataURL());
const shot = (page, name) => page.screenshot({ path: path.join(shots, name), fullPage: true });
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const closeQ = (a, b, tol, what) => ['w', 'x', 'y', 'z'].forEach((c) => close(a[c], b[c], tol, `${what}.${c}`));

test('loads with no console errors or warnings; the wasm module computes what is shown', async () => {
  const { page, seen } = await open();
  await frame(page);
  const wasm = seen.responses.filter((r) => r.url.endsWith('.wasm'));
  assert.equal(wasm.length, 1, 'exactly one .wasm fetched');
  assert.equal(wasm[0].contentType, 'application/wasm');
  // A typed quaternion: the matrix shown is quatkit's toMat3 of it, exactly.
  await page.fill('#q1-text', '[0.5, (0.5, 0.5, 0.5)]');
  await page.press('#q1-text', 'Enter');
  await frame(page);
  const q = qk.parse('[0.5, (0.5, 0.5, 0.5)]');
  assert.deepEqual(await readQ(page, 'q1-readout'), q);
  assert.deepEqual(await readMatrix(page, 'q1-readout'), qk.toMat3(q));
  assert.equal(Number(await page.$eval('#q1-readout [data-role="det"]', (e) => e.dataset.value)), qk.determinant(qk.toMat3(q)));
  assert.equal(Number(await page.$eval('#q1-readout [data-role="norm"]', (e) => e.dataset.value)), qk.norm(q));
  // The 4×4 form on request.
  await page.check('#show-mat4');
  await frame(page);
  assert.deepEqual(await readMatrix(page, 'q1-readout', 4), qk.toMat4(q));
  await shot(page, '01-default.png');
  assertQuiet(seen);
  await page.close();
});

test('each editor updates the others and the matrix', async () => {
  const { page, seen } = await open();
  // axis + angle → components, Euler, text, matrix
  for (const [sel, v] of [['#q1-axis-x', '0'], ['#q1-axis-y', '0'], ['#q1-axis-z', '1'], ['#q1-angle', '90']]) await page.fill(sel, v);
  await page.press('#q1-angle', 'Tab');
  await frame(page);
  let q = await readQ(page, 'q1-readout');
  closeQ(q, qk.fromAxisAngle([0, 0, 1], deg(90)), 1e-15, 'axis-angle');
  assert.deepEqual(await readMatrix(page, 'q1-readout'), qk.toMat3(q));
  for (const c of ['w', 'x', 'y', 'z']) close(Number(await value(page, `#q1-${c}`)), q[c], 1e-6, `component ${c}`);
  const e = qk.toEuler(q, 'ZYX');
  for (let i = 0; i < 3; ++i) close(deg(Number(await value(page, `#q1-euler-${i}`))), e.angles[i], 1e-5, `Euler ${i}`);
  assert.equal(await value(page, '#q1-text'), qk.format(q, 'sheet'));

  // Euler (another sequence) → axis + angle, components
  await page.selectOption('#euler-seq', 'xyz');
  for (const [i, v] of [[0, '30'], [1, '20'], [2, '10']]) await page.fill(`#q2-euler-${i}`, v);
  await page.press('#q2-euler-2', 'Tab');
  await frame(page);
  q = await readQ(page, 'q2-readout');
  closeQ(q, qk.fromEuler([deg(30), deg(20), deg(10)], 'xyz'), 1e-15, 'Euler xyz');
  const aa = qk.toAxisAngle(q);
  close(deg(Number(await value(page, '#q2-angle'))), aa.angle, 1e-5, 'angle');
  for (const c of ['x', 'y', 'z']) close(Number(await value(page, `#q2-axis-${c}`)), aa.axis[c], 1e-4, `axis ${c}`);
  assert.deepEqual(await readMatrix(page, 'q2-readout'), qk.toMat3(q));

  // gimbal lock is flagged (quatkit's toEuler), here with the middle angle at 90°
  await page.selectOption('#euler-seq', 'ZYX');
  for (const [i, v] of [[0, '10'], [1, '90'], [2, '0']]) await page.fill(`#q1-euler-${i}`, v);
  await page.press('#q1-euler-2', 'Tab');
  await frame(page);
  assert.equal(qk.toEuler(await readQ(page, 'q1-readout'), 'ZYX').gimbalLock, true);
  assert.equal(await page.$eval('#editor-q1 [data-slot="gimbal"]', (el) => el.hidden), false, 'gimbal-lock note shown');

  // components (keep normalized on: the result is quatkit's normalize of what was typed)
  const before = await readQ(page, 'q2-readout');
  await page.fill('#q2-w', '2');
  await frame(page);
  assert.deepEqual(await readQ(page, 'q2-readout'), qk.normalize({ ...before, w: 2 }));
  // the slider moves with it
  await page.press('#q2-w', 'Tab');
  await frame(page);
  close(Number(await value(page, '#q2-w-range')), qk.normalize({ ...before, w: 2 }).w, 5e-4, 'slider (step 0.001)');
  const edited = await readQ(page, 'q2-readout');
  const aa2 = qk.toAxisAngle(edited);
  close(deg(Number(await value(page, '#q2-angle'))), aa2.angle, 1e-5, 'angle after a component edit');
  assert.equal(await value(page, '#q2-text'), qk.format(edited, 'sheet'));
  assert.deepEqual(await readMatrix(page, 'q2-readout'), qk.toMat3(edited));
  assertQuiet(seen);
  await page.close();
});

test('the sheet notation, Hamilton and arrays parse; invalid text shows the message and changes nothing', async () => {
  const { page, seen } = await open();
  for (const text of ['[0.5, (0.5, -0.5, 0.5)]', '0.5 + 0.5i - 0.5j + 0.5k', '[0.5, 0.5, -0.5, 0.5]']) {
    await page.fill('#q1-text', text);
    await frame(page);
    assert.deepEqual(await readQ(page, 'q1-readout'), qk.parse(text), text);
  }
  await page.press('#q1-text', 'Enter');
  await frame(page);
  const q = await readQ(page, 'q1-readout');
  const matrix = await readMatrix(page, 'q1-readout');
  const w = await value(page, '#q1-w');
  close(Number(w), q.w, 1e-6, 'the components follow the text');
  await page.waitForTimeout(250); // the URL is written 150 ms after a change
  const url = await page.evaluate(() => location.search);

  const bad = '[1, (2, 3)]';
  let expected;
  try {
    qk.parse(bad);
  } catch (error) {
    expected = error;
  }
  await page.fill('#q1-text', bad);
  await frame(page);
  const message = await page.$eval('#editor-q1 [data-slot="text-error"]', (el) => (el.hidden ? null : el.textContent));
  assert.ok(message?.includes(expected.message), `inline message: ${message}`);
  assert.ok(message.includes(String(expected.position)), 'names the position');
  assert.equal(await page.$eval('#q1-text', (el) => el.getAttribute('aria-invalid')), 'true');
  assert.deepEqual(await readQ(page, 'q1-readout'), q, 'state intact');
  assert.deepEqual(await readMatrix(page, 'q1-readout'), matrix);
  assert.equal(await value(page, '#q1-w'), w);
  await page.waitForTimeout(250);
  assert.equal(await page.evaluate(() => location.search), url, 'URL intact');
  await shot(page, '02-invalid-text.png');
  // and the page still works
  await page.fill('#q1-text', '[1, (0, 0, 0)]');
  await frame(page);
  assert.equal(await page.$eval('#editor-q1 [data-slot="text-error"]', (el) => el.hidden), true);
  assert.deepEqual(await readQ(page, 'q1-readout'), qk.identity());
  assertQuiet(seen);
  await page.close();
});

test('a non-unit q stretches the object and says why; normalize fixes it', async () => {
  const { page, seen } = await open('?show=q1');
  await page.uncheck('#keep-normalized');
  const text = '[1.3, (0.4, 0.2, 0.1)]';
  await page.fill('#q1-text', text);
  await page.press('#q1-text', 'Enter');
  await frame(page);
  const q = qk.parse(text);
  assert.deepEqual(await readQ(page, 'q1-readout'), q, 'kept as typed');
  const m = qk.toMat3(q);
  assert.deepEqual(await readMatrix(page, 'q1-readout'), m);
  assert.equal(await page.$eval('#q1-readout', (el) => el.dataset.unit), 'false');
  const explanation = await page.$eval('#q1-readout [data-role="stretch"]', (el) => (el.hidden ? null : el.textContent));
  assert.ok(explanation?.includes('note 8'), explanation);
  assert.ok(explanation.includes(qk.determinant(m).toFixed(4)), 'gives det M_q');
  assert.ok(qk.orthogonalityError(m) > 0.1);
  assert.equal(Number(await page.$eval('#q1-readout [data-role="ortho"]', (e) => e.dataset.value)), qk.orthogonalityError(m));
  // the view draws q₁ with M_q: compare with the normalized drawing
  const stretched = await pixels(page);
  await shot(page, '03-non-unit-stretched.png');
  await page.click('#editor-q1 [data-slot="normalize"]');
  await frame(page);
  assert.deepEqual(await readQ(page, 'q1-readout'), qk.normalize(q));
  assert.equal(await page.$eval('#q1-readout', (el) => el.dataset.unit), 'true');
  assert.equal(await page.$eval('#q1-readout [data-role="stretch"]', (el) => el.hidden), true);
  assert.notEqual(await pixels(page), stretched, 'the object changed shape');
  assert.deepEqual(await readMatrix(page, 'current-readout'), qk.toMat3(qk.normalize(q)));
  // plain lerp in the view: not unit half-way, explained too
  await page.selectOption('#subject', 'lerp');
  await frame(page);
  assert.equal(await page.$eval('#current-readout', (el) => el.dataset.unit), 'false');
  assert.equal(await page.$eval('#current-readout [data-role="stretch"]', (el) => el.hidden), false);
  assertQuiet(seen);
  await page.close();
});

test('the animation clock: loop wraps, ping-pong bounces', () => {
  const a = advance({ t: 0.9, direction: 1 }, 0.5, 1, 'loop'); // +0.2
  close(a.t, 0.1, 1e-12, 'loop wraps');
  assert.equal(a.direction, 1);
  const b = advance({ t: 0.9, direction: 1 }, 0.5, 1, 'pingpong');
  close(b.t, 0.9, 1e-12, 'ping-pong bounces');
  assert.equal(b.direction, -1);
  const c = advance({ t: 0.1, direction: -1 }, 0.5, 1, 'pingpong');
  close(c.t, 0.1, 1e-12, 'and back');
  assert.equal(c.direction, 1);
});

test('animation: pixels change while playing and stop when paused', async () => {
  const { page, seen } = await open();
  const readyMs = Number(await page.$eval('body', (b) => b.dataset.readyMs));
  console.log(`# page ready ${readyMs} ms after navigation start`);
  assert.ok(readyMs < 3000, `loads fast (${readyMs} ms)`);
  const still = await pixels(page);
  await page.waitForTimeout(150);
  assert.equal(await pixels(page), still, 'paused at load: nothing moves');
  await page.click('#play');
  await page.waitForSelector('#play[aria-pressed="true"]', { timeout: 2000 });
  await page.waitForTimeout(200);
  const a = await pixels(page);
  const ta = Number(await value(page, '#t-range'));
  await page.waitForTimeout(200);
  const b = await pixels(page);
  assert.notEqual(a, b, 'frames differ while playing');
  assert.notEqual(Number(await value(page, '#t-range')), ta, 't moves');
  // (Frames per second are measured by `npm run bench` — bench/web/fps.mjs — not asserted here: a timed
  // assertion fails on a loaded machine whatever the code does.)
  await shot(page, '04-playing.png');
  await page.click('#play');
  await frame(page);
  const c = await pixels(page);
  await page.waitForTimeout(300);
  assert.equal(await pixels(page), c, 'frames equal when paused');
  // keyboard: Space on the view plays too
  await page.focus('#view');
  await page.keyboard.press('Space');
  await page.waitForSelector('#play[aria-pressed="true"]', { timeout: 2000 });
  await page.keyboard.press('Space');
  await page.waitForSelector('#play[aria-pressed="false"]', { timeout: 2000 });
  assertQuiet(seen);
  await page.close();
});

/** Where the plot's t cursor stands, as a t (from its computed transform and the frame the page drew). */
const cursorT = () => {
  const plot = document.getElementById('plot');
  const [, , left, , right] = plot.dataset.scale.split(' ').map(Number);
  const x = new DOMMatrix(getComputedStyle(document.querySelector('.plot-cursor')).transform).e;
  return (x - plot.offsetLeft - left) / (right - left);
};

test('the plot\'s t cursor follows t: moved by a compositor animation while playing (ping-pong and loop), placed when paused', async () => {
  const { page, seen } = await open();
  for (const mode of ['pingpong', 'loop']) {
    await page.selectOption('#mode', mode);
    if ((await page.getAttribute('#play', 'aria-pressed')) !== 'true') await page.click('#play');
    await page.waitForSelector('#play[aria-pressed="true"]', { timeout: 2000 });
    await page.waitForTimeout(300);
    // Each frame in which the t slider was refreshed (it holds t exactly), after the page's own
    // frame callback: the animation may trail t by at most the three frames' motion it tolerates.
    const apart = await page.evaluate(
      ({ source, loop }) =>
        new Promise((resolve) => {
          const at = new Function(`return (${source})()`);
          const range = document.getElementById('t-range');
          let last = range.value;
          let frames = 0;
          const seen = [];
          const tick = () => {
            if (range.value !== last) {
              last = range.value;
              const d = Math.abs(at() - Number(range.value));
              // (in a loop, 0.999 and 0.001 are neighbours)
              seen.push(document.querySelector('.plot-cursor').getAnimations().length === 1 ? (loop ? Math.min(d, 1 - d) : d) : Infinity);
            }
            if (++frames < 90) requestAnimationFrame(tick);
            else resolve(seen);
          };
          requestAnimationFrame(tick);
        }),
      { source: cursorT.toString(), loop: mode === 'loop' },
    );
    assert.ok(apart.length >= 2, `${mode}: the t slider was refreshed while playing`);
    for (const d of apart) assert.ok(d <= 0.03, `${mode}: cursor and t apart by ${d}`);
  }
  await page.click('#play');
  await page.waitForSelector('#play[aria-pressed="false"]', { timeout: 2000 });
  await frame(page);
  assert.equal(await page.$eval('.plot-cursor', (el) => el.getAnimations().length), 0, 'paused: no animation');
  const t = Number(await value(page, '#t-range'));
  close(await page.evaluate(`(${cursorT.toString()})()`), t, 0.002, 'paused: the cursor at t');
  assertQuiet(seen);
  await page.close();
});

test('the t scrubber at 0.5 shows quatkit\'s slerp at 0.5 (shortest arc, then as given)', async () => {
  const { page, seen } = await open('?q1=0.5,0.5,0.5,0.5&q2=-0.9,0.2,0.1,0.3742&norm=0');
  const q1 = await readQ(page, 'q1-readout');
  const q2 = await readQ(page, 'q2-readout');
  assert.ok(qk.dot(q1, q2) < 0, 'a pair where the arc matters');
  await page.$eval('#t-range', (el) => {
    el.value = '0.5';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await frame(page);
  assert.equal(await value(page, '#t-number'), '0.500');
  const current = await readQ(page, 'current-readout');
  assert.deepEqual(current, qk.slerp(q1, q2, 0.5, 'shortest'));
  assert.deepEqual(await readMatrix(page, 'current-readout'), qk.toMat3(current));
  await page.uncheck('#shortest');
  await frame(page);
  assert.deepEqual(await readQ(page, 'current-readout'), qk.slerp(q1, q2, 0.5, 'as_given'));
  await shot(page, '05-long-way.png');
  // nlerp at 0.5 too
  await page.selectOption('#subject', 'nlerp');
  await frame(page);
  assert.deepEqual(await readQ(page, 'current-readout'), qk.nlerp(q1, q2, 0.5, 'as_given'));
  assertQuiet(seen);
  await page.close();
});

test('the algebra panel: products both ways, inverse, conjugate, dot, angle, and the −q flip', async () => {
  const { page, seen } = await open();
  const q1 = await readQ(page, 'q1-readout');
  const q2 = await readQ(page, 'q2-readout');
  const text = (role) => page.$eval(`#algebra [data-role="${role}"]`, (el) => el.textContent);
  // As displayed: one minus sign (U+2212), never "−0".
  const shown = (s) => s.replace(/-0(?![\d.eE])/g, '0').replaceAll('-', '−');
  assert.equal(await text('q1q2'), shown(qk.format(qk.multiply(q1, q2), 'sheet', 6)), 'one minus sign on display');
  assert.equal(await text('q2q1'), shown(qk.format(qk.multiply(q2, q1), 'sheet', 6)));
  assert.notEqual(await text('q1q2'), await text('q2q1'), 'not commutative for the default pair');
  assert.equal(await text('inv1'), shown(qk.format(qk.inverse(q1), 'sheet', 5)));
  assert.equal(await text('conj2'), shown(qk.format(qk.conjugate(q2), 'sheet', 5)));
  assert.equal(Number(await page.$eval('#algebra [data-role="dot"]', (e) => e.dataset.value)), qk.dot(q1, q2));
  assert.equal(Number(await page.$eval('#algebra [data-role="angle"]', (e) => e.dataset.value)), qk.angularDistance(q1, q2));
  assert.match(await text('flip-text'), /: same rotation\./, '−q₂ is the same rotation');
  const matrix = await readMatrix(page, 'q2-readout');
  await page.click('#flip-q2');
  await frame(page);
  assert.deepEqual(await readQ(page, 'q2-readout'), qk.negate(q2));
  assert.deepEqual(await readMatrix(page, 'q2-readout'), matrix, 'M_{−q} = M_q');
  assertQuiet(seen);
  await page.close();
});

test('copy as wxyz, xyzw, the sheet\'s notation, C++ and JS', async () => {
  const { page, seen } = await open();
  await page.selectOption('#copy-source', 'q2');
  const q2 = await readQ(page, 'q2-readout');
  const out = async (f) => {
    await page.click(`#copy-${f}`);
    return page.$eval('#copy-out', (el) => el.textContent);
  };
  assert.deepEqual(qk.fromWXYZ(JSON.parse(await out('wxyz'))), q2);
  assert.deepEqual(qk.fromXYZW(JSON.parse(await out('xyzw'))), q2);
  assert.deepEqual(qk.parse(await out('sheet')), q2);
  const [w, x, y, z] = qk.toArray(q2);
  assert.match(await out('cpp'), new RegExp(`quatkit::quatd::from_wxyz\\(${[w, x, y, z].map((v) => String(v).replace('.', '\\.')).join(', ')}\\)`));
  const js = await out('js');
  assert.match(js, /import \{ createQuatkit \} from 'quatkit'/);
  assert.deepEqual(qk.fromWXYZ(JSON.parse(js.match(/fromWXYZ\((\[.*?\])\)/)[1])), q2);
  assertQuiet(seen);
  await page.close();
});

test('the state lives in the URL and round-trips', async () => {
  const { page, seen } = await open();
  await page.uncheck('#keep-normalized');
  await page.fill('#q1-text', '[2, (0.25, -1, 0.5)]');
  await page.press('#q1-text', 'Enter');
  await page.selectOption('#euler-seq', 'YXY');
  await page.selectOption('#mode', 'loop');
  await page.selectOption('#subject', 'q2');
  await page.uncheck('#path-nlerp');
  await page.uncheck('#shortest');
  await page.$eval('#t-range', (el) => {
    el.value = '0.125';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.focus('#view');
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => location.search.includes('t=0.125') && location.search.includes('seq=YXY'));
  await page.waitForTimeout(200);
  const url = page.url();
  const snapshot = async (p) => ({
    q1: await readQ(p, 'q1-readout'),
    q2: await readQ(p, 'q2-readout'),
    current: await readQ(p, 'current-readout'),
    fields: await p.$$eval('select, input', (els) => els.filter((e) => e.id).map((e) => [e.id, e.type === 'checkbox' ? e.checked : e.value])),
    view: await pixels(p),
  });
  const first = await snapshot(page);
  assert.deepEqual(first.q1, qk.parse('[2, (0.25, -1, 0.5)]'));
  const { page: again, seen: seen2 } = await open(new URL(url).search);
  assert.deepEqual(await snapshot(again), first);
  await frame(again);
  assert.equal(again.url(), url, 'the reopened page writes the same URL');
  assertQuiet(seen);
  assertQuiet(seen2);
  await page.close();
  await again.close();
});

test('the language switch changes the labels (French and English)', async () => {
  const { page, seen } = await open();
  assert.equal(await page.textContent('h1'), 'quatkit playground');
  assert.equal(await page.textContent('#play'), 'Play');
  await page.selectOption('#lang', 'fr');
  await frame(page);
  assert.equal(await page.getAttribute('html', 'lang'), 'fr');
  assert.equal(await page.textContent('h1'), 'Bac à sable quatkit');
  assert.equal(await page.textContent('#play'), 'Lecture');
  assert.equal(await page.textContent('#editor-q1 [data-slot="normalize"]'), 'Normaliser');
  assert.equal(await page.getAttribute('#q1-w', 'aria-label'), 'q₁, composante w');
  await page.waitForFunction(() => location.search.includes('lang=fr'));
  await shot(page, '06-french.png');
  await page.selectOption('#lang', 'en');
  await frame(page);
  assert.equal(await page.textContent('#play'), 'Play');
  assertQuiet(seen);
  await page.close();
});

test('keyboard and labels: every control has a name; the view orbits with the arrow keys', async () => {
  const { page, seen } = await open();
  const unnamed = await page.$$eval('input, select, button, canvas[tabindex]', (els) =>
    els
      .filter((el) => {
        const labelled = el.labels && el.labels.length > 0 && [...el.labels].some((l) => l.textContent.trim());
        return !(labelled || el.getAttribute('aria-label') || (el.tagName === 'BUTTON' && el.textContent.trim()));
      })
      .map((el) => el.id || el.outerHTML.slice(0, 80)),
  );
  assert.deepEqual(unnamed, []);
  const before = await pixels(page);
  await page.focus('#view');
  await page.keyboard.press('ArrowRight');
  await frame(page);
  assert.notEqual(await pixels(page), before, 'orbit by keyboard');
  await page.keyboard.press('Home');
  await frame(page);
  assert.equal(await pixels(page), before, 'Home resets the view');
  // a drag orbits too
  const box = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 30, { steps: 4 });
  await page.mouse.up();
  await frame(page);
  assert.notEqual(await pixels(page), before, 'orbit by drag');
  assertQuiet(seen);
  await page.close();
});

test('responsive: a phone-sized screen gets one column and no horizontal scrolling', async () => {
  const { page, seen } = await open('', { width: 390, height: 844 });
  await frame(page);
  const { scroll, client } = await page.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth }));
  assert.ok(scroll <= client, `scrollWidth ${scroll} > ${client}`);
  const view = await page.$eval('#view', (c) => c.getBoundingClientRect().width);
  assert.ok(view > 300, 'the view fills the width');
  await shot(page, '07-phone.png');
  assertQuiet(seen);
  await page.close();
});
