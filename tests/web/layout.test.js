// Issue 9, "layout, access, language, smoothness" (and issue 10's page
// part): where things are while a user edits, the focus ring's contrast
// computed from the styles the browser applies, the skip link, touch
// targets, the dark theme, the French wording, the URL note, and that the
// animation loop does no work it does not need (checked by counting DOM
// mutations, never by timing: frames per second are measured by
// `npm run bench`, bench/web/fps.mjs).  Screenshots: build/screenshots/2x-*.png.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { servedPlayground } from './support/served-playground.js';
import { frame, screenshot as shot } from './support/page-reading.js';
import { root } from '../../scripts/native.mjs';
import { parseMessages, localizedCoreMessage } from '../../web/i18n/core-messages.js';
import { luminance, contrast } from './support/contrast.js';

const shots = path.join(root, 'build', 'screenshots');
const playground = servedPlayground();
before(() => mkdirSync(shots, { recursive: true }));

/** What the window shows, as it is. */
const windowShot = (page, name) => page.screenshot({ path: path.join(shots, name) });
function assertQuiet(seen) {
  assert.deepEqual(seen.errors, [], 'console errors');
  assert.deepEqual(seen.failed, [], 'failed requests');
}

/** The rectangle of `selector` is wholly inside the window. */
async function inView(page, selector) {
  const { r, h, w } = await page.$eval(selector, (el) => ({ r: el.getBoundingClientRect().toJSON(), h: innerHeight, w: innerWidth }));
  return r.top >= 0 && r.left >= 0 && r.bottom <= h && r.right <= w && r.height > 0 ? true : `${selector} at ${Math.round(r.top)}–${Math.round(r.bottom)} of ${h}`;
}

/** Clicks a field and types a character and Backspace into it (the field keeps its value): the user is editing it. */
async function startEditing(page, selector) {
  await page.click(selector);
  await page.keyboard.press('End');
  await page.keyboard.type('0');
  await page.keyboard.press('Backspace');
  await frame(page);
}

const editedFields = ['#q1-w', '#q1-euler-2', '#q1-text', '#q2-axis-y', '#q2-euler-0', '#q2-text'];

for (const [width, height] of [[1440, 900], [1280, 720]]) {
  test(`at ${width}×${height} the 3-D view and the speed plot are both in sight while each editor field is edited`, async () => {
    const { page, seen } = await playground.open('', { width, height });
    for (const field of editedFields) {
      await startEditing(page, field);
      assert.equal(await page.evaluate(() => document.activeElement.id), field.slice(1));
      assert.equal(await inView(page, field), true, 'the field itself');
      assert.equal(await inView(page, '#view'), true, `editing ${field}: the view`);
      assert.equal(await inView(page, '#plot'), true, `editing ${field}: the plot`);
    }
    await windowShot(page, `22-editing-${width}x${height}.png`);
    assertQuiet(seen);
    await page.close();
  });
}

test('on a phone a small view stays in sight while the editors are edited', async () => {
  const { page, seen } = await playground.open('', { width: 390, height: 844 });
  for (const field of ['#q1-w', '#q2-euler-1', '#q2-text']) {
    await startEditing(page, field);
    assert.equal(await inView(page, field), true, `${field} itself`);
    assert.equal(await inView(page, '#view'), true, `editing ${field}: the view`);
    const r = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
    assert.ok(r.height >= 120 && r.height <= 844 / 3, `a small view (${Math.round(r.height)} px high)`);
  }
  await windowShot(page, '23-phone-editing.png');
  assertQuiet(seen);
  await page.close();
});

/**
 * Tabs through the page and, for each element focused, compares its focus
 * ring (computed outline colour) with the background it is drawn on: the
 * first opaque background among its ancestors (the outline lies outside the
 * element, offset 2 px).
 */
async function focusRings(page, presses = 45) {
  const rings = [];
  await page.evaluate(() => document.activeElement?.blur());
  for (let i = 0; i < presses; ++i) {
    await page.keyboard.press('Tab');
    rings.push(
      await page.evaluate(() => {
        const el = document.activeElement;
        const style = getComputedStyle(el);
        let under = el.parentElement;
        let background = 'rgb(255, 255, 255)';
        for (; under; under = under.parentElement) {
          const bg = getComputedStyle(under).backgroundColor;
          if (!/rgba\(.*, 0\)$/.test(bg) && bg !== 'transparent') {
            background = bg;
            break;
          }
        }
        return { id: el.id || el.className || el.tagName, outline: style.outlineColor, width: parseFloat(style.outlineWidth), styleName: style.outlineStyle, background };
      }),
    );
  }
  return rings;
}

for (const scheme of ['light', 'dark']) {
  test(`focus ring: at least 3:1 against its background on every control reached by Tab (${scheme} theme)`, async () => {
    const { page, seen } = await playground.open();
    await page.emulateMedia({ colorScheme: scheme });
    await frame(page);
    const rings = await focusRings(page);
    assert.ok(new Set(rings.map((r) => r.id)).size > 30, 'Tab reaches the controls');
    for (const r of rings) {
      assert.notEqual(r.styleName, 'none', `${r.id}: a visible ring`);
      assert.ok(r.width >= 2, `${r.id}: ring ${r.width}px wide`);
      const ratio = contrast(r.outline, r.background);
      assert.ok(ratio >= 3, `${r.id}: ring ${r.outline} on ${r.background} is ${ratio.toFixed(2)}:1`);
    }
    assertQuiet(seen);
    await page.close();
  });
}

test('a skip link, first in the Tab order, takes the focus to the 3-D view (and leaves the URL alone)', async () => {
  const { page, seen } = await playground.open();
  await page.keyboard.press('Tab');
  const link = await page.evaluate(() => ({ cls: document.activeElement.className, text: document.activeElement.textContent }));
  assert.equal(link.cls, 'skip-link');
  assert.equal(link.text, 'Skip to the 3-D view');
  assert.equal(await inView(page, '.skip-link'), true, 'visible when focused');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'view');
  assert.equal(new URL(page.url()).hash, '', 'no fragment in the URL');
  // Off screen again once it loses the focus.
  assert.notEqual(await inView(page, '.skip-link'), true);
  assertQuiet(seen);
  await page.close();
});

test('touch targets on a phone are at least 24 × 24 CSS pixels', async () => {
  const { page, seen } = await playground.open('', { width: 390, height: 844 });
  const small = await page.$$eval('input, select, button, a:not(p a)', (els) =>
    els
      .filter((el) => el.getClientRects().length > 0 && !el.closest('[hidden]') && !el.classList.contains('skip-link'))
      .map((el) => ({ id: el.id || el.outerHTML.slice(0, 60), r: el.getBoundingClientRect() }))
      .filter(({ r }) => r.width < 24 || r.height < 24)
      .map(({ id, r }) => `${id} ${r.width.toFixed(0)}×${r.height.toFixed(0)}`),
  );
  assert.deepEqual(small, []);
  assertQuiet(seen);
  await page.close();
});

test('dark theme from prefers-color-scheme: dark page, light text, readable contrast everywhere it matters', async () => {
  const { page, seen } = await playground.open();
  await page.emulateMedia({ colorScheme: 'dark' });
  await frame(page);
  const colours = await page.evaluate(() => {
    const c = (sel, prop = 'color') => getComputedStyle(document.querySelector(sel))[prop];
    return {
      page: c('html', 'backgroundColor'),
      card: c('.card', 'backgroundColor'),
      ink: c('html'),
      hint: c('.hint'),
      legend: c('legend'),
      field: c('#q1-text', 'backgroundColor'),
      fieldInk: c('#q1-text'),
      button: c('#editor-q1 [data-slot="normalize"]', 'backgroundColor'),
      buttonInk: c('#editor-q1 [data-slot="normalize"]'),
      badge: c('#q1-readout [data-role="unit"]'),
      badgeBg: c('#q1-readout [data-role="unit"]', 'backgroundColor'),
    };
  });
  assert.ok(luminance(colours.page) < 0.05 && luminance(colours.card) < 0.05, `dark backgrounds ${colours.page}, ${colours.card}`);
  for (const [what, fg, bg] of [
    ['text', colours.ink, colours.card],
    ['hints', colours.hint, colours.card],
    ['legends', colours.legend, colours.card],
    ['fields', colours.fieldInk, colours.field],
    ['buttons', colours.buttonInk, colours.button],
    ['badges', colours.badge, colours.badgeBg],
  ]) {
    assert.ok(contrast(fg, bg) >= 4.5, `${what}: ${fg} on ${bg} is ${contrast(fg, bg).toFixed(2)}:1`);
  }
  await shot(page, '24-dark-theme.png');
  await page.emulateMedia({ colorScheme: 'light' });
  await frame(page);
  assert.ok(luminance(await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor)) > 0.8, 'and light again');
  assertQuiet(seen);
  await page.close();
});

test('French: "Changer le signe" for −q, the tab title, and error messages wholly in French with « »', async () => {
  const { page, seen } = await playground.open();
  await page.selectOption('#lang', 'fr');
  await frame(page);
  assert.equal(await page.title(), 'Bac à sable quatkit');
  assert.match(await page.textContent('#editor-q1 [data-slot="negate"]'), /^Changer le signe/);
  assert.match(await page.textContent('#flip-q2'), /^Changer le signe/);
  assert.doesNotMatch(await page.textContent('#algebra'), /Inverser/);
  // Every way the core can refuse a text, typed by the user.
  const english = /\b(expected|after|before|the|component|number|term|found|end of text|appears|twice|range|digits?|parse)\b/i;
  for (const bad of ['[1, (2, 3)]', '1 + 2q', '[1, (2, 3, 4)] x', '[1; (2, 3, 4)]', '1e', '[1, (2, 3, 1e999)]', '1 + 2i + 3i', '[', '1 +', '.']) {
    await page.click('#q1-text');
    await page.keyboard.press('Control+A');
    await page.keyboard.type(bad);
    await frame(page);
    const message = await page.$eval('#editor-q1 [data-slot="text-error"]', (el) => (el.hidden ? null : el.textContent));
    assert.ok(message, `${bad}: a message`);
    assert.doesNotMatch(message, english, `${bad}: English left in “${message}”`);
    assert.doesNotMatch(message, /[“”"]/, `${bad}: English quotation marks in “${message}”`);
    assert.match(message, /« .+ »|la fin du texte/, `${bad}: French quotation marks in ${message}`);
    assert.match(message, /Rien n'a été modifié\.$/);
  }
  await page.click('#q1-text');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('[1, (2, 3)]');
  await frame(page);
  assert.match(await page.textContent('#editor-q1 [data-slot="text-error"]'), /^Incompris à « \) » \(position 9\) : « , » était attendu après la composante y\./);
  await shot(page, '25-french-error.png');
  // And back in English: the core's own message, English quotation marks.
  await page.selectOption('#lang', 'en');
  await frame(page);
  assert.equal(await page.title(), 'quatkit playground');
  assert.match(await page.textContent('#editor-q1 [data-slot="text-error"]'), /^Not understood at “\)” \(offset 9\): parse: expected ',' after the y component/);
  assertQuiet(seen);
  await page.close();
});

test('French: every parse message the core can give (core/include/quatkit/text.hpp) has its French form', () => {
  const source = readFileSync(path.join(root, 'core', 'include', 'quatkit', 'text.hpp'), 'utf8');
  const messages = [...new Set([...source.matchAll(/"parse_quaternion: ([^"]*)"/g)].map((m) => m[1]))];
  assert.ok(messages.length >= 20, `${messages.length} messages found`);
  for (const text of messages) {
    assert.ok(parseMessages.fr.some(([pattern]) => pattern.test(text)), `no French for the core's "${text}"`);
    // As the page receives it (the JS layer names the function "parse").
    const french = localizedCoreMessage('fr', { code: 'parse_error', message: `parse: ${text}` });
    assert.doesNotMatch(french, /\b(expected|after|the|component|number|term|found|end of text|appears|twice|range|digits?)\b/i, `${text} → ${french}`);
  }
});

test('the benchmark page in French: title, labels, the Run button, the status and the column titles', async () => {
  const { page, seen } = await playground.open('?lang=fr');
  assert.equal(await page.getAttribute('a.bench-link', 'href'), './bench.html?lang=fr');
  await page.click('a.bench-link');
  await page.waitForSelector('body[data-state="ready"]');
  assert.equal(await page.title(), 'Mesures de vitesse de quatkit dans votre navigateur');
  assert.equal(await page.getAttribute('html', 'lang'), 'fr');
  assert.equal(await page.textContent('h1'), 'Mesures de vitesse de quatkit');
  assert.equal(await page.textContent('#bench-run'), 'Lancer');
  assert.match(await page.textContent('#bench-status'), /^Prêt/);
  assert.equal(await page.getAttribute('#playground-link', 'href'), './index.html?lang=fr');
  // A correctness-only run at N = 7 (no timing): the status and the column titles in French.
  await page.goto(page.url().replace('bench.html?', 'bench.html?sizes=7&check=1&only=single&'));
  await page.waitForSelector('body[data-state="ready"]');
  await page.click('#bench-run');
  await page.waitForSelector('body[data-state="done"], body[data-state="wrong"], body[data-state="error"]', { timeout: 60_000 });
  assert.match(await page.textContent('#bench-status'), /lignes en .* s, version wasm/);
  const headers = await page.$$eval('#bench-single th', (ths) => ths.map((th) => th.textContent));
  assert.equal(headers[0], 'opération');
  assert.ok(headers.includes('erreur max quatkit'), headers.join(' | '));
  assertQuiet(seen);
  await page.close();
});

test('the animation loop refills neither the editors nor the canvases\' size while only t moves', async () => {
  const { page, seen } = await playground.open();
  await page.evaluate(() => {
    window.mutations = [];
    const observer = new MutationObserver((list) => {
      for (const m of list) window.mutations.push(`${m.target.id || m.target.tagName} ${m.attributeName ?? m.type}`);
    });
    for (const id of ['editor-q1', 'editor-q2', 'algebra']) observer.observe(document.getElementById(id), { subtree: true, attributes: true, childList: true, characterData: true });
    for (const id of ['view', 'plot']) observer.observe(document.getElementById(id), { attributes: true, attributeFilter: ['width', 'height', 'style'] });
    window.stopObserving = () => observer.disconnect();
  });
  const frames = Number(await page.$eval('body', (b) => b.dataset.frame));
  await page.click('#play');
  await page.waitForFunction((f) => Number(document.body.dataset.frame) > f + 20, frames);
  await page.click('#play');
  await frame(page);
  const mutations = await page.evaluate(() => {
    window.stopObserving();
    return window.mutations;
  });
  assert.deepEqual(mutations, [], 'nothing rewritten in the editors, the algebra panel or the canvases\' size');
  assertQuiet(seen);
  await page.close();
});

test('issue 10: an oversized unknown URL parameter is shortened in the note, and the URL is rewritten to the state shown', async () => {
  const huge = 'x'.repeat(5000);
  const { page, seen } = await playground.open(`?t=0.25&${huge}=1&also=2`);
  const note = await page.$eval('#url-error', (el) => (el.hidden ? null : el.textContent));
  assert.ok(note !== null, 'the note is shown');
  assert.ok(note.length < 300, `the note is short (${note.length} characters)`);
  assert.match(note, /x{10,}…/, 'the long name is cut, and says so');
  assert.match(note, /also/);
  // The URL holds the state shown, from the first frame: t kept, the unknown names gone.
  const url = new URL(page.url());
  assert.equal(url.searchParams.get('t'), '0.25');
  assert.equal(url.searchParams.has(huge), false);
  assert.equal(url.searchParams.has('also'), false);
  for (const name of ['q1', 'q2', 'seq', 'lang']) assert.ok(url.searchParams.has(name), `${name} in the URL`);
  // A link that was fully understood is rewritten too (to the whole state).
  const { page: again } = await playground.open('?t=0.5');
  assert.equal(await again.$eval('#url-error', (el) => el.hidden), true);
  const full = new URL(again.url());
  assert.equal(full.searchParams.get('t'), '0.5');
  assert.ok(full.searchParams.has('q1') && full.searchParams.has('cam'), full.search);
  assertQuiet(seen);
  await page.close();
  await again.close();
});
