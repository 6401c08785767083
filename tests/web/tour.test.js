// Issue 14, "a guided tour": seven steps through the sheet with the page's
// own controls, in Chromium, by keyboard alone — the tour opened with Enter,
// each step's control reached with "Take me there", the state made with keys
// typed into the page's fields, Next and Back found with Tab, Esc to leave.
// Each step must say "not yet" before the user acts and "done" after, and
// the state it accepted is checked here against quaternions computed in
// Node (support/rotations.js and the package from dist/).  Screenshots:
// build/screenshots/40-tour-*.png.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from '../../dist/index.js';
import { servedPlayground } from './support/served-playground.js';
import { frame, readQ, screenshot, assertQuiet } from './support/page-reading.js';
import { deg, axisAngle, difference, multiply } from './support/rotations.js';
import en from '../../web/i18n/en.js';
import fr from '../../web/i18n/fr.js';

let qk;
const playground = servedPlayground();
before(async () => {
  qk = await createQuatkit();
});

const closeQ = (a, b, tol, what) => assert.ok(difference(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
const active = (page) => page.evaluate(() => document.activeElement?.id ?? '');
const tour = (page) => page.$eval('#tour', (el) => ({ hidden: el.hidden, step: el.dataset.step, done: el.dataset.done === 'true', title: el.querySelector('#tour-title').textContent, text: el.querySelector('#tour-text').textContent, status: el.querySelector('#tour-status').textContent }));

/** Tab (at most 12 times) until the element with `id` has the focus. */
async function tabTo(page, id) {
  for (let i = 0; i < 12; ++i) {
    if ((await active(page)) === id) return;
    await page.keyboard.press('Tab');
  }
  assert.equal(await active(page), id, `reached #${id} with Tab`);
}
/** Back to the tour (Alt+Shift+T), then Tab to Next and press Enter. */
async function next(page) {
  await page.keyboard.press('Alt+Shift+T');
  assert.equal(await active(page), 'tour-title', 'Alt+Shift+T brings the focus back to the tour');
  await tabTo(page, 'tour-next');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await active(page), 'tour-title', 'a new step takes the focus to its title');
}
/** "Take me there": the step's control gets the focus. */
async function goThere(page, expectedId) {
  await tabTo(page, 'tour-go');
  await page.keyboard.press('Enter');
  await frame(page);
  if (expectedId) assert.equal(await active(page), expectedId, `the step's control #${expectedId} has the focus`);
}
async function stepIs(page, id, dict, done) {
  await frame(page);
  const s = await tour(page);
  assert.equal(s.step, id);
  assert.equal(s.title, dict[`tour_${id}_title`]);
  assert.equal(s.text, dict[`tour_${id}_text`]);
  assert.equal(s.done, done, `step ${id} ${done ? 'done' : 'not yet'}`);
  assert.equal(s.status, dict[done ? 'tourDone' : 'tourNotYet']);
}
const typeHere = async (page, text) => {
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
};

test('the tour, by keyboard alone: seven steps, each done by the page\'s own controls and checked on the state', async () => {
  const { page, seen } = await playground.open('');
  assert.equal((await tour(page)).hidden, true, 'optional: closed until asked for');
  await page.focus('#tour-start');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await active(page), 'tour-title');
  assert.equal(await page.$eval('#tour-counter', (el) => el.textContent), en.tourCounter.replace('{i}', '1').replace('{n}', '7'));

  // 1. q₁ from an axis and an angle: (0, 0, 1), 90°.
  await stepIs(page, 'build', en, false);
  await goThere(page, 'q1-axis-x');
  await typeHere(page, '0');
  await page.keyboard.press('Tab');
  await typeHere(page, '0');
  await page.keyboard.press('Tab');
  await typeHere(page, '1');
  await page.focus('#q1-angle'); // (the slider sits between the axis and the angle's field)
  await typeHere(page, '90');
  await page.keyboard.press('Enter');
  await stepIs(page, 'build', en, true);
  closeQ(await readQ(page, 'q1'), axisAngle([0, 0, 1], deg(90)), 1e-15, 'q₁ = quarter turn about z');
  await screenshot(page, '40-tour-step1.png');
  // Back exists but is disabled on the first step; Next moves on.
  assert.equal(await page.$eval('#tour-back', (b) => b.disabled), true);
  await next(page);

  // 2. a vector v that q₁ turns onto +y, typed into the sheet panel (opened by the step).
  await stepIs(page, 'rotate', en, false);
  await goThere(page, 'sheet-v-x');
  assert.equal(await page.$eval('#sheet-panel', (d) => d.open), true, 'the step opened the panel');
  await typeHere(page, '2');
  await page.keyboard.press('Tab');
  await typeHere(page, '0');
  await page.keyboard.press('Tab');
  await typeHere(page, '0');
  await stepIs(page, 'rotate', en, true);
  const vprime = await page.$eval('[data-role="vprime"]', (el) => JSON.parse(el.dataset.q));
  const q1 = await readQ(page, 'q1');
  const expected = multiply(multiply(q1, { w: 0, x: 2, y: 0, z: 0 }), { w: q1.w, x: -q1.x, y: -q1.y, z: -q1.z });
  closeQ({ w: vprime[0], x: vprime[1], y: vprime[2], z: vprime[3] }, expected, 1e-15, 'v′ = q v q⁻¹ = (0, 2, 0)');
  // Back returns to step 1 (still done: the state is still right), Next again.
  await page.keyboard.press('Alt+Shift+T');
  await tabTo(page, 'tour-back');
  await page.keyboard.press('Enter');
  await stepIs(page, 'build', en, true);
  await next(page);
  await stepIs(page, 'rotate', en, true);
  await next(page);

  // 3. compose both ways: q₂ = 90° about x from the presets menu (arrow keys), then "Set q₂".
  await stepIs(page, 'compose', en, false);
  await goThere(page, 'preset');
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowDown'); // identity → 90° about x
  assert.equal(await page.$eval('#preset', (s) => s.value), 'x90');
  await tabTo(page, 'preset-q2');
  await page.keyboard.press('Enter');
  await stepIs(page, 'compose', en, true);
  const q2 = await readQ(page, 'q2');
  closeQ(q2, axisAngle([1, 0, 0], deg(90)), 1e-15, 'q₂');
  assert.ok(difference(multiply(q1, q2), multiply(q2, q1)) > 0.1, 'q₁q₂ ≠ q₂q₁ (computed here)');
  assert.equal(await page.$eval('[data-role="compose-verdict"]', (el) => el.dataset.commute), 'false');
  await next(page);

  // 4. flip q₂ to −q₂ with its own button.
  await stepIs(page, 'flip', en, false);
  await goThere(page);
  assert.equal(await page.evaluate(() => document.activeElement === document.querySelector('#editor-q2 [data-slot="negate"]')), true, 'q₂\'s −q button has the focus');
  await page.keyboard.press('Enter');
  await stepIs(page, 'flip', en, true);
  closeQ(await readQ(page, 'q2'), { w: -q2.w, x: -q2.x, y: -q2.y, z: -q2.z }, 0, '−q₂');
  await next(page);

  // 5. slerp against lerp: lerp in the view (arrow keys in the menu), t = 0.5 typed.
  await stepIs(page, 'slerp', en, false);
  await goThere(page, 'subject');
  await page.keyboard.press('ArrowDown'); // slerp → nlerp
  await page.keyboard.press('ArrowDown'); // → lerp
  assert.equal(await page.$eval('#subject', (s) => s.value), 'lerp');
  await stepIs(page, 'slerp', en, false); // t is still 0.35
  await page.focus('#t-number');
  await typeHere(page, '0.5');
  await page.keyboard.press('Enter');
  await stepIs(page, 'slerp', en, true);
  await screenshot(page, '40-tour-step5.png');
  await next(page);

  // 6. break note 8 with the panel's counterexample button.
  await stepIs(page, 'break', en, false);
  await goThere(page, 'sheet-try-note8');
  await page.keyboard.press('Enter');
  await stepIs(page, 'break', en, true);
  const broken = await readQ(page, 'q1');
  closeQ(broken, { w: 0.9, x: 0.5, y: 0.5, z: 0.5 }, 0, 'the counterexample');
  await next(page);

  // 7. fix it: Normalize q₁.
  await stepIs(page, 'fix', en, false);
  await goThere(page);
  await page.keyboard.press('Enter');
  await stepIs(page, 'fix', en, true);
  const fixed = await readQ(page, 'q1');
  closeQ(fixed, qk.normalize(broken), 1e-15, 'q₁ = q/‖q‖');
  await screenshot(page, '40-tour-step7.png');
  // Finish closes the tour and gives the focus back to its button.
  await page.keyboard.press('Alt+Shift+T');
  await tabTo(page, 'tour-next');
  assert.equal(await page.$eval('#tour-next', (b) => b.textContent), en.tourFinish);
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal((await tour(page)).hidden, true);
  assert.equal(await active(page), 'tour-start');
  assertQuiet(seen);
  await page.close();
});

test('the tour in French; Esc leaves it from any step, from the page\'s fields too', async () => {
  const { page, seen } = await playground.open('?lang=fr');
  assert.equal(await page.$eval('#tour-start', (b) => b.textContent), fr.tourStart);
  await page.focus('#tour-start');
  await page.keyboard.press('Enter');
  await stepIs(page, 'build', fr, false);
  // Every step can be reached with Next, in French, and says "not yet" on this fresh page
  // (the defaults are none of the states the steps ask for).
  const ids = ['build', 'rotate', 'compose', 'flip', 'slerp', 'break', 'fix'];
  for (const [i, id] of ids.entries()) {
    await frame(page);
    const s = await tour(page);
    assert.equal(s.step, id);
    assert.equal(s.title, fr[`tour_${id}_title`]);
    assert.equal(await page.$eval('#tour-counter', (el) => el.textContent), fr.tourCounter.replace('{i}', String(i + 1)).replace('{n}', '7'));
    assert.equal(s.done, false, `${id}: not done on a fresh page (nothing was stretched, so nothing was fixed)`);
    if (i === 3) await screenshot(page, '40-tour-fr.png');
    if (i < ids.length - 1) await next(page);
  }
  // Esc from a field of the page: the tour closes, the focus returns to its button.
  await goThere(page);
  await page.keyboard.press('Escape');
  await frame(page);
  assert.equal((await tour(page)).hidden, true, 'Esc left the tour');
  assert.equal(await active(page), 'tour-start');
  // Opened again, it starts over; Esc on the tour itself closes it too.
  await page.keyboard.press('Enter');
  await stepIs(page, 'build', fr, false);
  await page.keyboard.press('Escape');
  assert.equal((await tour(page)).hidden, true);
  // The language switched while the tour is open: the step follows.
  await page.keyboard.press('Enter');
  await page.selectOption('#lang', 'en');
  await stepIs(page, 'build', en, false);
  assertQuiet(seen);
  await page.close();
});
