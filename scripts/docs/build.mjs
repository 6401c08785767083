// `npm run build:docs`: the documentation site, one static folder with
// relative paths, build/docs/:
//   index.html            the index: every page, the coverage figures
//   js/<file>.html        the JavaScript reference, one page per wasm/*.d.ts (scripts/docs/js-reference.mjs)
//   cpp/                  the C++ reference, Doxygen over core/include/quatkit (docs/site/Doxyfile)
//   guides/<name>.html    docs/*.md and *.txt, the README, CONTRIBUTING, the benchmark results
//   assets/               the style, and the client-side search (search.js over search-index.js)
// It fails (exit 1, or a BuildFailure from buildDocs()) on an undocumented
// public symbol (JS: a declaration or member without TSDoc; C++: a function
// quatkit.hpp exports that Doxygen has no text for) and on a broken link
// (a relative link to a file or an anchor the site does not have).  The
// examples are run by tests/docs/ (scripts/docs/js-examples.mjs, cpp-examples.mjs).
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { apiFunctions, readJsApi } from './js-api.mjs';
import { anchorOf, jsPage, undocumentedJs, pageOf } from './js-reference.mjs';
import { cppDocumented, cppExamples, cppExports } from './cpp-api.mjs';
import { documentPages, escapeHtml, layout, markdown, relative, slug } from './site.mjs';
import { checkLinks } from './links.mjs';
import { writeDiagrams } from './diagrams.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
export const docsOut = path.join(root, 'build', 'docs');
const siteSource = path.join(root, 'docs', 'site');

export class DocsFailure extends Error {}

const write = (file, text) => {
  mkdirSync(path.dirname(file), { recursive: true });
  writeFileSync(file, text);
};

/** Runs Doxygen with docs/site/Doxyfile: HTML into build/docs/cpp, XML into build/docs-doxygen/xml. */
function doxygen(docsOut, doxygenOut) {
  if (spawnSync('doxygen', ['--version']).status !== 0) {
    throw new DocsFailure('doxygen is not installed (Debian: apt-get install -y doxygen; `npm test -- docs` installs it)');
  }
  rmSync(doxygenOut, { recursive: true, force: true });
  const config = [
    readFileSync(path.join(siteSource, 'Doxyfile'), 'utf8'),
    `INPUT = ${path.join(root, 'core', 'include', 'quatkit')} ${path.join(siteSource, 'cpp-mainpage.dox')}`,
    `STRIP_FROM_PATH = ${path.join(root, 'core', 'include')}`,
    `STRIP_FROM_INC_PATH = ${path.join(root, 'core', 'include')}`,
    `OUTPUT_DIRECTORY = ${doxygenOut}`,
    `HTML_OUTPUT = ${path.join(docsOut, 'cpp')}`,
    `XML_OUTPUT = ${path.join(doxygenOut, 'xml')}`,
  ].join('\n');
  const r = spawnSync('doxygen', ['-'], { input: config, cwd: root, encoding: 'utf8' });
  if (r.status !== 0) throw new DocsFailure(`doxygen failed:\n${r.stderr}`);
  // The main page's own "file reference" page: nothing links to it (it is the index, cpp/index.html).
  rmSync(path.join(docsOut, 'cpp', 'cpp-mainpage_8dox.html'), { force: true });
  // Doxygen 1.9 has no favicon option: without one a browser asks the server for /favicon.ico.
  for (const [dir, up] of [['cpp', '../'], [path.join('cpp', 'search'), '../../']]) {
    for (const f of readdirSync(path.join(docsOut, dir)).filter((n) => n.endsWith('.html'))) {
      const file = path.join(docsOut, dir, f);
      writeFileSync(file, readFileSync(file, 'utf8').replace('<head>', `<head>\n<link rel="icon" href="${up}favicon.svg" type="image/svg+xml">`));
    }
  }
  return { xml: path.join(doxygenOut, 'xml'), warnings: r.stderr.split('\n').filter(Boolean) };
}

/** The C++ API's figures and problems: exported functions, documented ones, examples. */
export function cppCoverage(xmlDir) {
  const exported = cppExports(root);
  const documented = cppDocumented(xmlDir);
  const examples = cppExamples(root);
  const withExample = new Set(examples.map((e) => e.name));
  const problems = [];
  for (const [name, header] of exported) {
    const d = documented.get(name);
    if (!d) problems.push(`core/include/${header}: ${name} is exported by quatkit.hpp but not in the C++ reference`);
    else if (!d.documented) problems.push(`core/include/${header}: ${name} has no documentation`);
  }
  return { exported, documented, examples, withExample: [...exported.keys()].filter((n) => withExample.has(n)), problems };
}

const guideFiles = () =>
  readdirSync(path.join(root, 'docs'))
    .filter((f) => /\.(md|txt)$/.test(f))
    .sort()
    .map((f) => `docs/${f}`);

const titleOf = (text, fallback) => text.match(/^# (.+)$/m)?.[1].replace(/`/g, '') ?? fallback;

/** Builds the site (needs dist/: the pictures are drawn with the package); resolves to { problems, figures }.  Writes the site even when there are problems. */
export async function buildSite({ out = docsOut, quiet = false } = {}) {
  return buildInto(out, `${out}-doxygen`, quiet);
}

async function buildInto(docsOut, doxygenOut, quiet) {
  const log = quiet ? () => {} : (m) => console.log(m);
  rmSync(docsOut, { recursive: true, force: true });
  mkdirSync(docsOut, { recursive: true });
  const problems = [];
  const search = [];

  const nav = [
    { href: 'index.html', label: 'Index' },
    { href: 'guides/conventions.html', label: 'Conventions' },
    { href: 'js/quatkit.html', label: 'JavaScript' },
    { href: 'cpp/index.html', label: 'C++' },
    { href: 'guides/coming-from.html', label: 'Coming from…' },
    { href: 'guides/reference-sheet.html', label: 'Reference sheet' },
    { href: '../index.html', label: 'Playground' },
  ];

  // ---- JavaScript ----
  const api = readJsApi(root);
  problems.push(...undocumentedJs(api).map((s) => `${s} has no documentation`));
  const jsFiles = [];
  for (const parsed of api.files) {
    if (parsed.declarations.length === 0) continue; // re-exports only (create.d.ts): listed on the index
    const { body, search: s, page } = jsPage(parsed, { api });
    search.push(...s);
    jsFiles.push({ parsed, page });
    write(path.join(docsOut, page), layout({ page, title: `JavaScript: ${parsed.file}`, body, nav }));
  }
  const jsMembers = apiFunctions(api);
  const jsWithExample = jsMembers.filter((d) => d.examples.length > 0);

  // ---- C++ ----
  const { xml, warnings } = doxygen(docsOut, doxygenOut);
  for (const w of warnings) if (/warning/.test(w) && !quiet) console.warn(`[quatkit] doxygen: ${w}`);
  const cpp = cppCoverage(xml);
  problems.push(...cpp.problems);
  for (const [name, d] of cpp.documented) {
    if (cpp.exported.has(name) || /interop\//.test(d.file)) search.push({ t: name, u: `cpp/${d.page}`, k: 'C++ function', d: d.file });
  }

  // ---- guides, their pictures drawn with the package (scripts/docs/diagrams.mjs) ----
  // A code span naming a function links to its reference: the JS name first (camelCase), then the C++ one.
  const symbols = new Map();
  for (const d of jsMembers) symbols.set(d.name, `${pageOf(jsFiles.find((j) => j.parsed.declarations.includes(d))?.parsed.file ?? 'quatkit.d.ts')}#${d.owner ? d.name : anchorOf(d)}`);
  for (const [name, d] of cpp.documented) if (!symbols.has(name) && !name.includes('::')) symbols.set(name, `cpp/${d.page}`);
  await writeDiagrams(path.join(docsOut, 'guides', 'img'));
  const pages = documentPages(guideFiles());
  for (const [source, p] of Object.entries(pages)) {
    if (p.section) {
      // One section of a document (its links resolve from that document), with a pointer to the rest.
      const [from, heading] = p.section;
      const whole = readFileSync(path.join(root, from), 'utf8');
      const start = whole.indexOf(`\n## ${heading}\n`);
      if (start < 0) throw new DocsFailure(`${from} has no section "## ${heading}" (the page ${p.page} shows it)`);
      const end = whole.indexOf('\n## ', start + 1);
      p.textContent = `# ${p.title}\n\nThe README's section [${heading}](${from}#${slug(heading)}), as it is; how it is tested: [hardening](docs/hardening.md).\n${whole.slice(start, end < 0 ? undefined : end).replace(/^## /m, '## ')}`;
      p.source = from;
      continue;
    }
    const text = readFileSync(path.join(root, source), 'utf8');
    p.title ??= p.text ? path.basename(source) : titleOf(text, source);
    p.textContent = text;
  }
  for (const [source, p] of Object.entries(pages)) {
    const toSite = (to) => relative(p.page, to);
    let body;
    if (p.text) {
      body = `<h1>${escapeHtml(p.title)}</h1>\n<p class="source">The file <code>${escapeHtml(source)}</code> as it is.</p>\n<pre class="text">${escapeHtml(p.textContent)}</pre>`;
    } else {
      body = markdown({ source: p.source ?? source, pages, toSite, broken: problems, symbols })(p.textContent);
      for (const m of p.textContent.matchAll(/^#{1,3} (.+)$/gm)) {
        const heading = m[1].replace(/`/g, '');
        search.push({ t: heading, u: `${p.page}#${slug(inlineText(m[1]))}`, k: 'guide', d: p.title });
      }
    }
    search.push({ t: p.title, u: p.page, k: 'page', d: source });
    write(path.join(docsOut, p.page), layout({ page: p.page, title: p.title, body, nav }));
  }

  // ---- assets, index ----
  mkdirSync(path.join(docsOut, 'assets'), { recursive: true });
  for (const f of ['docs.css', 'search.js']) copyFileSync(path.join(siteSource, f), path.join(docsOut, 'assets', f));
  copyFileSync(path.join(root, 'web', 'favicon.svg'), path.join(docsOut, 'favicon.svg'));
  write(path.join(docsOut, 'assets', 'search-index.js'), `// Generated by scripts/docs/build.mjs: every page, heading and function of the site.\nwindow.QUATKIT_SEARCH = ${JSON.stringify(search)};\n`);

  const figures = {
    js: { functions: jsMembers.length, withExample: jsWithExample.length, examples: jsMembers.reduce((n, d) => n + d.examples.length, 0), missing: jsMembers.filter((d) => !d.examples.length).map((d) => d.name) },
    cpp: { functions: cpp.exported.size, withExample: cpp.withExample.length, examples: cpp.examples.length, missing: [...cpp.exported.keys()].filter((n) => !cpp.withExample.includes(n)) },
  };
  write(path.join(docsOut, 'coverage.json'), `${JSON.stringify(figures, null, 2)}\n`);
  const guideLinks = Object.entries(pages)
    .map(([source, p]) => `<li><a href="${p.page}">${escapeHtml(p.title)}</a> <small><code>${escapeHtml(source)}</code></small></li>`)
    .join('\n    ');
  const entryList = api.entries.map((e) => {
    const f = jsFiles.find((j) => j.parsed.file === e.types);
    return `<li><code>import … from '${escapeHtml(e.specifier)}'</code>: ${f ? `<a href="${f.page}">${escapeHtml(e.types)}</a>` : `the loader of <a href="${pageOf('quatkit.d.ts')}#createQuatkit">createQuatkit</a> (${escapeHtml(e.types)} re-exports it)`}</li>`;
  });
  // Declaration files no ES entry names (index.d.cts: require('quatkit')).
  for (const f of jsFiles.filter((j) => !api.entries.some((e) => e.types === j.parsed.file))) {
    entryList.push(`<li><a href="${f.page}">${escapeHtml(f.parsed.file)}</a>${f.parsed.file.endsWith('.d.cts') ? ` (<code>require('quatkit')</code>)` : ''}</li>`);
  }
  const body = `<h1>quatkit documentation</h1>
<p>Quaternions and 3-D rotations: one C++17 core, exact at the edges, for C++, JavaScript (WebAssembly) and the browser.
Everything here is generated from the sources by <code>npm run build:docs</code>; every example is run by <code>npm test -- docs</code>.</p>
<h2 id="guides">Guides</h2>
<ul>
    ${guideLinks}
</ul>
<h2 id="javascript">JavaScript reference</h2>
<ul>
    ${entryList.join('\n    ')}
</ul>
<p>${figures.js.functions} functions and values of the API, ${figures.js.withExample} with an example (${figures.js.examples} examples).</p>
<h2 id="cpp">C++ reference</h2>
<ul>
    <li><a href="cpp/index.html">The C++ reference</a> (Doxygen): <a href="cpp/namespacequatkit.html">namespace quatkit</a>, <a href="cpp/files.html">headers</a>, <a href="cpp/annotated.html">types</a></li>
</ul>
<p>${figures.cpp.functions} functions exported by <code>quatkit/quatkit.hpp</code>, ${figures.cpp.withExample} with an example (${figures.cpp.examples} examples).</p>
<h2 id="playground">Playground</h2>
<p><a href="../index.html">The playground</a>: edit quaternions, read their matrices, watch slerp move.</p>`;
  write(path.join(docsOut, 'index.html'), layout({ page: 'index.html', title: 'Documentation', body, nav }));

  // ---- links ----
  problems.push(...checkLinks(docsOut, { outside: ['../index.html', '../bench.html'] }));
  log(`[quatkit] docs: ${Object.keys(pages).length} guides, ${jsFiles.length} JS reference pages, the C++ reference; ` +
    `JS ${figures.js.withExample}/${figures.js.functions} functions with an example, C++ ${figures.cpp.withExample}/${figures.cpp.functions}`);
  return { problems, figures };
}

function inlineText(md) {
  return md.replace(/`([^`]*)`/g, '$1').replace(/\[([^\]]*)\]\([^)]*\)/g, '$1').replace(/[*_]/g, '');
}

/** What the site is made from: when one is newer than build/docs/index.html, the site is stale. */
export const docsInputs = () => ['wasm', 'core/include', 'docs', 'scripts/docs', 'README.md', 'CONTRIBUTING.md', 'bench/results.md', 'LICENSE', 'package.json'].map((p) => path.join(root, p));

/** For scripts/test.mjs and scripts/start.mjs: builds the site, throws a BuildFailure listing the problems. */
export async function buildDocs() {
  const { BuildFailure } = await import('../native.mjs');
  let result;
  try {
    result = await buildSite();
  } catch (error) {
    if (error instanceof DocsFailure) throw new BuildFailure(error.message);
    throw error;
  }
  if (result.problems.length) {
    console.error(result.problems.map((p) => `[quatkit] docs: ${p}`).join('\n'));
    throw new BuildFailure(`the docs build found ${result.problems.length} problem${result.problems.length > 1 ? 's' : ''}`);
  }
  return docsOut;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  // As `npm start` does: what the site is drawn with (dist/) and built with (Doxygen, clang) first.
  const { ensureNpmDependencies } = await import('../npm-dependencies.mjs');
  const { ensureSystemPackages, docsPackages } = await import('../system-packages.mjs');
  const { ensureDist } = await import('../web.mjs');
  const { exitOnBuildFailure } = await import('../native.mjs');
  ensureNpmDependencies();
  ensureSystemPackages(docsPackages, 'the documentation site');
  await exitOnBuildFailure(ensureDist);
  try {
    const { problems } = await buildSite();
    if (problems.length) {
      console.error(problems.map((p) => `[quatkit] docs: ${p}`).join('\n'));
      console.error(`[quatkit] docs: ${problems.length} problem${problems.length > 1 ? 's' : ''} (the site is in ${path.relative(root, docsOut)}/ anyway)`);
      process.exit(1);
    }
    console.log(`[quatkit] docs built in ${path.relative(root, docsOut)}/ (static, relative paths)`);
  } catch (error) {
    if (!(error instanceof DocsFailure)) throw error;
    console.error(`[quatkit] docs: ${error.message}`);
    process.exit(1);
  }
}
