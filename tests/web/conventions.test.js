// The engineer's conventions on the playground (issue 9), in real
// Chromium: pasted arrays read in the order chosen beside the text field
// (and the page says which), named components, angles in degrees or
// radians, matrices for column or row vectors, the copy formats, and other
// libraries' names for the chosen Euler convention (model/euler-names.js,
// checked here against gl-matrix itself and the other libraries' stated
// definitions).  Expected values are computed here (support/rotations.js),
// not by quatkit.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { quat as glQuat } from 'gl-matrix';
import { servedPlayground } from './support/served-playground.js';
import { frame, readQ, value, shownNumber, screenshot as shot, assertQuiet as quiet } from './support/page-reading.js';
import { deg, euler, axisAngle, multiply, difference, rotationAngle } from './support/rotations.js';
import { libraryCalls, eulerLibraries } from '../../web/model/euler-names.js';

let qk;
const playground = servedPlayground();
before(async () => {
  qk = await createQuatkit();
});

const sameRotation = (a, b, tol, what) => assert.ok(rotationAngle(a, b) <= tol, `${what}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);

/** Pastes `text` into a field (one input event, as a paste is). */
async function paste(page, selector, text) {
  await page.click(selector);
  await page.keyboard.press('Control+A');
  await page.keyboard.insertText(text);
  await frame(page);
}
const readAs = (page, k = 'q1') => page.$eval(`#${k}-text-read`, (el) => (el.hidden ? null : el.textContent));

/** The rotation matrix of a unit quaternion, for column vectors, as rows (from its definition). */
const rowsOf = ({ w, x, y, z }) => [
  [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
];
const transposeRows = (r) => r[0].map((_, c) => r.map((row) => row[c]));
const closeAll = (a, b, tol, what) => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${what}[${i}]: ${v} vs ${b[i]}`));

test('[0, 0, 0.7071068, 0.7071068] pasted as x, y, z, w is the 90° turn about z, and the page says which order it used', async () => {
  const { page, seen } = await playground.open();
  await page.selectOption('#q1-order', 'xyzw');
  await paste(page, '#q1-text', '[0, 0, 0.7071068, 0.7071068]');
  const q = await readQ(page);
  sameRotation(q, axisAngle([0, 0, 1], deg(90)), 1e-6, 'xyzw');
  assert.match(await readAs(page), /x, y, z, w/);
  await shot(page, '12-paste-xyzw.png');
  // The same text in w, x, y, z order: a different rotation (180° about (0, 0.7071, 0.7071)), said as well.
  await page.selectOption('#q1-order', 'wxyz');
  await paste(page, '#q1-text', '[0, 0, 0.7071068, 0.7071068]');
  sameRotation(await readQ(page), axisAngle([0, 1, 1], deg(180)), 1e-6, 'wxyz');
  assert.match(await readAs(page), /w, x, y, z/);
  // The order is part of the state (the URL), and shown in both editors.
  await page.selectOption('#q2-order', 'xyzw');
  await page.waitForFunction(() => location.search.includes('order=xyzw'));
  // (the URL is written 150 ms after a change, the editors at the next frame: on a loaded machine the URL can come first)
  await page.waitForFunction(() => document.querySelector('#q1-order').value === 'xyzw', null, { timeout: 5000 }).catch(() => {});
  assert.equal(await value(page, '#q1-order'), 'xyzw');
  quiet(seen);
  await page.close();
});

test('pastes from three.js, glTF, ROS, Unity and numpy parse, in the order chosen or by name', async () => {
  const { page, seen } = await playground.open('?norm=0&order=xyzw');
  const w = 0.7071068;
  const z90 = { w, x: 0, y: 0, z: w };
  const cases = [
    ['(0, 0, 0.7071068, 0.7071068)', 'x, y, z, w'], // Unity's ToString, three.js toArray
    ['[0 0 0.7071068 0.7071068]', 'x, y, z, w'], // numpy / Eigen print
    ['0, 0, 0.7071068, 0.7071068', 'x, y, z, w'],
    ['"rotation": [0, 0, 0.7071068, 0.7071068]', 'x, y, z, w'], // glTF
    ['array([0.       , 0.       , 0.7071068, 0.7071068], dtype=float32)', 'x, y, z, w'], // numpy repr
    ['np.array([0, 0, 0.7071068, 0.7071068])', 'x, y, z, w'],
    ['x: 0.0\ny: 0.0\nz: 0.7071068\nw: 0.7071068', 'names'], // ROS (rostopic echo)
    ['Quaternion {_x: 0, _y: 0, _z: 0.7071068, _w: 0.7071068}', 'names'], // three.js in the console
    ['w: 0.7071068, x: 0, y: 0, z: 0.7071068', 'names'],
    ['[0.7071068, (0, 0, 0.7071068)]', 'sheet'],
    ['0.7071068 + 0.7071068k', 'w + xi'],
    ['0,7071068; 0; 0; 0,7071068', 'x, y, z, w'], // decimal commas, semicolons: w last in xyzw order
  ];
  for (const [text, said] of cases) {
    await paste(page, '#q1-text', text);
    const expected = text.startsWith('0,7071068;') ? { w: 0.7071068, x: 0.7071068, y: 0, z: 0 } : z90;
    assert.deepEqual(await readQ(page), expected, `${text} (the field holds ${JSON.stringify(await value(page, '#q1-text'))})`);
    const note = await readAs(page);
    assert.ok(note?.includes(said === 'names' ? 'name' : said === 'sheet' ? '[s, (x, y, z)]' : said), `${text}: ${note}`);
  }
  quiet(seen);
  await page.close();
});

test('angles in radians: the fields, the slider and typed Euler angles', async () => {
  const { page, seen } = await playground.open('?seq=XYZ');
  await page.selectOption('#angle-unit', 'rad');
  await frame(page);
  assert.ok(Math.abs((await shownNumber(page, '#q1-angle')) - deg(30)) < 1e-6, 'the 30° turn shows as 0.523599 rad');
  assert.match(await page.textContent('#editor-q1 label[for="q1-angle"]'), /rad/);
  assert.equal(await page.$eval('#q1-angle-range', (el) => el.max), String(2 * Math.PI));
  await page.click('#q1-euler-0');
  for (const [i, v] of ['0.5', '-1,2', '2'].entries()) {
    if (i > 0) await page.keyboard.press('Tab');
    await page.keyboard.press('Control+A');
    await page.keyboard.type(v);
  }
  await page.keyboard.press('Tab');
  await frame(page);
  assert.ok(difference(await readQ(page), euler([0.5, -1.2, 2], 'XYZ')) < 1e-12, 'XYZ in radians');
  await page.click('#q1-angle');
  await page.keyboard.press('Control+A');
  await page.keyboard.type(String(Math.PI / 2));
  await page.keyboard.press('Enter');
  await frame(page);
  const axis = await Promise.all(['x', 'y', 'z'].map((c) => shownNumber(page, `#q1-axis-${c}`)));
  sameRotation(await readQ(page), axisAngle(axis, Math.PI / 2), 1e-4, 'π/2 rad');
  await page.waitForFunction(() => location.search.includes('unit=rad'));
  await shot(page, '13-radians.png');
  quiet(seen);
  await page.close();
});

test('matrices for row vectors are shown transposed; column vectors as quatkit returns them', async () => {
  const { page, seen } = await playground.open();
  const shownRows = () =>
    page.$$eval('#q1-readout table[data-role="m3"] tr', (trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => Number(td.dataset.value))));
  const q = await readQ(page);
  const r = rowsOf(q);
  (await shownRows()).forEach((row, i) => closeAll(row, r[i], 1e-15, `column-vector row ${i}`));
  await page.selectOption('#matrix-layout', 'row');
  await frame(page);
  (await shownRows()).forEach((row, i) => closeAll(row, transposeRows(r)[i], 1e-15, `row-vector row ${i}`));
  await page.waitForFunction(() => location.search.includes('mat=row'));
  await shot(page, '14-row-vectors.png');
  quiet(seen);
  await page.close();
});

test('copy: the matrix row-major and column-major, GLSL mat3, numpy, Euler angles, axis–angle and the link', async () => {
  const { page, seen } = await playground.open('?seq=zyx&unit=deg');
  await page.selectOption('#copy-source', 'q2');
  const q2 = await readQ(page, 'q2');
  const out = async (f) => {
    await page.click(`#copy-${f}`);
    return page.$eval('#copy-out', (el) => el.textContent);
  };
  const numbers = (text) => text.match(/-?\d+(\.\d+)?(e-?\d+)?/g).map(Number);
  for (const layout of ['column', 'row']) {
    await page.selectOption('#matrix-layout', layout);
    const rows = layout === 'column' ? rowsOf(q2) : transposeRows(rowsOf(q2));
    const cols = transposeRows(rows);
    closeAll(JSON.parse(await out('matRow')), rows.flat(), 1e-15, `${layout}: row-major`);
    closeAll(JSON.parse(await out('matCol')), cols.flat(), 1e-15, `${layout}: column-major`);
    const glsl = await out('glsl');
    assert.match(glsl, /^mat3\(/);
    closeAll(numbers(glsl.replace(/\/\/.*/, '').replace('mat3', '')), cols.flat(), 1e-15, `${layout}: GLSL takes columns`);
    const np = await out('numpy');
    assert.match(np, /^np\.array\(\[\[/);
    closeAll(numbers(np), rows.flat(), 1e-15, `${layout}: numpy rows`);
  }
  const e = await out('euler');
  assert.match(e, /zyx \(extrinsic\), degrees/);
  sameRotation(euler(JSON.parse(e.split(' //')[0]).map(deg), 'zyx'), q2, 1e-12, 'Euler angles copied');
  const aa = await out('axisAngle');
  const [ax, ay, az, angle] = numbers(aa);
  sameRotation(axisAngle([ax, ay, az], deg(angle)), q2, 1e-12, 'axis–angle copied');
  const link = await out('link');
  const { page: again, seen: seen2 } = await playground.open(new URL(link).search);
  assert.deepEqual(await readQ(again, 'q2'), q2, 'the link reopens q₂');
  await page.selectOption('#angle-unit', 'rad');
  sameRotation(euler(JSON.parse((await out('euler')).split(' //')[0]), 'zyx'), q2, 1e-12, 'Euler angles copied in radians');
  quiet(seen);
  quiet(seen2);
  await again.close();
  await page.close();
});

// Each library's own definition of its call, as a quaternion (angles in the library's unit).
const definitions = {
  // three.js Euler(x, y, z, order).setFromEuler: order 'XYZ' is q = qx·qy·qz (intrinsic).
  'three.js': (o, a) => euler([a[o[0].toLowerCase()], a[o[1].toLowerCase()], a[o[2].toLowerCase()]], o),
  // gl-matrix itself, in degrees.
  'gl-matrix': (o, a) => {
    const [x, y, z, w] = glQuat.fromEuler(glQuat.create(), a.x, a.y, a.z, o.toLowerCase());
    return { w, x, y, z };
  },
  // Unity Quaternion.Euler(x, y, z): z about z, then x about x, then y about y (fixed axes), degrees.
  Unity: (o, a) => multiply(multiply(axisAngle([0, 1, 0], deg(a.y)), axisAngle([1, 0, 0], deg(a.x))), axisAngle([0, 0, 1], deg(a.z))),
  // tf2 setRPY(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll).
  'ROS (tf2)': (o, a) => multiply(multiply(axisAngle([0, 0, 1], a.z), axisAngle([0, 1, 0], a.y)), axisAngle([1, 0, 0], a.x)),
};

test('other libraries\' names for every Euler convention (one table) give the rotation of the page\'s convention', () => {
  const angles = [deg(25), deg(-40), deg(70)];
  let named = 0;
  for (const seq of qk.eulerConventions) {
    const expected = euler(angles, seq);
    const calls = libraryCalls(seq, (unit) => angles.map((a) => (unit === 'deg' ? (a * 180) / Math.PI : a)));
    for (const call of calls) {
      const tol = call.library === 'gl-matrix' ? 1e-6 : 1e-12; // gl-matrix computes in float32
      sameRotation(definitions[call.library](call.order, call.args), expected, tol, `${seq} as ${call.code}`);
      ++named;
    }
    const distinct = new Set(seq.toLowerCase()).size === 3;
    assert.equal(calls.length > 0, distinct, `${seq}: named exactly when its three axes differ`);
  }
  // three.js and gl-matrix name all 12 Tait–Bryan conventions; Unity and ROS one order each, extrinsic and intrinsic.
  assert.equal(named, 12 * 2 + 2 + 2);
  assert.deepEqual(eulerLibraries.map((l) => l.name), Object.keys(definitions));
  assert.deepEqual(libraryCalls('zxy', ['a', 'b', 'c']).find((c) => c.library === 'Unity').code, 'Quaternion.Euler(b, c, a)');
  assert.deepEqual(libraryCalls('ZYX', ['yaw', 'pitch', 'roll']).find((c) => c.library === 'ROS (tf2)').args, { x: 'roll', y: 'pitch', z: 'yaw' });
});

test('the page lists the other libraries\' names for the chosen sequence', async () => {
  const { page, seen } = await playground.open('?seq=ZYX');
  await page.click('#euler-names summary');
  const items = () => page.$$eval('#euler-names-list li', (lis) => lis.map((li) => li.textContent));
  const zyx = await items();
  assert.ok(zyx.some((t) => t.includes("new THREE.Euler(a₃, a₂, a₁, 'ZYX')")), zyx.join('\n'));
  assert.ok(zyx.some((t) => t.includes("quat.fromEuler(out, a₃, a₂, a₁, 'zyx')")));
  assert.ok(zyx.some((t) => t.includes('setRPY(a₃, a₂, a₁)')));
  await page.selectOption('#euler-seq', 'ZXZ');
  await frame(page);
  const zxz = await items();
  assert.equal(zxz.length, 1);
  assert.match(zxz[0], /Tait–Bryan/);
  await page.selectOption('#euler-seq', 'zxy');
  await frame(page);
  assert.ok((await items()).some((t) => t.includes('Quaternion.Euler(a₂, a₃, a₁)') && t.includes('left-handed')));
  await shot(page, '15-euler-names.png');
  quiet(seen);
  await page.close();
});
