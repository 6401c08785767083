// The playground under hostile typing, in real Chromium: seeded random and
// hostile text (long strings, Unicode, 1e309, empty, only spaces, …) typed
// into every field of both editors and the t field, with "keep normalized"
// on and off.  After each edit: no console error or uncaught exception;
// an edit that cannot be applied shows its inline message and leaves the
// state (readout, matrix) and the URL as they were; an edit that is applied
// leaves a URL that reopens to the same state.  A crafted URL with garbage
// in every parameter loads the default state and says so.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { servedPlayground } from './support/served-playground.js';
import { createRng } from '../wasm/support/rng.js';
import { fromQuery } from '../../web/model/url-state.js';
import { usable } from '../../web/model/measure.js';
import { languages } from '../../web/ui/i18n.js';
import { parseNumber } from '../../web/ui/numbers.js';
import { readQuaternion } from '../../web/model/quat-text.js';

let qk;
const { open } = servedPlayground();

before(async () => {
  qk = await createQuatkit();
});

const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const quiet = (seen, where) => {
  assert.deepEqual(seen.errors, [], `console errors / uncaught exceptions ${where}`);
  assert.deepEqual(seen.console.filter((m) => /^(warning|warn|error)\b/.test(m)), [], `console warnings ${where}`);
};
/** What the page shows: both quaternions, t, and the matrices of the readouts. */
const snapshot = (page) =>
  page.evaluate(() => ({
    q1: document.querySelector('#q1-readout').dataset.q,
    q2: document.querySelector('#q2-readout').dataset.q,
    m1: [...document.querySelectorAll('#q1-readout table[data-role="m3"] td')].map((td) => td.dataset.value).join(' '),
    t: document.querySelector('#t-range').value,
  }));
/** The error paragraphs shown, by id of the field's group. */
const shownErrors = (page) => page.$$eval('p.error[role="alert"]', (ps) => ps.filter((p) => !p.hidden && p.textContent.trim() !== '').map((p) => p.textContent));

// Text that no field can take as it stands, and text that some fields can.
const hostile = [
  '', '   ', '1e309', '-1e309', 'NaN', 'Infinity', '-', '+', '.', 'e', '1e', '--1', '1..2', '0x10', '1,5', '1e-400',
  '四元数', '１２', '−1', '😀', 'é\u0301', '\u202e1', '<script>alert(1)</script>', '[1, (2, 3)', '[]', '[1, (0, 0, 0)] extra',
  '9'.repeat(400), '[' + '1, '.repeat(200) + '1]', 'a'.repeat(3000), '\t\n', '0'.repeat(50) + '1',
];
// Acceptable in some field (number or text): the page applies them.
const acceptable = ['0', '-0', '0.5', '1e-300', '1e300', '2', '-2', '[0.5, (0.5, 0.5, 0.5)]', '1 + 2i - 3j + 0.5k', '[1e300, (1e300, -1e300, 1e-300)]', '[0, 0, 0, 0]'];

/** The fields of one editor and the animation's t, with the error paragraph each reports to. */
const fields = (k) => [
  ...['w', 'x', 'y', 'z'].map((c) => [`#${k}-${c}`, `#editor-${k} [data-slot="components-error"]`]),
  ...['x', 'y', 'z'].map((c) => [`#${k}-axis-${c}`, `#editor-${k} [data-slot="axis-error"]`]),
  [`#${k}-angle`, `#editor-${k} [data-slot="axis-error"]`],
  ...[0, 1, 2].map((i) => [`#${k}-euler-${i}`, `#editor-${k} [data-slot="euler-error"]`]),
  [`#${k}-text`, `#editor-${k} [data-slot="text-error"]`],
];
const allFields = [...fields('q1'), ...fields('q2'), ['#t-number', '#t-error']];

/**
 * Puts `text` in a field: pasted whole (one input event; a number field keeps
 * what it can hold, as the browser sanitizes it), or typed key by key (then
 * every prefix is an edit of its own, and the last acceptable one stands).
 */
async function enter(page, selector, text, typed) {
  await page.click(selector, { clickCount: 3 });
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Delete');
  if (typed) {
    if (text !== '') await page.locator(selector).pressSequentially(text, { delay: 0 });
  } else if (text !== '') {
    await page.keyboard.insertText(text);
  }
  await frame(page);
}
/**
 * Whether the field now holds something its editor can take: a number the
 * page's reader takes (decimal comma, both minus signs: web/ui/numbers.js),
 * or text the page's quaternion reader takes (web/model/quat-text.js).
 */
const holdsAcceptable = async (page, selector) => {
  const { type, mode, value, n } = await page.$eval(selector, (el) => ({ type: el.type, mode: el.inputMode, value: el.value, n: el.valueAsNumber }));
  if (type === 'number') return Number.isFinite(n);
  if (mode === 'decimal') return Number.isFinite(parseNumber(value));
  try {
    readQuaternion(qk, value, 'wxyz');
    return true;
  } catch {
    return false;
  }
};

/** The URL holds a valid state: the page's own reader (web/model/url-state.js) uses every parameter in it. */
function assertValidQuery(search, where) {
  const ignored = [];
  fromQuery(qk, search, { paths: { slerp: true, nlerp: true, lerp: true } }, { eulerConventions: qk.eulerConventions, languages }, ignored, (q) => usable(qk, q));
  assert.deepEqual(ignored, [], `${where}: the URL holds what the page cannot use: ${search.slice(0, 200)}`);
}

async function sweep(keepNormalized, seed, edits) {
  const { page, seen } = await open(keepNormalized ? '' : '?norm=0');
  const rng = createRng(seed);
  for (let k = 0; k < edits; ++k) {
    const [selector, errorSlot] = rng.pick(allFields);
    const pool = rng.float() < 0.75 ? hostile : acceptable;
    let text = rng.pick(pool);
    if (rng.float() < 0.15) text = Array.from({ length: 1 + rng.int(12) }, () => rng.pick(['1', '-', 'e', '.', ' ', 'x', '9', '(', ',', 'i', '+', '√'])).join('');
    await page.waitForTimeout(160); // the URL is written 150 ms after a change: let the last edit's land
    const before = await snapshot(page);
    const url = await page.evaluate(() => location.search);
    const typed = rng.float() < 0.3;
    await enter(page, selector, text, typed);
    const where = `edit ${k}: ${JSON.stringify(text.length > 40 ? text.slice(0, 40) + '…' : text)} ${typed ? 'typed' : 'pasted'} into ${selector} (keep normalized ${keepNormalized})`;
    quiet(seen, where);
    const after = await snapshot(page);
    const message = await page.$eval(errorSlot, (p) => (p.hidden ? null : p.textContent));
    if (!(await holdsAcceptable(page, selector))) assert.ok(message !== null, `${where}: the field holds what it cannot take, and no message says so`);
    if (message !== null && !typed) {
      // Refused: said so beside the field, and nothing changed.
      assert.ok(message.trim().length > 0, `${where}: an empty message`);
      assert.deepEqual(after, before, `${where}: the state changed although the edit was refused (${message})`);
    }
    await page.waitForTimeout(160);
    const now = await page.evaluate(() => location.search);
    if (message !== null && !typed) assert.equal(now, url, `${where}: the URL changed although the edit was refused`);
    assertValidQuery(now, where);
    // Leave the field (commit): the fields are refilled from the state.
    await page.keyboard.press('Tab');
    await frame(page);
    quiet(seen, `${where}, after Tab`);
  }
  // The URL the page ended with reopens to the same quaternions.
  await page.waitForTimeout(200);
  const final = await snapshot(page);
  const { page: again, seen: seen2 } = await open(await page.evaluate(() => location.search));
  const reopened = await snapshot(again);
  assert.equal(reopened.q1, final.q1);
  assert.equal(reopened.q2, final.q2);
  quiet(seen2, 'reopened');
  await again.close();
  await page.close();
}

test('hostile typing into every field, keep-normalized on: no console error, refused edits change nothing', async () => {
  await sweep(true, 61, 40);
});

test('hostile typing into every field, keep-normalized off (huge and tiny quaternions reach the views)', async () => {
  await sweep(false, 62, 40);
});

test('a crafted URL with garbage loads the default state and says so', async () => {
  const { page: plain, seen: seen0 } = await open();
  const defaults = await snapshot(plain);
  quiet(seen0, 'default page');
  await plain.close();
  const garbage = [
    '?q1=abc&q2=1e309,0,0,0&t=NaN&seq=QQQ&mode=warp&speed=-5&show=%00&text=%F0%9F%98%80&lang=xx&norm=2&m4=yes&short=&paths=....&cam=1e999,foo',
    '?q1=0,0,0,0&q2=' + '9'.repeat(5000) + '&t=2',
    '?q1=%E2%88%921,0,0,0&q2=[1,(0,0,0)]&t=-0.5',
    '#' + 'garbage'.repeat(50) + '?q1=1,0,0,0',
    '?norm=0&q1=1e300,1e300,1e300,1e300&q2=nan,0,0,0&t=0.35',
  ];
  for (const query of garbage) {
    const { page, seen } = await open(query);
    await frame(page);
    const shown = await snapshot(page);
    assert.equal(shown.q1, defaults.q1, `${query.slice(0, 60)}: q1 is the default`);
    assert.equal(shown.q2, defaults.q2, `${query.slice(0, 60)}: q2 is the default`);
    assert.equal(shown.t, defaults.t, `${query.slice(0, 60)}: t is the default`);
    if (query.startsWith('?')) {
      const note = await page.$eval('#url-error', (p) => (p.hidden ? null : p.textContent));
      assert.ok(note !== null && note.length > 0, `${query.slice(0, 60)}: a message says the link was not understood`);
    }
    await page.waitForTimeout(250);
    assertValidQuery(await page.evaluate(() => location.search), query.slice(0, 60));
    quiet(seen, query.slice(0, 60));
    await page.close();
  }
});

test('with keep-normalized off, a quaternion too large to show is refused with a message, and the page keeps drawing', async () => {
  const { page, seen } = await open('?norm=0');
  const before = await snapshot(page);
  for (const text of ['[1e300, (1e300, -1e300, 1e-300)]', '[1e60, (1e60, 0, 1e60)]']) {
    await enter(page, '#q1-text', text, false);
    const message = await page.$eval('#editor-q1 [data-slot="text-error"]', (p) => (p.hidden ? null : p.textContent));
    assert.ok(message?.includes('too large'), `${text}: ${message}`);
    assert.deepEqual(await snapshot(page), before, text);
  }
  // Large but showable, and tiny: accepted and drawn.
  for (const text of ['[1e40, (0, 1e40, 0)]', '[1e-300, (0, 0, 1e-300)]']) {
    await enter(page, '#q1-text', text, false);
    assert.equal(await page.$eval('#editor-q1 [data-slot="text-error"]', (p) => p.hidden), true, text);
    assert.deepEqual(JSON.parse((await snapshot(page)).q1), Object.values(qk.parse(text)), text);
  }
  await frame(page);
  quiet(seen, 'large and tiny quaternions');
  await page.close();
});
