// What the browser suites read off the playground, shared by the issue-9
// suites (editing, conventions): the next painted frame, the quaternion a
// readout holds (its exact data-q), a field's value, the URL once written,
// screenshots in build/screenshots/, and a quiet console.
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { root } from '../../../scripts/native.mjs';

const shots = path.join(root, 'build', 'screenshots');

/** The next painted frame (the page repaints in requestAnimationFrame). */
export const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
/** The exact text of q₁'s (or q₂'s) readout: JSON [w, x, y, z]. */
export const rawQ = (page, k = 'q1') => page.$eval(`#${k}-readout`, (el) => el.dataset.q);
export const readQ = async (page, k = 'q1') => {
  const [w, x, y, z] = JSON.parse(await rawQ(page, k));
  return { w, x, y, z };
};
/** Types `value` into a field as a user does: click it, select what it holds, type, press Enter. */
export async function typeInto(page, selector, value) {
  await page.click(selector);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(value);
  await page.keyboard.press('Enter');
  await frame(page);
}
export const value = (page, selector) => page.$eval(selector, (el) => el.value);
/** A field's number as a person reads it (U+2212 minus, decimal comma). */
export const shownNumber = async (page, selector) => Number((await value(page, selector)).replace('−', '-').replace(',', '.'));
export const hidden = (page, selector) => page.$eval(selector, (el) => el.hidden);
/** The query once the page has written it (150 ms after a change). */
export const search = async (page) => {
  await page.waitForTimeout(200);
  return page.evaluate(() => location.search);
};
/** A full-page screenshot from the top (the sticky view column would otherwise be caught mid-scroll). */
export async function screenshot(page, name) {
  mkdirSync(shots, { recursive: true });
  await page.evaluate(() => {
    scrollTo(0, 0);
    const viewer = document.querySelector('.viewer');
    if (viewer) viewer.scrollTop = 0;
  });
  return page.screenshot({ path: path.join(shots, name), fullPage: true });
}
/** No console error or warning, no uncaught exception. */
export function assertQuiet(seen) {
  assert.deepEqual(seen.errors, [], 'console errors');
  assert.deepEqual(seen.console.filter((m) => /^(warning|warn|error)\b/.test(m)), [], 'console warnings');
}
