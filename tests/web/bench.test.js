// The playground's benchmark page (web/bench.html) in Chromium: it runs the
// same JS benchmark as `npm run bench` (bench/js/bench.mjs), here at a tiny
// N, and every row — quatkit's and the peers' — must match the
// double-precision reference within its bound, with real timings.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { runBenchPage } from '../../bench/js/browser.mjs';
import { launchChromium, watchPage } from '../browser/chromium.js';
import { buildWeb, serveWeb } from '../../scripts/web.mjs';

test('bench.html at N = 64: every batch and single-op row is timed and matches the reference', { timeout: 300_000 }, async () => {
  const { rows, build, userAgent } = await runBenchPage({ sizes: [64], reps: 1 });
  assert.match(userAgent, /Chrome/);
  assert.match(build, /simd|scalar/);
  // batch: 11 operations × 2 types × 4 (quatkit heap, quatkit typed, gl-matrix, three), but toEuler, which gl-matrix
  // lacks (tests/bench/bench.test.js); single: 8 operations × 3 libraries.
  assert.equal(rows.filter((r) => r.group === 'batch').length, 86);
  assert.equal(rows.filter((r) => r.group === 'single').length, 24);
  for (const r of rows) {
    const what = `${r.group} ${r.op} ${r.kind} ${r.lib}`;
    assert.ok(r.error <= r.bound, `${what}: max error ${r.error} > ${r.bound}`);
    assert.ok(Number.isFinite(r.median) && r.median > 0 && r.min <= r.median && r.median <= r.max, `${what}: timing ${r.min} ${r.median} ${r.max}`);
  }
});

let browser, server;
after(async () => {
  await browser?.close();
  await server?.close();
});

test('a visitor presses Run: the tables fill in and every result is within its bound', { timeout: 120_000 }, async () => {
  browser = await launchChromium();
  server = await serveWeb({ folder: await buildWeb({ quiet: true }), port: 0 });
  const page = await browser.newPage();
  const seen = watchPage(page);
  await page.goto(new URL('bench.html?sizes=7&check=1', server.url).href);
  await page.waitForSelector('body[data-state="ready"]');
  await page.click('#bench-run');
  await page.waitForSelector('body[data-state="done"], body[data-state="wrong"], body[data-state="error"]', { timeout: 60_000 });
  assert.equal(await page.getAttribute('body', 'data-state'), 'done', await page.textContent('#bench-status'));
  // One table row per (type, operation) at one N, one per single operation.
  assert.equal(await page.$$eval('#bench-batch tbody tr', (trs) => trs.length), 22);
  assert.equal(await page.$$eval('#bench-single tbody tr', (trs) => trs.length), 8);
  assert.deepEqual(seen.errors, []);
  assert.deepEqual(seen.failed, []);
  // And the playground links to it.
  await page.goto(new URL('index.html', server.url).href);
  assert.equal(await page.getAttribute('a.bench-link', 'href'), './bench.html');
});
