// Runs the playground's benchmark page (web/bench.html, which runs
// bench/js/bench.mjs) in Debian's Chromium, served from the static build
// (build/web) by the same server `npm start` uses.  One fresh page per group
// (f32, f64, single), as bench/run.mjs gives each group its own Node process,
// so one group's types do not make another's code polymorphic.
// Used by bench/run.mjs (full size) and tests/web/bench.test.js (tiny N).
import { launchChromium, watchPage } from '../../tests/browser/chromium.js';
import { buildWeb, ensureDist, distIsMissing, serveWeb } from '../../scripts/web.mjs';

/**
 * Resolves to { build, userAgent, rows, console } — rows as runJsBench
 * returns them.  Rejects if the page reports an error or a console error.
 */
export async function runBenchPage({ sizes = [100, 1000, 1000000], reps = 7, groups = ['f32', 'f64', 'single'], check = false, timeout = 900_000 } = {}) {
  if (distIsMissing()) await ensureDist({ force: true });
  await buildWeb({ quiet: true });
  const server = await serveWeb({ port: 0 });
  const browser = await launchChromium();
  const result = { build: '', userAgent: '', rows: [], console: [] };
  try {
    for (const group of groups) {
      const page = await browser.newPage();
      const seen = watchPage(page);
      const query = new URLSearchParams({ sizes: sizes.join(','), reps: String(reps), only: group, autorun: '1' });
      if (check) query.set('check', '1');
      await page.goto(new URL(`bench.html?${query}`, server.url).href);
      await page.waitForSelector('body[data-state="done"], body[data-state="wrong"], body[data-state="error"]', { timeout });
      const state = await page.getAttribute('body', 'data-state');
      const statusText = await page.textContent('#bench-status');
      if (state === 'error' || seen.errors.length > 0) {
        throw new Error(`bench.html (${group}): ${statusText}\n${seen.errors.join('\n')}`);
      }
      const out = JSON.parse(await page.textContent('#bench-rows'));
      result.build = out.build;
      result.userAgent = out.userAgent;
      result.rows.push(...out.rows);
      result.console.push(...seen.console);
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return result;
}
