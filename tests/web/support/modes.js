// What the mode suites (keyframes, rigid) share: typing into a field as a
// person does, the mode switch driven by the keyboard, the query's numbers.
import { frame } from './page-reading.js';

/** Clicks a field, selects what it holds, types `text` key by key and leaves it with Tab. */
export async function typeField(page, selector, text) {
  await page.click(selector);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  await page.keyboard.press('Tab');
  await frame(page);
}

/** Types values into fields one after the other, each clicked, filled and left with Tab. */
export async function typeFields(page, selectors, texts) {
  for (let i = 0; i < texts.length; ++i) await typeField(page, selectors[i], texts[i]);
}

/** The page's t typed into its field (then Enter). */
export async function typeT(page, t) {
  await page.click('#t-number');
  await page.keyboard.press('Control+A');
  await page.keyboard.type(String(t));
  await page.keyboard.press('Enter');
  await frame(page);
}

/** Chooses a mode in the header with the keyboard: focus the switch, arrow to the option. */
export async function chooseMode(page, view) {
  const views = await page.$$eval('#view-mode option', (os) => os.map((o) => o.value));
  const from = views.indexOf(await page.$eval('#view-mode', (s) => s.value));
  const to = views.indexOf(view);
  await page.focus('#view-mode');
  for (let i = from; i !== to; i += Math.sign(to - from)) await page.keyboard.press(to > from ? 'ArrowDown' : 'ArrowUp');
  await page.waitForSelector(`body[data-view="${view}"]`, { timeout: 10_000 }); // (the first time, after its module loads)
  await frame(page);
}

/** A query parameter's numbers: "1,2;3,4" → [[1, 2], [3, 4]] (lists split at ';', numbers at ','). */
export const queryNumbers = (search, name) =>
  new URLSearchParams(search)
    .get(name)
    .split(';')
    .map((part) => part.split(',').map(Number));
