// The playground as the browser suites see it: its static build (build/web),
// served by the same server `npm start` uses, in Debian's Chromium through
// playwright-core.  servedPlayground() registers the calling file's
// before/after hooks and returns `open`.
import { before, after } from 'node:test';
import { launchChromium, watchPage } from '../../browser/chromium.js';
import { buildWeb, distIsMissing, ensureDist, serveWeb } from '../../../scripts/web.mjs';

export function servedPlayground() {
  let browser, server;
  before(async () => {
    // `npm test` has just built dist/ (scripts/wasm.mjs); build it only when absent.
    if (distIsMissing()) await ensureDist({ force: true });
    await buildWeb({ quiet: true });
    browser = await launchChromium();
    server = await serveWeb({ port: 0 });
  });
  after(async () => {
    await browser?.close();
    await server?.close();
  });
  return {
    /** Opens the page (with an optional query) and waits until it has drawn; `seen` records its console. */
    async open(query = '', { width = 1440, height = 1000 } = {}) {
      const page = await browser.newPage();
      const seen = watchPage(page);
      await page.setViewportSize({ width, height });
      await page.goto(`${server.url}${query}`);
      await page.waitForSelector('body[data-ready="true"]', { timeout: 15_000 });
      return { page, seen };
    },
  };
}
