// Issue 14, "the sheet, live": the panel that follows the reference sheet
// section by section, its substituted numbers and its counterexamples, the
// axis–angle editor's second description of q and −q, and the presets menu,
// in Chromium, driven by keyboard and pointer.  Every number the page shows
// is checked against the package computed here in Node from dist/ (imported
// directly) and, where the sheet gives a formula, against that formula
// written out here.  Screenshots: build/screenshots/40-*.png.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from '../../dist/index.js';
import { servedPlayground } from './support/served-playground.js';
import { frame, readQ, screenshot, assertQuiet, typeInto } from './support/page-reading.js';
import { contrast } from './support/contrast.js';
import { deg, axisAngle, difference, multiply, sheetMatrix } from './support/rotations.js';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { root } from '../../scripts/native.mjs';
import en from '../../web/i18n/en.js';
import fr from '../../web/i18n/fr.js';

let qk;
const playground = servedPlayground();
before(async () => {
  qk = await createQuatkit();
});

const comps = ['w', 'x', 'y', 'z'];
const query = (q) => comps.map((c) => q[c]).join(',');
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const closeQ = (a, b, tol, what) => assert.ok(difference(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
const asQ = ([w, x, y, z]) => ({ w, x, y, z });

/** Every slot of the panel: data-role → its exact value (data-value), and the quaternion rows (data-q). */
async function slots(page) {
  return page.$eval('#sheet-panel', (panel) => {
    const out = { values: {}, quats: {} };
    for (const el of panel.querySelectorAll('mn[data-role]')) out.values[el.dataset.role] = Number(el.dataset.value);
    for (const el of panel.querySelectorAll('[data-q]')) out.quats[el.dataset.role] = el.dataset.q === '' ? null : JSON.parse(el.dataset.q);
    return out;
  });
}
const shown = (page, role) => page.$eval(`#sheet-panel [data-role="${role}"]`, (el) => !el.hidden && el.closest('[hidden]') === null);
const slotQ = (s, role) => asQ(comps.map((c) => s.values[`${role}-${c}`]));
const applyMatrix = (m, v) => [0, 1, 2].map((r) => m[r] * v[0] + m[3 + r] * v[1] + m[6 + r] * v[2]);
const length = (v) => Math.hypot(...v);
/** v rotated by q/‖q‖, by the sheet's q v q⁻¹ written out here (Hamilton products of support/rotations.js). */
function sandwich(q, v) {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  const inv = { w: q.w / n2, x: -q.x / n2, y: -q.y / n2, z: -q.z / n2 };
  const r = multiply(multiply(q, { w: 0, x: v[0], y: v[1], z: v[2] }), inv);
  return [r.x, r.y, r.z];
}

/** Opens the panel from the keyboard: focus its summary, press Enter. */
async function openPanel(page) {
  await page.focus('#sheet-panel > summary');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await page.$eval('#sheet-panel', (d) => d.open), true, 'Enter on the summary opens the panel');
}

const q1Default = axisAngle([1, 0, 0], deg(30));
const q2Default = axisAngle([-1, 2, 1], deg(150));

test('the sheet, live: every substituted number is the package\'s, computed again in Node from dist/', async () => {
  const t = 0.35;
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}&t=${t}`);
  await openPanel(page);
  // v typed field by field (Tab between them).
  await page.click('#sheet-v-x');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('0.5');
  await page.keyboard.press('Tab');
  await page.keyboard.type('−2');
  await page.keyboard.press('Tab');
  await page.keyboard.type('1,25'); // a decimal comma, as the page accepts everywhere
  await page.keyboard.press('Tab');
  await frame(page);
  const v = [0.5, -2, 1.25];
  const q1 = await readQ(page, 'q1');
  const q2 = await readQ(page, 'q2');
  const s = await slots(page);

  // §1, §3
  closeQ(slotQ(s, 'notation-q'), q1, 0, '§1 q');
  closeQ(slotQ(s, 'add'), qk.add(q1, q2), 0, 'q₁ + q₂');
  closeQ(slotQ(s, 'add'), { w: q1.w + q2.w, x: q1.x + q2.x, y: q1.y + q2.y, z: q1.z + q2.z }, 1e-15, 'q₁ + q₂ by the sheet');
  assert.equal(s.values.dot, qk.dot(q1, q2));
  assert.equal(s.values.norm, qk.norm(q1));
  close(s.values.norm, Math.hypot(q1.w, q1.x, q1.y, q1.z), 1e-15, '‖q‖ by the sheet');
  comps.forEach((c) => assert.equal(s.values[`norm-${c}`], q1[c], `‖q‖'s ${c}`));
  closeQ(slotQ(s, 'inverse'), qk.inverse(q1), 0, 'q⁻¹');
  closeQ(slotQ(s, 'inverse-check'), { w: 1, x: 0, y: 0, z: 0 }, 1e-15, 'q⁻¹q');
  closeQ(slotQ(s, 'normalized'), qk.normalize(q1), 0, 'q/‖q‖');
  closeQ(slotQ(s, 'times-identity'), q1, 0, 'q [1, (0, 0, 0)] = q');
  closeQ(slotQ(s, 'product-inverse'), qk.inverse(qk.multiply(q1, q2)), 0, '(q₁q₂)⁻¹');
  closeQ(slotQ(s, 'inverses-product'), qk.multiply(qk.inverse(q2), qk.inverse(q1)), 0, 'q₂⁻¹q₁⁻¹');
  closeQ(slotQ(s, 'product-inverse'), slotQ(s, 'inverses-product'), 1e-15, '(q₁q₂)⁻¹ = q₂⁻¹q₁⁻¹');
  // the Hamilton product term by term: the sixteen products are aᵢbⱼ, each sum is multiply's component
  const rows = {
    w: [['w', 'w', 1], ['x', 'x', -1], ['y', 'y', -1], ['z', 'z', -1]],
    x: [['w', 'x', 1], ['x', 'w', 1], ['y', 'z', 1], ['z', 'y', -1]],
    y: [['w', 'y', 1], ['x', 'z', -1], ['y', 'w', 1], ['z', 'x', 1]],
    z: [['w', 'z', 1], ['x', 'y', 1], ['y', 'x', -1], ['z', 'w', 1]],
  };
  const product = qk.multiply(q1, q2);
  for (const c of comps) {
    let sum = 0;
    rows[c].forEach(([i, j, sign], k) => {
      close(s.values[`term-${c}-${k}`], q1[i] * q2[j], 0, `term ${c}${k}: ${i}₁${j}₂`); // (0 and −0 alike)
      sum += sign * q1[i] * q2[j];
    });
    assert.equal(s.values[`sum-${c}`], product[c], `sum ${c} is multiply's`);
    close(sum, product[c], 1e-15, `the terms add up to (q₁q₂)${c}`);
  }
  closeQ(slotQ(s, 'product'), multiply(q1, q2), 1e-15, 'q₁q₂ against the Hamilton product written here');

  // §4: q = Rot[θ, n]; the sheet's Rot[−θ, −n] is q; −q = Rot[360° − θ, −n]
  const theta = s.values['flip-theta'];
  const n = ['x', 'y', 'z'].map((c) => s.values[`flip-axis-${c}`]);
  closeQ(axisAngle(n, deg(theta)), q1, 1e-12, 'Rot[θ, n] as shown is q₁ (sign included)');
  close(s.values['flip-sheet-theta'], -theta, 1e-12, 'the sheet\'s −θ');
  closeQ(slotQ(s, 'flip-sheet-q'), q1, 1e-12, 'the sheet\'s "−q" = Rot[−θ, −n] is q itself');
  closeQ(axisAngle(n.map((x) => -x), deg(-theta)), q1, 1e-12, '… computed here too');
  assert.equal(await page.$eval('[data-role="flip-verdict"]', (el) => el.dataset.isQ), 'true');
  closeQ(slotQ(s, 'flip-neg'), qk.negate(q1), 0, '−q');
  close(s.values['flip-right-theta'], 360 - theta, 1e-9, '360° − θ');
  closeQ(slotQ(s, 'flip-right-q'), asQ(comps.map((c) => -q1[c])), 1e-12, 'Rot[360° − θ, −n] is −q');
  closeQ(axisAngle(n.map((x) => -x), deg(360 - theta)), asQ(comps.map((c) => -q1[c])), 1e-12, '… computed here too');

  // §5: v′ = q v q⁻¹, M_q v, composition
  const vp = slotQ(s, 'vprime');
  close(vp.w, 0, 1e-15, 'v′ is pure');
  const expected = sandwich(q1, v);
  ['x', 'y', 'z'].forEach((c, i) => close(vp[c], expected[i], 1e-14, `v′${c}`));
  const fast = qk.rotate(q1, v);
  ['x', 'y', 'z'].forEach((c) => assert.equal(s.values[`vfast-${c}`], fast[c], `M_q v ${c} is rotate's`));
  const mv = applyMatrix(sheetMatrix(q1), v);
  ['x', 'y', 'z'].forEach((c, i) => close(s.values[`vfast-${c}`], mv[i], 1e-14, `M_q v ${c} by the sheet's matrix`));
  const twice = sandwich(q2, sandwich(q1, v));
  const once = sandwich(multiply(q2, q1), v);
  const other = sandwich(multiply(q1, q2), v);
  ['x', 'y', 'z'].forEach((c, i) => {
    close(s.values[`compose-twice-${c}`], twice[i], 1e-14, `Rot_q₂(Rot_q₁(v)) ${c}`);
    close(s.values[`compose-once-${c}`], once[i], 1e-14, `Rot_q₂q₁(v) ${c}`);
    close(s.values[`compose-other-${c}`], other[i], 1e-14, `Rot_q₁q₂(v) ${c}`);
  });
  assert.ok(length(twice.map((x, i) => x - other[i])) > 0.1, 'the other order is another vector (the example does not commute)');
  assert.equal(await page.$eval('[data-role="compose-verdict"]', (el) => el.dataset.commute), 'false');

  // §6: M_q from w, x, y, z
  const m3 = qk.toMat3(q1);
  const sheetM = sheetMatrix(q1);
  for (let r = 0; r < 3; ++r) {
    for (let c = 0; c < 3; ++c) {
      assert.equal(s.values[`mq-${r}${c}`], m3[c * 3 + r], `M_q(${r}, ${c}) is toMat3's`);
      close(s.values[`mq-${r}${c}`], sheetM[c * 3 + r], 1e-15, `M_q(${r}, ${c}) by the sheet`);
    }
  }
  for (let i = 0; i < 9; ++i) assert.equal(s.values[`entry-${i}-value`], m3[i], `entry ${i}`);
  // the substituted letters of entry (0, 0) = 1 − 2y² − 2z²: y then z
  assert.equal(s.values['entry-0-0'], q1.y);
  assert.equal(s.values['entry-0-1'], q1.z);

  // §7: the sheet's slerp as written, at the current t
  const dot = qk.dot(q1, q2);
  const th = Math.acos(dot);
  const a = Math.sin((1 - t) * th) / Math.sin(th);
  const b = Math.sin(t * th) / Math.sin(th);
  assert.equal(s.values['slerp-dot'], dot);
  // (Math.acos and Math.sin of the browser and of Node may differ in the last bit)
  const rel = (x, y, what) => close(x, y, 4e-16 * Math.abs(y), what);
  rel(s.values['slerp-theta'], th, 'θ = acos(q₁·q₂)');
  rel(s.values['slerp-a'], a, 'sin((1 − t)θ)/sin θ');
  rel(s.values['slerp-b'], b, 'sin(tθ)/sin θ');
  assert.equal(s.values['slerp-t1'], t);
  const slerp = qk.slerp(q1, q2, t, 'as_given');
  closeQ(slotQ(s, 'slerp-package'), slerp, 0, 'quatkit\'s slerp');
  closeQ(slotQ(s, 'slerp-combined'), slerp, 1e-14, 'the weighted sum a q₁ + b q₂ equals quatkit\'s slerp');
  assert.ok(s.values['slerp-error'] <= 1e-14, `difference ${s.values['slerp-error']}`);
  for (const role of ['slerp-nan', 'slerp-sin-zero', 'slerp-long']) assert.equal(await shown(page, role), false, `${role} hidden: q₁·q₂ = ${dot} > 0, well inside`);

  // note 8 for a unit q: no stretch, and both badges agree
  close(s.values['note8-across'], 1, 1e-14, 'unit q: lengths kept across the axis');
  close(s.values['note8-along'], 1, 1e-14, 'and along it');
  assert.equal(await shown(page, 'note8-fooled'), false);

  // the numbers follow t (the slider, from the keyboard) and nothing else is rewritten
  const before = await slots(page);
  await page.focus('#t-range');
  await page.keyboard.press('End');
  await frame(page);
  const after = await slots(page);
  assert.equal(after.values['slerp-t1'], 1);
  closeQ(slotQ(after, 'slerp-package'), qk.slerp(q1, q2, 1, 'as_given'), 0, 'slerp at t = 1');
  for (const role of Object.keys(before.values)) if (!role.startsWith('slerp-')) assert.equal(after.values[role], before.values[role], `${role} unchanged by t`);
  await page.$eval('#sheet', (el) => el.scrollIntoView());
  await page.locator('#sheet').screenshot({ path: screenshotPath('40-sheet-live.png') });
  assertQuiet(seen);
  await page.close();
});

/** build/screenshots/<name> (the folder created), for a screenshot of one element. */
function screenshotPath(name) {
  const dir = path.join(root, 'build', 'screenshots');
  mkdirSync(dir, { recursive: true });
  return path.join(dir, name);
}

test('§7\'s counterexamples, live: q₂ = q₁ (0/0), q₂ = −q₁ (sin θ ≈ 0), and the long way when q₁·q₂ < 0', async () => {
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}&t=0.35`);
  await openPanel(page);
  // Both the identity, from the presets menu (keyboard: Home selects the first preset).
  await page.focus('#preset');
  await page.keyboard.press('Home');
  await page.focus('#preset-q1');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab'); // to "Set q₂"
  await page.keyboard.press('Enter');
  await frame(page);
  closeQ(await readQ(page, 'q1'), { w: 1, x: 0, y: 0, z: 0 }, 0, 'q₁ identity');
  closeQ(await readQ(page, 'q2'), { w: 1, x: 0, y: 0, z: 0 }, 0, 'q₂ identity');
  let s = await slots(page);
  assert.equal(s.values['slerp-dot'], 1);
  assert.ok(Number.isNaN(s.values['slerp-a']) && Number.isNaN(s.values['slerp-b']), 'the sheet\'s coefficients are 0/0');
  assert.ok(Number.isNaN(Math.sin(0.65 * Math.acos(1)) / Math.sin(Math.acos(1))), 'as they are in Node');
  assert.equal(await shown(page, 'slerp-nan'), true, 'the panel says the formula breaks');
  closeQ(slotQ(s, 'slerp-package'), qk.slerp(qk.identity(), qk.identity(), 0.35, 'as_given'), 0, 'quatkit\'s slerp is defined');
  await page.$eval('#sheet', (el) => el.scrollIntoView());
  await page.locator('[data-section="slerp"]').screenshot({ path: screenshotPath('40-sheet-slerp-zero.png') });

  // q₂ = q₁ = (1, 2, 3, 4)/‖·‖, typed into q₁'s text field: q₁·q₁ rounds just below 1, θ = acos(…) is rounding,
  // the coefficients survive; the panel says so, with quatkit's accurate θ (0) beside the sheet's.
  await typeInto(page, '#q1-text', '[1, 2, 3, 4]');
  await page.click('#sheet-try-equal');
  await frame(page);
  const u = await readQ(page, 'q1');
  closeQ(await readQ(page, 'q2'), u, 0, 'q₂ = q₁');
  const dotUU = qk.dot(u, u);
  assert.ok(dotUU < 1, `rounded below 1 (${dotUU})`);
  assert.equal(await shown(page, 'slerp-sin-small'), true, 'the near-zero note');
  assert.equal(await shown(page, 'slerp-nan'), false);
  const smallText = await page.$eval('[data-role="slerp-sin-small"]', (el) => el.textContent);
  const sheetTheta = Math.acos(dotUU);
  assert.ok(smallText.includes(`θ = acos(q₁ · q₂) = ${sheetTheta.toExponential(1).replace('e-', ' × 10⁻').replace(/⁻(\d+)/, (m, d) => '⁻' + [...d].map((c) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[c]).join(''))} rad`), smallText);
  assert.ok(smallText.includes(': 0 rad)'), `quatkit's θ is 0: ${smallText}`);
  assert.equal(qk.angularDistance(u, u), 0);

  // q₂ = −q₁ (the pointer on the panel's button), from a non-trivial q₁.
  await page.click('#preset');
  await page.selectOption('#preset', 'oblique120');
  await page.click('#preset-q1');
  await page.click('#sheet-try-opposite');
  await frame(page);
  const q1 = await readQ(page, 'q1');
  closeQ(await readQ(page, 'q2'), qk.negate(q1), 0, 'q₂ = −q₁');
  s = await slots(page);
  const th = Math.acos(qk.dot(q1, qk.negate(q1)));
  assert.equal(s.values['slerp-theta'], th); // π
  const a = Math.sin((1 - 0.35) * th) / Math.sin(th);
  close(s.values['slerp-a'], a, 1e-15 * Math.abs(a), 'the sheet\'s coefficient');
  assert.ok(Math.abs(a) > 1e6, `a huge coefficient: ${a}`);
  assert.equal(await shown(page, 'slerp-sin-zero'), true, 'the panel says it divides by sin θ ≈ 0');
  const combined = slotQ(s, 'slerp-combined');
  const slerp = qk.slerp(q1, qk.negate(q1), 0.35, 'as_given');
  closeQ(slotQ(s, 'slerp-package'), slerp, 0, 'quatkit\'s slerp');
  close(qk.norm(slerp), 1, 1e-15, 'quatkit\'s slerp is unit');
  assert.ok(s.values['slerp-error'] > 1e-3, `the sheet's combination is off the path: ${JSON.stringify(combined)}`);
  await page.locator('[data-section="slerp"]').screenshot({ path: screenshotPath('40-sheet-slerp-antipodal.png') });

  // Back to the defaults (undo, Ctrl+Z, six times: q₂ = −q₁, the oblique q₁, q₂ = q₁, q₁ typed, both identities), then the long way.
  for (let i = 0; i < 6; ++i) await page.keyboard.press('Control+Z');
  await frame(page);
  closeQ(await readQ(page, 'q1'), q1Default, 1e-15, 'q₁ undone to the start');
  closeQ(await readQ(page, 'q2'), q2Default, 1e-15, 'q₂ undone to the start');
  await page.focus('#sheet-try-long');
  await page.keyboard.press('Enter');
  await frame(page);
  const p1 = await readQ(page, 'q1');
  const p2 = await readQ(page, 'q2');
  s = await slots(page);
  const d = qk.dot(p1, p2);
  assert.ok(d < 0, `flipped: q₁·q₂ = ${d}`);
  assert.equal(await shown(page, 'slerp-long'), true, 'the long way is said');
  const note = await page.$eval('[data-role="slerp-long"]', (el) => el.textContent);
  const two = (2 * Math.acos(d) * 180) / Math.PI;
  assert.ok(note.includes(two.toFixed(2)), `2θ = ${two.toFixed(2)}° in "${note}"`);
  assert.ok(note.includes((360 - two).toFixed(2)), 'and the short way');
  closeQ(slotQ(s, 'slerp-combined'), qk.slerp(p1, p2, 0.35, 'as_given'), 1e-13, 'the formula is right here, the long way');
  assertQuiet(seen);
  await page.close();
});

test('note 8: s = 0.9 with ‖q‖ = 1.249 stretches — the factor is the package\'s, the sheet\'s criterion is fooled; fixed by q/‖q‖', async () => {
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}`);
  await openPanel(page);
  await page.click('#sheet-try-note8');
  await frame(page);
  const q = await readQ(page, 'q1');
  closeQ(q, { w: 0.9, x: 0.5, y: 0.5, z: 0.5 }, 0, 'the counterexample');
  assert.equal(await page.$eval('#keep-normalized', (el) => el.checked), false, 'keep normalized turned off');
  close(Math.hypot(0.9, 0.5, 0.5, 0.5), 1.249, 5e-4, '‖q‖ ≈ 1.249');
  const s = await slots(page);
  assert.equal(s.values['note8-s'], 0.9);
  assert.equal(s.values['note8-norm'], qk.norm(q));
  // The stretch across the axis (1, 1, 1), by the sheet's M_q written here: u = (1, −1, 0).
  const u = [1, -1, 0];
  const factor = length(applyMatrix(sheetMatrix(q), u)) / length(u);
  close(s.values['note8-across'], factor, 1e-14, 'stretch factor');
  assert.ok(factor > 1.6, `stretched (${factor})`);
  const r = qk.rotate(q, u);
  close(s.values['note8-across'], length([r.x, r.y, r.z]) / length(u), 1e-15, 'and by the package\'s rotate in Node');
  close(s.values['note8-along'], length(applyMatrix(sheetMatrix(q), [1, 1, 1])) / Math.sqrt(3), 1e-14, 'along the axis');
  assert.equal(await shown(page, 'note8-fooled'), true, 'the panel says the criterion is fooled');
  const fooled = await page.$eval('[data-role="note8-fooled"]', (el) => el.textContent);
  assert.ok(fooled.includes(factor.toFixed(4)), fooled);
  await page.locator('[data-section="note8"]').screenshot({ path: screenshotPath('40-sheet-note8.png') });
  // the editor's own readout agrees: not unit
  assert.equal(await page.$eval('#q1-readout', (el) => el.dataset.unit), 'false');
  // Fixed, by the keyboard.
  await page.focus('#sheet-fix-note8');
  await page.keyboard.press('Enter');
  await frame(page);
  const fixed = await readQ(page, 'q1');
  close(Math.hypot(fixed.w, fixed.x, fixed.y, fixed.z), 1, 1e-15, 'unit again');
  closeQ(fixed, qk.normalize(q), 1e-15, 'q/‖q‖: the same rotation');
  const s2 = await slots(page);
  close(s2.values['note8-across'], 1, 1e-14, 'no stretch');
  assert.equal(await shown(page, 'note8-fooled'), false);
  // Undo brings the counterexample back (one step), and again restores keep-normalized with q₁.
  await page.keyboard.press('Control+Z');
  await frame(page);
  closeQ(await readQ(page, 'q1'), q, 0, 'undone');
  await page.keyboard.press('Control+Z');
  await frame(page);
  closeQ(await readQ(page, 'q1'), q1Default, 1e-15, 'back to the start');
  assert.equal(await page.$eval('#keep-normalized', (el) => el.checked), true, 'keep normalized back on, in the same step');
  assertQuiet(seen);
  await page.close();
});

test('§4 in the axis–angle editor: the second description of q and of −q, checked by the package, following q', async () => {
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}`);
  const read = (k) => page.$eval(`#${k}-axis-alt`, (el) => ({ same: JSON.parse(el.dataset.same), negated: JSON.parse(el.dataset.negated), text: el.textContent }));
  for (const k of ['q1', 'q2']) {
    const q = await readQ(page, k);
    const alt = await read(k);
    closeQ(asQ(alt.same), q, 1e-12, `${k}: Rot[−θ, −n] is q`);
    closeQ(asQ(alt.negated), qk.negate(q), 1e-12, `${k}: Rot[360° − θ, −n] is −q`);
  }
  // q₁ = 30° about x: q = Rot[−30°, (−1, 0, 0)], −q = Rot[330°, (−1, 0, 0)] = Rot[−330°, (1, 0, 0)]
  const text = (await read('q1')).text;
  for (const part of ['Rot[−30°, (−1, 0, 0)]', 'Rot[330°, (−1, 0, 0)]', 'Rot[−330°, (1, 0, 0)]']) assert.ok(text.includes(part), `${part} in "${text}"`);
  // Typing a new angle (Tab into the editor's fields, as a person does): the readout follows.
  await typeInto(page, '#q1-angle', '200');
  const q = await readQ(page, 'q1');
  closeQ(q, axisAngle([1, 0, 0], deg(200)), 1e-15, 'q₁ = 200° about x');
  const alt = await read('q1');
  closeQ(asQ(alt.negated), asQ(comps.map((c) => -q[c])), 1e-12, 'its −q');
  assert.ok(alt.text.includes('Rot[160°, (−1, 0, 0)]'), alt.text);
  // −q by the editor's button: the descriptions swap.
  await page.click('#editor-q1 [data-slot="negate"]');
  await frame(page);
  const neg = await read('q1');
  closeQ(asQ(neg.same), asQ(comps.map((c) => -q[c])), 1e-12, 'after −q, "q" is the old −q');
  // French, from the language menu (keyboard)
  await page.focus('#lang');
  await page.selectOption('#lang', 'fr');
  await frame(page);
  const frText = (await read('q1')).text;
  assert.ok(frText.startsWith('Aussi q = Rot['), frText);
  assert.ok(frText.includes('(le « −q » du § 4 de la feuille)'), frText);
  await page.locator('#editor-q1 fieldset.axis-angle').screenshot({ path: screenshotPath('40-axis-angle-two-descriptions-fr.png') });
  assertQuiet(seen);
  await page.close();
});

test('presets: each sets q₁ or q₂ through the editor and the history; gimbal lock in the chosen sequence', async () => {
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}`);
  const expect = {
    identity: { w: 1, x: 0, y: 0, z: 0 },
    x90: axisAngle([1, 0, 0], deg(90)),
    y90: axisAngle([0, 1, 0], deg(90)),
    z90: axisAngle([0, 0, 1], deg(90)),
    x180: axisAngle([1, 0, 0], deg(180)),
    y180: axisAngle([0, 1, 0], deg(180)),
    z180: axisAngle([0, 0, 1], deg(180)),
    oblique120: axisAngle([1, 1, 1], deg(120)),
  };
  // By keyboard: the menu, arrow keys, then "Set q₂".
  await page.focus('#preset');
  await page.keyboard.press('Home');
  const ids = await page.$$eval('#preset option', (os) => os.map((o) => o.value));
  for (const [i, id] of ids.entries()) {
    if (!(id in expect)) continue;
    await page.selectOption('#preset', id);
    await page.click('#preset-q2');
    await frame(page);
    closeQ(await readQ(page, 'q2'), expect[id], 1e-15, `preset ${id} (${i})`);
  }
  // The gimbal-lock pose of ZYX: the middle angle 90°, and the editor says so.
  await page.selectOption('#preset', 'gimbalLock');
  await page.focus('#preset-q1');
  await page.keyboard.press('Enter');
  await frame(page);
  const lockText = await page.$eval('#preset option[value="gimbalLock"]', (o) => o.textContent);
  assert.equal(lockText, en.preset_gimbalLock.replace('{seq}', 'ZYX').replace('{angle}', '90'));
  assert.equal(await page.$eval('#editor-q1 [data-slot="gimbal"]', (el) => el.hidden), false, 'the editor shows gimbal lock');
  const e = qk.toEuler(await readQ(page, 'q1'), 'ZYX');
  close(e.angles[1], Math.PI / 2, 1e-7, 'pitch 90°');
  await screenshot(page, '40-presets-gimbal.png');
  // A proper Euler sequence (ZXZ) locks at 0.
  await page.selectOption('#euler-seq', 'ZXZ');
  await frame(page);
  assert.equal(await page.$eval('#preset option[value="gimbalLock"]', (o) => o.textContent), en.preset_gimbalLock.replace('{seq}', 'ZXZ').replace('{angle}', '0'));
  // Undo walks back through the presets one by one.
  await page.keyboard.press('Control+Z'); // the sequence
  await page.keyboard.press('Control+Z'); // the gimbal preset
  await frame(page);
  closeQ(await readQ(page, 'q1'), q1Default, 1e-15, 'q₁ back');
  await page.keyboard.press('Control+Z');
  await frame(page);
  closeQ(await readQ(page, 'q2'), expect.z180, 1e-15, 'q₂ one preset back');
  assertQuiet(seen);
  await page.close();
});

test('the panel in French and in English, and it costs nothing while closed or while nothing it shows changes', async () => {
  const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}&lang=fr&t=0.2`);
  // Closed: playing the animation writes nothing in the panel.
  const mutations = () => page.evaluate(() => window.__sheetMutations);
  await page.evaluate(() => {
    window.__sheetMutations = 0;
    new MutationObserver((list) => (window.__sheetMutations += list.length)).observe(document.getElementById('sheet'), { subtree: true, childList: true, characterData: true, attributes: true });
  });
  await page.click('#play');
  await page.waitForTimeout(400);
  await page.click('#play');
  await frame(page);
  assert.equal(await mutations(), 0, 'nothing written in the closed panel');
  await openPanel(page);
  assert.equal(await page.$eval('#sheet-title', (el) => el.textContent), fr.sheetTitle);
  assert.equal(await page.$eval('[data-role="flip-verdict"]', (el) => el.textContent), fr.sheetFlipIsQ);
  assert.equal(await page.$eval('[data-section="note8"] h3', (el) => el.textContent), fr.sheetNote8Title);
  await page.$eval('#sheet', (el) => el.scrollIntoView());
  await page.locator('#sheet').screenshot({ path: screenshotPath('40-sheet-live-fr.png') });
  // Open, with nothing changing: no writes at all.
  await page.evaluate(() => (window.__sheetMutations = 0));
  await page.waitForTimeout(300);
  assert.equal(await mutations(), 0, 'nothing rewritten while nothing changes');
  // Playing: only §7's numbers change (t), and only in its section.
  await page.evaluate(() => {
    window.__outside = 0;
    new MutationObserver((list) => {
      for (const r of list) if (!r.target.parentElement?.closest('[data-section="slerp"]') && !r.target.closest?.('[data-section="slerp"]')) window.__outside += 1;
    }).observe(document.getElementById('sheet'), { subtree: true, childList: true, characterData: true, attributes: true });
  });
  await page.click('#play');
  await page.waitForTimeout(600);
  await page.click('#play');
  await frame(page);
  assert.equal(await page.evaluate(() => window.__outside), 0, 'no write outside §7 while t moves');
  // English again, from the menu: every text of the panel follows.
  await page.selectOption('#lang', 'en');
  await frame(page);
  assert.equal(await page.$eval('#sheet-title', (el) => el.textContent), en.sheetTitle);
  assert.equal(await page.$eval('[data-role="flip-verdict"]', (el) => el.textContent), en.sheetFlipIsQ);
  const readyMs = Number(await page.$eval('body', (b) => b.dataset.readyMs));
  console.log(`# page ready ${readyMs} ms after navigation start (with the sheet panel)`);
  assert.ok(readyMs < 3000, `ready (${readyMs} ms; under a second on an idle machine)`);
  assertQuiet(seen);
  await page.close();
});

test('the panel with extreme quaternions (huge, tiny, a half-turn): every slot written, refusals shown as NaN, no exception', async () => {
  // with a unit u across each one's axis (any such u: M_q scales them all by the same factor)
  const cases = [
    [{ w: 1e50, x: 1e50, y: 0, z: 0 }, [0, 0.6, 0.8]],
    [{ w: 1e-200, x: 0, y: 3e-200, z: 0 }, [0.8, 0, -0.6]],
    [{ w: 0, x: 0, y: 0, z: 1 }, [1, 0, 0]],
  ];
  for (const [q, u] of cases) {
    const { page, seen } = await playground.open(`?q1=${encodeURIComponent(query(q))}&q2=${encodeURIComponent(query(q))}&norm=0`);
    await openPanel(page);
    const s = await slots(page);
    closeQ(slotQ(s, 'notation-q'), q, 0, 'q as given');
    // M_q = ‖q‖²R + (1 − ‖q‖²)I: the package's toMat3, whatever the scale
    const m3 = qk.toMat3(q);
    for (let i = 0; i < 9; ++i) assert.equal(s.values[`entry-${i}-value`], m3[i]);
    // quatkit's slerp of q with itself is q/‖q‖; the sheet's formula: its dot overflows or underflows past 1
    closeQ(slotQ(s, 'slerp-package'), qk.normalize(q), 1e-15, 'slerp(q, q, t)');
    // (q₁q₂)⁻¹: where quatkit refuses it (‖q₁q₂‖² underflows to 0 for the tiny q) the panel shows NaN, not a made-up value
    let inverse = null;
    try {
      inverse = qk.inverse(qk.multiply(q, q));
    } catch (error) {
      assert.equal(error.name, 'QuatkitError');
    }
    const shownInverse = slotQ(s, 'product-inverse');
    if (inverse === null) assert.ok(comps.every((c) => Number.isNaN(shownInverse[c])), `refused: ${JSON.stringify(shownInverse)}`);
    else closeQ(shownInverse, inverse, 0, '(q₁q₂)⁻¹');
    const across = length(applyMatrix(sheetMatrix(q), u)) / length(u);
    close(s.values['note8-across'], across, 1e-12 * across, 'the stretch across the axis, by the sheet\'s M_q written here');
    assertQuiet(seen);
    await page.close();
  }
});

test('the panel in the dark theme and the light one: numbers, text, notes and the tour readable (4.5:1)', async () => {
  for (const scheme of ['dark', 'light']) {
    const { page, seen } = await playground.open(`?q1=${query(q1Default)}&q2=${query(q2Default)}`);
    await page.emulateMedia({ colorScheme: scheme });
    await openPanel(page);
    await page.click('#sheet-try-note8'); // the "fooled" note shows
    await page.click('#tour-start');
    await frame(page);
    const pairs = await page.evaluate(() => {
      const style = (sel) => getComputedStyle(document.querySelector(sel));
      const card = style('#sheet').backgroundColor;
      return [
        ['numbers', style('#sheet [data-role="notation-q-w"]').color, card],
        ['formula', style('#sheet math mi').color, card],
        ['hints', style('#sheet .hint').color, card],
        ['where the sheet is wrong', style('#sheet .note.wrong').color, style('#sheet .note.wrong').backgroundColor],
        ['a note', style('#sheet [data-role="note8-fooled"]').color, style('#sheet [data-role="note8-fooled"]').backgroundColor],
        ['the tour', style('#tour-text').color, style('#tour').backgroundColor],
        ['the tour\'s status', style('#tour-status').color, style('#tour').backgroundColor],
      ];
    });
    for (const [what, fg, bg] of pairs) assert.ok(contrast(fg, bg) >= 4.5, `${scheme}, ${what}: ${fg} on ${bg} is ${contrast(fg, bg).toFixed(2)}:1`);
    if (scheme === 'dark') {
      await page.$eval('#sheet', (el) => el.scrollIntoView());
      await page.locator('#sheet').screenshot({ path: screenshotPath('40-sheet-dark.png') });
    }
    assertQuiet(seen);
    await page.close();
  }
});
