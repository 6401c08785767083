// The keyframe mode (issue 12), in real Chromium: chosen from the header by
// the keyboard, keys clicked on the timeline and edited in the q₁ editor
// field by field, keys added and removed, times typed, t typed.  What the
// page prints and draws is checked against quatkit computed here in Node
// from dist/ (quatkit/motion's sampleTrack and rotationSpline), against finite differences taken
// here, and against rotations written out from their definitions
// (support/rotations.js) — never against the page's own numbers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as motion from 'quatkit/motion';
import { servedPlayground } from './support/served-playground.js';
import { frame, readQ, search, screenshot as shot, assertQuiet as quiet } from './support/page-reading.js';
import { deg, axisAngle, euler, difference, rotationAngle } from './support/rotations.js';
import { typeField, typeFields, typeT, chooseMode, queryNumbers } from './support/modes.js';

const playground = servedPlayground();

// The page's default track, written out here.
const times = [0, 1, 2.5, 4];
const keys = [axisAngle([1, 0, 0], deg(20)), axisAngle([0, 0, 1], deg(80)), axisAngle([1, 1, 0], deg(160)), axisAngle([1, 2, 0], deg(110))];
const toDeg = (r) => (r * 180) / Math.PI;
const wxyz = (q) => [q.w, q.x, q.y, q.z];
const quat = ([w, x, y, z]) => ({ w, x, y, z });
const track = (ks = keys, ts = times) => ({ t: Float64Array.from(ts), q: Float64Array.from(ks.flatMap(wxyz)) });
const closeQ = (a, b, tol, what) => assert.ok(difference(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
const close = (a, b, rel, what) => assert.ok(Math.abs(a - b) <= rel * Math.max(1, Math.abs(b)), `${what}: ${a} vs ${b}`);

/** The values table: per method { q, speed (°/s), accel (°/s²) }, exact (data-q, data-value). */
async function values(page) {
  return page.$$eval('#keys-values tbody tr', (rows) =>
    Object.fromEntries(
      rows.map((r) => {
        const [q, speed, accel] = r.querySelectorAll('td');
        const [w, x, y, z] = JSON.parse(q.dataset.q);
        return [r.dataset.method, { q: { w, x, y, z }, speed: Number(speed.dataset.value), accel: Number(accel.dataset.value), text: [speed.textContent, accel.textContent] }];
      }),
    ),
  );
}
/** |ω| (°/s) of a track method at `time`, by a central difference taken here on quatkit's sampleTrack (h = 10⁻⁵ s). */
function speedByDifference(tr, method, time, h = 1e-5) {
  const [a, b] = [time - h, time + h].map((t) => motion.sampleTrack(tr.t, tr.q, t, { method }));
  return toDeg(rotationAngle(a, b) / (2 * h));
}
const open = (query = '?view=keys') => playground.open(query);

test('the mode switch, driven by the keyboard, opens the keyframe mode; its URL reopens the same track', async () => {
  const { page, seen } = await playground.open('');
  assert.equal(await page.$eval('body', (b) => b.dataset.view), 'single');
  assert.ok(!(await search(page)).includes('view='), 'the single-rotation page writes no mode parameter');
  const wasm = () => seen.responses.filter((r) => r.url.endsWith('.wasm')).map((r) => r.url.replace(/^.*\/(quatkit\w*?)_(simd|scalar).*$/, '$1'));
  assert.deepEqual(wasm(), ['quatkit'], 'the single-rotation page loads the main module only');
  await chooseMode(page, 'keys');
  assert.deepEqual(wasm(), ['quatkit', 'quatkit_motion'], 'the keyframe mode loads quatkit/motion\'s module, not quatkit/rigid\'s');
  const query = await search(page);
  const p = new URLSearchParams(query);
  assert.equal(p.get('view'), 'keys');
  assert.deepEqual(queryNumbers(query, 'kt')[0], times);
  queryNumbers(query, 'kq').forEach((q, i) => closeQ(quat(q), keys[i], 1e-15, `key ${i + 1} in the URL`));
  // The q₁ editor holds the selected key (k₂ by default).
  closeQ(await readQ(page), keys[1], 1e-15, 'the editor shows k₂');
  await typeT(page, 0.35);
  const before = await values(page);
  const again = await playground.open(await search(page));
  assert.deepEqual(await values(again.page), before, 'the same values after reopening the link');
  assert.equal(await search(again.page), await search(page), 'the reopened page writes the same URL');
  await shot(page, 'keys-01-mode.png');
  quiet(seen);
  quiet(again.seen);
  await again.page.close();
  // Back to one rotation: the page as it was, q₁ included.
  await chooseMode(page, 'single');
  closeQ(await readQ(page), axisAngle([1, 0, 0], deg(30)), 1e-15, 'q₁ of the single-rotation page is back');
  assert.ok(!(await search(page)).includes('view='));
  await page.close();
});

test('the values printed at t are quatkit\'s: sampleTrack (slerp, squad) and rotationSpline, computed in Node', async () => {
  const { page, seen } = await open();
  const tr = track();
  for (const t of [0.35, 0.8]) {
    await typeT(page, t);
    const time = t * 4; // t₀ = 0, t_N = 4
    const v = await values(page);
    const spline = motion.rotationSpline(tr.t, tr.q, time);
    closeQ(v.spline.q, spline.rotation, 1e-14, `spline at ${time}`);
    const norm = (u) => Math.hypot(u.x, u.y, u.z);
    close(v.spline.speed, toDeg(norm(spline.angularVelocity)), 1e-12, `spline |ω| at ${time}`);
    close(v.spline.accel, toDeg(norm(spline.angularAcceleration)), 1e-12, `spline |α| at ${time}`);
    for (const method of ['slerp', 'squad']) {
      closeQ(v[method].q, motion.sampleTrack(tr.t, tr.q, time, { method }), 1e-14, `${method} at ${time}`);
      close(v[method].speed, speedByDifference(tr, method, time), 1e-6, `${method} |ω| at ${time}`);
    }
    // Slerp turns at a constant rate on each segment: the angle between its keys over the interval.
    const i = time < 1 ? 0 : time < 2.5 ? 1 : 2;
    close(v.slerp.speed, toDeg(rotationAngle(keys[i], keys[i + 1]) / (times[i + 1] - times[i])), 1e-6, `slerp |ω| on segment ${i + 1}`);
    assert.ok(v.slerp.accel < 1e-3, `slerp |α| is 0 inside a segment (to the differences' rounding): ${v.slerp.accel}`);
    assert.equal(v.slerp.text[1], '0.000');
    // Printed rounded to 3 decimals.
    assert.equal(v.spline.text[0], v.spline.speed.toFixed(3));
  }
  quiet(seen);
  await page.close();
});

test('at a key: slerp\'s speed jumps, squad\'s acceleration jumps, the C² spline\'s acceleration does not', async () => {
  const { page, seen } = await open();
  // k₃ is at 2.5 s, t = 0.625; just before and just after it (2.496 s, 2.504 s):
  await typeT(page, 0.624);
  const left = await values(page);
  await typeT(page, 0.626);
  const right = await values(page);
  const jump = (m, k) => Math.abs(left[m][k] - right[m][k]);
  // Slerp's speeds on the two segments, from the keys written out here: the angle between them over the interval.
  const slerpJump = Math.abs(toDeg(rotationAngle(keys[1], keys[2]) / 1.5) - toDeg(rotationAngle(keys[2], keys[3]) / 1.5));
  close(jump('slerp', 'speed'), slerpJump, 1e-6, 'slerp\'s speed jump');
  assert.ok(slerpJump > 30, `slerp's speed jumps by tens of °/s at k₃: ${slerpJump}`);
  assert.ok(jump('squad', 'speed') < 2, `squad's speed is continuous: ${jump('squad', 'speed')}`);
  assert.ok(jump('squad', 'accel') > 20, `squad's acceleration jumps: ${jump('squad', 'accel')}`);
  assert.ok(jump('spline', 'accel') < jump('squad', 'accel') / 10, `the spline's acceleration is continuous: ${jump('spline', 'accel')}`);
  // The spline's own change over those 8 ms (quatkit in Node): its α is continuous, so this is all there is.
  const tr = track();
  const a = (time) => {
    const u = motion.rotationSpline(tr.t, tr.q, time).angularAcceleration;
    return toDeg(Math.hypot(u.x, u.y, u.z));
  };
  close(jump('spline', 'accel'), Math.abs(a(2.496) - a(2.504)), 1e-9, 'the spline\'s change over the key');
  await shot(page, 'keys-02-at-a-key.png');
  quiet(seen);
  await page.close();
});

test('the plot draws the spline\'s |ω| where quatkit puts it', async () => {
  const { page, seen } = await open();
  await frame(page);
  const [speedTop, , left, top, right, bottom] = (await page.$eval('#plot', (c) => c.dataset.motionScale)).split(' ').map(Number);
  const tr = track();
  const points = [0.5, 1.75, 3.2].map((time) => {
    const w = motion.rotationSpline(tr.t, tr.q, time).angularVelocity;
    const v = toDeg(Math.hypot(w.x, w.y, w.z));
    return { time, v, x: Math.round(left + ((right - left) * time) / 4), y: bottom - ((bottom - top) * v) / speedTop };
  });
  // One read of the canvas's pixels: is there the spline's colour (#a3e635) within 3 pixels of each point?
  const found = await page.$eval(
    '#plot',
    (c, points) => {
      const scale = c.width / c.getBoundingClientRect().width;
      const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      return points.map(({ x, y }) => {
        for (let dy = -3; dy <= 3; ++dy) {
          const i = 4 * (Math.round((y + dy) * scale) * c.width + Math.round(x * scale));
          if (Math.abs(data[i] - 0xa3) < 40 && Math.abs(data[i + 1] - 0xe6) < 40 && Math.abs(data[i + 2] - 0x35) < 60) return true;
        }
        return false;
      });
    },
    points,
  );
  points.forEach((p, i) => assert.ok(found[i], `the spline's curve passes through (${p.time} s, ${p.v.toFixed(2)}°/s) at pixel (${p.x}, ${p.y.toFixed(1)})`));
  quiet(seen);
  await page.close();
});

test('a key clicked on the timeline goes into the editor; typed Euler angles edit it, and every interpolant passes through it', async () => {
  const { page, seen } = await open();
  await page.click('.timeline-key[data-key="2"]');
  await frame(page);
  closeQ(await readQ(page), keys[2], 1e-15, 'k₃ in the editor');
  assert.equal(await page.getAttribute('.timeline-key[data-key="2"]', 'aria-pressed'), 'true');
  assert.match(await page.textContent('#q1-title'), /k₃/);
  await typeFields(page, [0, 1, 2].map((i) => `#q1-euler-${i}`), ['10', '-40', '75']);
  const typed = euler([deg(10), deg(-40), deg(75)], 'ZYX');
  closeQ(await readQ(page), typed, 1e-12, 'the typed rotation');
  const query = await search(page);
  closeQ(quat(queryNumbers(query, 'kq')[2]), typed, 1e-12, 'k₃ in the URL');
  assert.equal(new URLSearchParams(query).get('ks'), '2');
  // At k₃'s time (2.5 s, t = 0.625) the three interpolants are the key.
  await typeT(page, 0.625);
  const v = await values(page);
  for (const m of ['slerp', 'squad', 'spline']) {
    const q = v[m].q;
    assert.ok(rotationAngle(q, typed) < 1e-7, `${m} passes through k₃: ${rotationAngle(q, typed)} rad`);
  }
  // And the track the page computes with is the edited one (quatkit in Node on the URL's keys):
  const edited = track(keys.map((k, i) => (i === 2 ? typed : k)));
  await typeT(page, 0.7);
  closeQ((await values(page)).spline.q, motion.rotationSpline(edited.t, edited.q, 2.8).rotation, 1e-14, 'the spline through the edited key');
  await shot(page, 'keys-03-edited.png');
  // Undo steps back through t and the three fields typed: k₃ is the default again, in the URL and the editor.
  for (let i = 0; i < 5; ++i) await page.keyboard.press('Control+Z');
  await frame(page);
  closeQ(quat(queryNumbers(await search(page), 'kq')[2]), keys[2], 1e-15, 'k₃ after undo');
  closeQ(await readQ(page), keys[2], 1e-15, 'the editor after undo');
  quiet(seen);
  await page.close();
});

test('the text and axis–angle editors edit the selected key too', async () => {
  const { page, seen } = await open();
  await page.click('.timeline-key[data-key="0"]');
  await typeField(page, '#q1-text', '[0.5, 0.5, 0.5, 0.5]');
  closeQ(quat(queryNumbers(await search(page), 'kq')[0]), { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }, 0, 'k₁ from the text field');
  await page.click('.timeline-key[data-key="3"]');
  await typeFields(page, ['#q1-axis-x', '#q1-axis-y', '#q1-axis-z', '#q1-angle'], ['0', '1', '0', '45']);
  const query = await search(page);
  closeQ(quat(queryNumbers(query, 'kq')[3]), axisAngle([0, 1, 0], deg(45)), 1e-15, 'k₄ from axis and angle');
  closeQ(quat(queryNumbers(query, 'kq')[0]), { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }, 0, 'k₁ kept');
  quiet(seen);
  await page.close();
});

test('keys are added, timed and removed; a time out of order is refused', async () => {
  const { page, seen } = await open();
  await page.click('.timeline-key[data-key="0"]');
  await page.click('#key-add');
  await frame(page);
  let query = await search(page);
  assert.deepEqual(queryNumbers(query, 'kt')[0], [0, 0.5, 1, 2.5, 4]);
  // The new key lies on the slerp track, where it was added (quatkit's sampleTrack in Node).
  const tr = track();
  closeQ(quat(queryNumbers(query, 'kq')[1]), motion.sampleTrack(tr.t, tr.q, 0.5), 1e-15, 'the new key');
  closeQ(await readQ(page), motion.sampleTrack(tr.t, tr.q, 0.5), 1e-15, 'the editor shows the new key');
  assert.equal(await page.$$eval('.timeline-key', (b) => b.length), 5);
  // Its time: typed; beyond its neighbour it is refused and nothing changes.
  await typeField(page, '#key-time', '1.5');
  assert.equal(await page.isVisible('#key-time-error'), false, 'the field is left: its message goes');
  await page.click('#key-time');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('1.5');
  await frame(page);
  assert.equal(await page.isVisible('#key-time-error'), true, 'a time past the next key is refused');
  assert.equal(await page.getAttribute('#key-time', 'aria-invalid'), 'true');
  assert.deepEqual(queryNumbers(await search(page), 'kt')[0], [0, 0.5, 1, 2.5, 4]);
  await page.keyboard.press('Control+A');
  await page.keyboard.type('0.25');
  await page.keyboard.press('Tab');
  await frame(page);
  query = await search(page);
  assert.deepEqual(queryNumbers(query, 'kt')[0], [0, 0.25, 1, 2.5, 4]);
  await page.click('#key-add');
  await frame(page); // (the buttons are enabled or disabled as the page paints)
  assert.equal(await page.isDisabled('#key-add'), true, 'six keys at most');
  for (let n = 6; n > 3; --n) {
    await page.click('#key-remove');
    await frame(page);
  }
  assert.equal(await page.$$eval('.timeline-key', (b) => b.length), 3);
  assert.equal(await page.isDisabled('#key-remove'), true, 'three keys at least');
  assert.equal(queryNumbers(await search(page), 'kt')[0].length, 3);
  quiet(seen);
  await page.close();
});

test('scrubbing on the timeline moves t; a link with a broken track says so and shows the default one', async () => {
  const { page, seen } = await open();
  const box = await page.$eval('.timeline-track', (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width };
  });
  await page.mouse.click(box.x + box.width * 0.8, box.y + 1);
  await frame(page);
  const t = Number(new URLSearchParams(await search(page)).get('t'));
  assert.ok(Math.abs(t - 0.8) < 0.01, `t after a click at 80 % of the timeline: ${t}`);
  quiet(seen);
  await page.close();
  const broken = await playground.open('?view=keys&kt=0,2,1,3&kq=1,0,0,0;1,0,0,0;1,0,0,0;1,0,0,0');
  assert.equal(await broken.page.isVisible('#url-error'), true);
  assert.match(await broken.page.textContent('#url-error'), /kt/);
  assert.deepEqual(queryNumbers(await search(broken.page), 'kt')[0], times);
  await broken.page.close();
});

test('Play runs over the track\'s time; the table follows', async () => {
  const { page, seen } = await open();
  const title = await page.textContent('#keys-at-title');
  await page.click('#play');
  await page.waitForSelector('#play[aria-pressed="true"]', { timeout: 2000 });
  await page.waitForTimeout(600);
  await page.click('#play');
  await page.waitForSelector('#play[aria-pressed="false"]', { timeout: 2000 });
  await frame(page);
  assert.notEqual(await page.textContent('#keys-at-title'), title, 'the time shown moved');
  // Paused, the table is exact again: quatkit's spline at the time the page's t stands for.
  const t = Number(new URLSearchParams(await search(page)).get('t'));
  const tr = track();
  closeQ((await values(page)).spline.q, motion.rotationSpline(tr.t, tr.q, 4 * t).rotation, 1e-14, `the spline at t = ${t}`);
  quiet(seen);
  await page.close();
});

test('the keyframe mode in French', async () => {
  const { page, seen } = await playground.open('?view=keys&lang=fr');
  assert.equal(await page.textContent('#keys-title'), 'Images clés');
  assert.equal(await page.$eval('#view-mode', (s) => s.selectedOptions[0].textContent), 'Images clés');
  assert.equal(await page.textContent('#key-add'), 'Ajouter une clé');
  assert.match(await page.textContent('#keys-at-title'), /^À 1,400 s|^À 1.400 s/);
  assert.equal(await page.textContent('#keys-values tr[data-method="spline"] th'), 'spline C²');
  assert.match(await page.getAttribute('#plot', 'aria-label'), /accélération angulaire/);
  assert.match(await page.textContent('.keys-values-card .hint'), /repère du corps/);
  await shot(page, 'keys-04-fr.png');
  quiet(seen);
  await page.close();
});
