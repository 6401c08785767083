// The rigid-motion mode (issue 13), in real Chromium: chosen from the header
// by the keyboard, translations typed field by field beside the two rotation
// editors, t typed, the skinning demo's twist and bend typed and stepped by
// the keyboard.  What the page prints is checked against quatkit computed
// here in Node from dist/ (quatkit/rigid's sclerp and toScrew, quatkit's slerp), against lerp, cross products and
// the candy-wrapper radius r |cos(θ/2)| written out here — never against the
// page's own numbers.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import * as rigid from 'quatkit/rigid';
import { servedPlayground } from './support/served-playground.js';
import { search, screenshot as shot, assertQuiet as quiet } from './support/page-reading.js';
import { deg, axisAngle, difference } from './support/rotations.js';
import { typeField, typeFields, typeT, chooseMode, queryNumbers } from './support/modes.js';

let qk;
const playground = servedPlayground();
before(async () => {
  qk = await createQuatkit();
});

// The page's defaults, written out here.
const q1 = axisAngle([1, 0, 0], deg(30));
const q2 = axisAngle([-1, 2, 1], deg(150));
const restRadius = 0.22;
const vec = (v) => (Array.isArray(v) ? v : [v.x, v.y, v.z]);
const closeQ = (a, b, tol, what) => assert.ok(difference(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
const closeV = (a, b, tol, what) => assert.ok(a.every((x, i) => Math.abs(x - b[i]) <= tol), `${what}: ${a} vs ${b}`);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** What the values card prints, exactly: the poses at t ([w, x, y, z, tx, ty, tz]), the screw, the joint radii. */
async function printed(page) {
  return page.evaluate(() => {
    const data = (id) => document.getElementById(id).dataset;
    const pose = (id) => JSON.parse(data(id).pose);
    return {
      sclerp: pose('rigid-sclerp'),
      separate: pose('rigid-separate'),
      gap: Number(data('rigid-gap').value),
      screw: JSON.parse(data('rigid-screw').screw),
      radii: JSON.parse(data('rigid-radii').radii),
    };
  });
}
const asPose = (a) => ({ rotation: { w: a[0], x: a[1], y: a[2], z: a[3] }, translation: a.slice(4) });
const open = (query = '?view=rigid') => playground.open(query);
const translationFields = (p) => ['x', 'y', 'z'].map((c) => `#rigid-${p}-${c}`);

test('the mode switch, driven by the keyboard, opens the rigid-motion mode; its URL reopens the same motion', async () => {
  const { page, seen } = await playground.open('');
  await chooseMode(page, 'rigid');
  const query = await search(page);
  const p = new URLSearchParams(query);
  assert.equal(p.get('view'), 'rigid');
  assert.deepEqual(queryNumbers(query, 'p2')[0], [-0.8, 1.8, 0.4]);
  assert.equal(p.get('twist'), '150');
  const before = await printed(page);
  const again = await playground.open(query);
  assert.deepEqual(await printed(again.page), before);
  assert.equal(await search(again.page), query);
  await shot(page, 'rigid-01-mode.png');
  quiet(seen);
  quiet(again.seen);
  await again.page.close();
  await page.close();
});

test('typed translations and t: ScLERP is quatkit\'s sclerp, the other slerp with lerp, the screw quatkit\'s toScrew', async () => {
  const { page, seen } = await open();
  await typeFields(page, translationFields('p1'), ['0.2', '0', '-0.3']);
  await typeFields(page, translationFields('p2'), ['1', '−0.5', '0,8']); // a typographic minus and a decimal comma are read too
  assert.deepEqual(queryNumbers(await search(page), 'p2')[0], [1, -0.5, 0.8]);
  const a = rigid.makePose(q1, [0.2, 0, -0.3]);
  const b = rigid.makePose(q2, [1, -0.5, 0.8]);
  for (const t of [0.4, 0.85]) {
    await typeT(page, t);
    const v = await printed(page);
    const s = rigid.sclerp(a, b, t);
    closeQ(asPose(v.sclerp).rotation, s.rotation, 1e-14, `ScLERP's rotation at ${t}`);
    closeV(v.sclerp.slice(4), vec(s.translation), 1e-14, `ScLERP's translation at ${t}`);
    closeQ(asPose(v.separate).rotation, qk.slerp(q1, q2, t, 'shortest'), 1e-14, `slerp at ${t}`);
    const lerp = [0.2, 0, -0.3].map((x, i) => x + t * ([1, -0.5, 0.8][i] - x));
    closeV(v.separate.slice(4), lerp, 1e-14, `lerp at ${t}`);
    // The same rotation, different positions: ScLERP's translation follows the screw, not a straight line.
    closeQ(asPose(v.sclerp).rotation, asPose(v.separate).rotation, 1e-12, 'both rotations are slerp\'s');
    const gap = Math.hypot(...v.sclerp.slice(4).map((x, i) => x - lerp[i]));
    assert.ok(Math.abs(v.gap - gap) < 1e-12 && gap > 0.05, `the positions differ by ${gap}`);
  }
  // The screw taking pose 1 to pose 2 in world coordinates (b a⁻¹), and its axis point l × m.
  const screw = rigid.toScrew(rigid.composePoses(b, rigid.invertPose(a)));
  const v = await printed(page);
  assert.ok(Math.abs(v.screw.angle - screw.angle) < 1e-14);
  assert.ok(Math.abs(v.screw.displacement - screw.displacement) < 1e-14);
  closeV(v.screw.direction, vec(screw.direction), 1e-14, 'screw direction');
  closeV(v.screw.point, cross(vec(screw.direction), vec(screw.moment)), 1e-14, 'the axis point l × m');
  // At t = 1 both arrive at pose 2.
  await typeT(page, 1);
  const end = await printed(page);
  for (const m of ['sclerp', 'separate']) closeV(end[m].slice(4), [1, -0.5, 0.8], 1e-14, `${m} ends at t₂`);
  await shot(page, 'rigid-02-typed.png');
  quiet(seen);
  await page.close();
});

test('skinning: linear blending collapses to r |cos(θ/2)| at the joint when twisted by θ, dual quaternions keep r', async () => {
  const { page, seen } = await open();
  await typeFields(page, ['#rigid-twist', '#rigid-bend'], ['180', '0']);
  let r = (await printed(page)).radii;
  assert.ok(r.linear < 1e-12, `linear blending at 180°: the joint collapses to its axis (${r.linear})`);
  assert.ok(Math.abs(r.dualQuat - restRadius) < 1e-12, `dual quaternions keep the radius (${r.dualQuat})`);
  await shot(page, 'rigid-03-candy-wrapper.png');
  await typeField(page, '#rigid-twist', '90');
  r = (await printed(page)).radii;
  assert.ok(Math.abs(r.linear - restRadius * Math.cos(deg(45))) < 1e-12, `linear blending at 90°: ${r.linear}`);
  assert.ok(Math.abs(r.dualQuat - restRadius) < 1e-12);
  // The slider by the keyboard: one step of 1°.
  await page.focus('#rigid-twist-range');
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(50);
  assert.equal(new URLSearchParams(await search(page)).get('twist'), '91');
  r = (await printed(page)).radii;
  assert.ok(Math.abs(r.linear - restRadius * Math.cos(deg(45.5))) < 1e-12, `linear blending at 91°: ${r.linear}`);
  // Bent without twist, both keep the joint's width within a few per cent.
  await typeFields(page, ['#rigid-twist', '#rigid-bend'], ['0', '60']);
  r = (await printed(page)).radii;
  assert.ok(r.dualQuat > 0.9 * restRadius && r.linear > 0.75 * restRadius, `bent 60°: ${JSON.stringify(r)}`);
  quiet(seen);
  await page.close();
});

test('a translation that is not a number is refused and said; a broken link says which parameter it ignored', async () => {
  const { page, seen } = await open();
  const query = await search(page);
  await page.click('#rigid-p2-x');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('abc');
  assert.equal(await page.isVisible('#rigid-p2-error'), true);
  assert.equal(await page.getAttribute('#rigid-p2-x', 'aria-invalid'), 'true');
  assert.equal(await search(page), query, 'nothing changed');
  await page.keyboard.press('Tab');
  assert.equal(await page.inputValue('#rigid-p2-x'), '−0.8', 'the field shows the value again when left');
  assert.equal(await page.isVisible('#rigid-p2-error'), false);
  quiet(seen);
  await page.close();
  const broken = await playground.open('?view=rigid&p1=1,2&twist=400');
  assert.match(await broken.page.textContent('#url-error'), /p1, twist/);
  assert.deepEqual(queryNumbers(await search(broken.page), 'p1')[0], [0, 0, 0]);
  await broken.page.close();
});

test('the rigid-motion mode in French', async () => {
  const { page, seen } = await playground.open('?view=rigid&lang=fr');
  assert.equal(await page.textContent('#rigid-title'), 'Poses et habillage');
  assert.equal(await page.$eval('#view-mode', (s) => s.selectedOptions[0].textContent), 'Mouvement rigide');
  assert.equal(await page.textContent('#q1-title'), 'Rotation de la pose 1 (q1)');
  assert.match(await page.textContent('#rigid-values'), /ScLERP \(mouvement hélicoïdal\)/);
  assert.match(await page.textContent('#rigid-values'), /autour de l'axe/);
  assert.match(await page.getAttribute('#plot', 'aria-label'), /^Cylindre habillé/);
  assert.match(await page.textContent('.plot-card .mode-plot-title:not([hidden])'), /^Habillage/);
  await shot(page, 'rigid-04-fr.png');
  quiet(seen);
  await page.close();
});
