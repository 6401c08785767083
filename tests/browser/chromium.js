// Shared browser-test helpers: Debian's Chromium driven by playwright-core
// (no downloaded browser), a page watcher that collects console errors and
// network traffic, and the repository's static file server at a free port.
//
//   const browser = await launchChromium();
//   const server = await serveStatic(folder, { files: { '/page.html': html } });
//   const page = await browser.newPage();
//   const seen = watchPage(page);
//   await page.goto(server.url + '/page.html');
//   ... assert.deepEqual(seen.errors, []) ...
//   await browser.close(); await server.close();
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { serveFolder } from '../../scripts/static-server.mjs';

/** Debian's Chromium (`apt-get install -y chromium`). */
export const chromiumPath = '/usr/bin/chromium';

/** Flags for a quiet, reproducible headless run in a container (a fresh profile is added by launchChromium). */
export const chromiumFlags = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/**
 * Launches Chromium with a fresh profile in a temporary --user-data-dir.
 * Resolves to { context, newPage(), close() }; close() ends the browser and
 * removes the profile (safe to call twice).
 * @param {{ args?: string[], timeout?: number }} [options] extra flags; launch timeout in ms
 */
export async function launchChromium({ args = [], timeout = 30_000 } = {}) {
  if (!existsSync(chromiumPath)) {
    throw new Error(`Chromium not found at ${chromiumPath}: install Debian's package (apt-get install -y chromium)`);
  }
  const userDataDir = await mkdtemp(path.join(os.tmpdir(), 'quatkit-chromium-'));
  let context;
  try {
    // playwright passes the profile as --user-data-dir=<userDataDir>.
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: chromiumPath,
      headless: true,
      args: [...chromiumFlags, ...args],
      timeout,
    });
  } catch (error) {
    await rm(userDataDir, { recursive: true, force: true });
    throw error;
  }
  let closed = false;
  return {
    context,
    newPage: () => context.newPage(),
    async close() {
      if (closed) return;
      closed = true;
      await context.close().catch(() => {});
      await rm(userDataDir, { recursive: true, force: true, maxRetries: 3 });
    },
  };
}

/**
 * Records what a page does: `errors` (console errors and uncaught exceptions),
 * `console` (every message), `responses` ({url, status, contentType}),
 * `failed` (requests that got no response).
 */
export function watchPage(page) {
  const seen = { errors: [], console: [], responses: [], failed: [] };
  page.on('console', (message) => {
    seen.console.push(`${message.type()}: ${message.text()}`);
    if (message.type() === 'error') seen.errors.push(message.text());
  });
  page.on('pageerror', (error) => seen.errors.push(`uncaught: ${error.message}`));
  page.on('requestfailed', (request) => seen.failed.push(`${request.url()}: ${request.failure()?.errorText}`));
  page.on('response', (response) =>
    seen.responses.push({ url: response.url(), status: response.status(), contentType: response.headers()['content-type'] }),
  );
  return seen;
}

/**
 * Serves `root` (and the in-memory `files`, keyed by URL path) on 127.0.0.1
 * at a free port with the repository's static server (the one `npm start`
 * uses).  Resolves to { url (http://127.0.0.1:port, no trailing '/'), requests, close() } where
 * `requests` lists every path asked for.
 * @param {string} root folder to serve
 * @param {{ files?: Record<string, string | Uint8Array> }} [options]
 */
export async function serveStatic(root, { files = {} } = {}) {
  const server = await serveFolder(root, { files });
  return { url: `http://127.0.0.1:${server.port}`, requests: server.requests, close: server.close };
}
