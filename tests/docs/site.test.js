// The documentation site as it is served: `npm start`'s server (the
// playground at /, build/docs at /docs/), loaded in Debian's Chromium.
//  - the build reports no problem (no undocumented public symbol, no broken link);
//  - a broken link and an undocumented declaration are reported (the checks can fail);
//  - every page is reachable from the index (its links followed as served), and
//    in Chromium our pages and one page of each kind Doxygen makes (index,
//    namespace, header, header source, type, lists) load with no console error
//    or failed request, Doxygen's search box included;
//  - the search finds a function of each language and a guide.
// Needs the site (`npm test -- docs` builds it; otherwise this builds it).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildSite, docsOut } from '../../scripts/docs/build.mjs';
import { checkLinks, filesUnder, linksOf } from '../../scripts/docs/links.mjs';
import { readDeclarationFile } from '../../scripts/docs/js-api.mjs';
import { undocumentedJs } from '../../scripts/docs/js-reference.mjs';
import { serveFolder } from '../../scripts/static-server.mjs';
import { launchChromium, watchPage } from '../browser/chromium.js';

const root = fileURLToPath(new URL('../..', import.meta.url));
let browser;
let server;
let work;

before(async () => {
  if (!existsSync(path.join(docsOut, 'index.html'))) await buildSite({ quiet: true });
  work = await mkdtemp(path.join(os.tmpdir(), 'quatkit-docs-'));
  const web = path.join(root, 'build', 'web');
  server = await serveFolder(existsSync(path.join(web, 'index.html')) ? web : work, { mounts: { '/docs/': docsOut } });
  browser = await launchChromium();
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (work) await rm(work, { recursive: true, force: true });
});

test('the docs build reports no undocumented symbol and no broken link', async () => {
  const out = path.join(work, 'site');
  const { problems, figures } = await buildSite({ out, quiet: true });
  assert.deepEqual(problems, []);
  assert.equal(figures.js.withExample, figures.js.functions, `JS functions without an example: ${figures.js.missing.join(', ')}`);
});

test('a broken link, a missing anchor and a link out of the site are reported', async () => {
  const site = path.join(work, 'broken');
  await mkdir(path.join(site, 'guides'), { recursive: true });
  await writeFile(path.join(site, 'index.html'), '<a href="guides/a.html#here">a</a> <a href="guides/b.html">b</a> <a href="../secret.txt">c</a> <a href="https://example.org/">ok</a>');
  await writeFile(path.join(site, 'guides', 'a.html'), '<h1 id="there">a</h1><a href="../index.html">back</a>');
  const problems = checkLinks(site);
  assert.equal(problems.length, 3, problems.join('\n'));
  assert.match(problems.join('\n'), /guides\/a\.html#here \(no #here there\)/);
  assert.match(problems.join('\n'), /guides\/b\.html \(no such file\)/);
  assert.match(problems.join('\n'), /secret\.txt \(outside the site\)/);
});

test('an undocumented declaration or API member is reported', async () => {
  const file = path.join(work, 'extra.d.ts');
  await writeFile(file, '/** Documented. */\nexport function a(): void;\nexport function b(): void;\nexport interface Quatkit {\n  /** Documented. */\n  c(): void;\n  d(): void;\n}\n');
  const parsed = readDeclarationFile(file);
  const problems = undocumentedJs({ files: [parsed] });
  assert.deepEqual(problems.map((p) => p.replace(/^.*: /, '')), ['b', 'Quatkit', 'Quatkit.d']);
});

test('every page is reachable from the index, and none logs a console error in Chromium', async () => {
  // Reachability: every link of every page, followed from the index (the files themselves, as served).
  const base = `${server.url}docs/`;
  const reached = new Set();
  const queue = ['index.html'];
  while (queue.length) {
    const rel = queue.shift();
    if (reached.has(rel)) continue;
    reached.add(rel);
    const html = await (await fetch(base + rel)).text();
    for (const link of linksOf(html)) {
      const target = new URL(link, base + rel);
      if (target.origin !== new URL(base).origin || !target.pathname.startsWith('/docs/') || !target.pathname.endsWith('.html')) continue;
      const next = target.pathname.slice('/docs/'.length);
      if (!reached.has(next)) queue.push(next);
    }
  }
  const pages = filesUnder(docsOut)
    .filter((f) => f.endsWith('.html') && !f.includes(`${path.sep}cpp${path.sep}search${path.sep}`))
    .map((f) => path.relative(docsOut, f).split(path.sep).join('/'));
  assert.deepEqual(pages.filter((p) => !reached.has(p)), [], 'pages no link leads to');
  assert.ok(pages.length > 100, `only ${pages.length} pages`);

  // Chromium: every page of ours, and one page of each kind Doxygen makes (they share its templates and scripts).
  const kinds = new Map();
  for (const p of pages) {
    const kind = p.startsWith('cpp/') ? p.replace(/^cpp\/(struct|class|namespace)?.*?(_8hpp_source|_8hpp|)\.html$/, '$1$2') || p : p;
    if (!kinds.has(kind) || !p.startsWith('cpp/')) kinds.set(kind === p ? p : kind, p);
  }
  const toLoad = [...new Set([...kinds.values(), 'cpp/index.html', 'cpp/namespacequatkit.html', 'cpp/files.html', 'cpp/annotated.html'])];
  const page = await browser.newPage();
  const seen = watchPage(page);
  const errors = [];
  for (const rel of toLoad) {
    const before = seen.errors.length;
    const response = await page.goto(base + rel, { waitUntil: 'load' });
    assert.equal(response.status(), 200, rel);
    if (seen.errors.length > before) errors.push(`${rel}: ${seen.errors.slice(before).join(' | ')}`);
  }
  // Doxygen's own search box loads its result frames.
  await page.goto(`${base}cpp/index.html`);
  const frameLoaded = page.waitForResponse((r) => r.url().includes('/docs/cpp/search/') && r.url().includes('.html'));
  await page.click('#MSearchField');
  await page.keyboard.type('slerp');
  await frameLoaded;
  const frame = await (await page.waitForSelector('#MSearchResults')).contentFrame();
  // Its script shows the entries that match what was typed.
  await frame.waitForFunction(() => [...document.querySelectorAll('.SRSymbol')].some((a) => a.textContent === 'slerp' && a.offsetParent !== null));
  await page.close();
  assert.deepEqual(errors, []);
  assert.deepEqual(seen.errors, []);
  // A request still running when the next page is opened is aborted (the favicon, typically): not a failure.
  assert.deepEqual(seen.failed.filter((f) => !f.endsWith('net::ERR_ABORTED')), []);
  assert.deepEqual(seen.responses.filter((r) => r.status >= 400), []);
});

test('the search finds a JS function, a C++ function and a guide', async () => {
  const page = await browser.newPage();
  const seen = watchPage(page);
  await page.goto(`${server.url}docs/guides/readme.html`);
  const results = async (query) => {
    await page.fill('#search-box', query);
    return page.$$eval('#search-results a', (as) => as.map((a) => a.getAttribute('href')));
  };
  assert.ok((await results('slerp')).includes('../js/quatkit.html#slerp'));
  assert.ok((await results('from_axis_angle')).some((href) => href.startsWith('../cpp/namespacequatkit.html#')));
  assert.ok((await results('conventions')).some((href) => href.startsWith('../guides/conventions.html')));
  await page.click('#search-results a[href^="../guides/conventions.html"]');
  await page.waitForURL(/conventions\.html/);
  assert.deepEqual(seen.errors, []);
  await page.close();
});

test('the playground page links to the documentation and npm start serves it at /docs/', async () => {
  const html = (await import('node:fs')).readFileSync(path.join(root, 'web', 'index.html'), 'utf8');
  assert.match(html, /href="\.\/docs\/"/);
  const response = await fetch(`${server.url}docs`, { redirect: 'manual' });
  assert.equal(response.status, 301);
  assert.equal(response.headers.get('location'), '/docs/');
  assert.equal((await fetch(`${server.url}docs/`)).status, 200);
  // The mounted folder is a boundary like the served one: no way out of it.
  assert.equal((await fetch(`${server.url}docs/..%2F..%2Fpackage.json`)).status, 403);
});
