// The JavaScript reference pages, from the d.ts files as scripts/docs/js-api.mjs
// reads them: one page per declaration file (js/<file>.html), each member
// with its signatures, its TSDoc and its examples (shown with the import line
// they run with), and the list of what has no documentation.
import { Marked } from 'marked';
import { escapeHtml } from './site.mjs';
import { importLine } from './js-examples.mjs';
import { apiOwners, valueNames } from './js-api.mjs';

const inline = new Marked({ gfm: true });

/** The anchor of a declaration on its page: a member of an API interface by its name, another member as Owner.name. */
export const anchorOf = (d, owners = new Set(['Quatkit'])) =>
  d.owner && !owners.has(d.owner) ? `${d.owner}.${d.name}` : d.owner ? d.name : `${d.kind === 'type' || d.kind === 'interface' ? 'type-' : ''}${d.name}`;
export const pageOf = (file) => `js/${file.replace(/\.d\.c?ts$/, '')}.html`;

/** TSDoc text as HTML: Markdown, {@link X} to X's anchor. */
function docHtml(text, known) {
  const linked = text.replace(/\{@link\s+(\w+)\s*\}/g, (all, name) => (known.has(name) ? `[\`${name}\`](#${known.get(name)})` : `\`${name}\``));
  return inline.parse(linked);
}

/** Renders one d.ts file's page body; returns { body, entries (for the search index) }. */
export function jsPage(parsed, { api }) {
  const entry = api.entries.find((e) => e.types === parsed.file);
  const specifier = entry?.specifier ?? 'quatkit';
  const names = valueNames(api.files.find((f) => f.file === (entry?.types ?? 'quatkit.d.ts')) ?? parsed);
  const owners = apiOwners(api);
  const known = new Map(parsed.declarations.filter((d) => !d.owner || owners.has(d.owner)).map((d) => [d.name, anchorOf(d, owners)]));
  const page = pageOf(parsed.file);
  const search = [];
  const section = (d) => {
    const id = anchorOf(d, owners);
    const title = d.owner && !owners.has(d.owner) ? `${d.owner}.${d.name}` : d.name;
    search.push({ t: title, u: `${page}#${id}`, k: `JS ${d.kind}`, d: d.doc.split('\n')[0].slice(0, 160) });
    const examples = d.examples
      .map((ex) => `<figure class="example"><figcaption>Example</figcaption><pre><code class="language-js">${escapeHtml(importLine(ex.code, names, specifier) + ex.code.trimEnd())}</code></pre></figure>`)
      .join('\n');
    return `<section class="decl" id="${id}">
  <h3><a class="anchor" href="#${id}">#</a><code>${escapeHtml(title)}</code> <span class="kind">${escapeHtml(d.kind)}</span></h3>
  ${d.signatures.map((s) => `<pre class="signature"><code>${escapeHtml(s.replace(/\s+/g, ' '))}</code></pre>`).join('\n  ')}
  <div class="doc">${d.doc ? docHtml(d.doc, known) : '<p class="missing">Not documented.</p>'}</div>
  ${examples}
</section>`;
  };
  const top = parsed.declarations.filter((d) => !d.owner);
  const members = (owner) => parsed.declarations.filter((d) => d.owner === owner);
  const parts = [`<h1><code>${escapeHtml(specifier)}</code> <small>(${escapeHtml(parsed.file)})</small></h1>`];
  const apis = top.filter((d) => owners.has(d.name) && d.kind === 'interface');
  const toc = [];
  for (const api0 of apis) {
    parts.push(`<h2 id="api-${api0.name}">The API: <code>${escapeHtml(api0.name)}</code></h2>`, `<div class="doc">${docHtml(api0.doc, known)}</div>`);
    parts.push(`<p>Each example runs as shown (<code>npm test -- docs</code>); <code>// →</code> lines are what it prints.</p>`);
    let group = null;
    for (const m of members(api0.name)) {
      if (m.group !== group) {
        group = m.group;
        const gid = `group-${api0.name}-${group.replace(/\W+/g, '-')}`;
        toc.push(`<li><a href="#${gid}">${escapeHtml(group || 'general')}</a></li>`);
        parts.push(`<h2 id="${gid}">${escapeHtml(group || 'general')}</h2>`);
      }
      parts.push(section(m));
    }
  }
  const others = top.filter((d) => !apis.includes(d));
  const functions = others.filter((d) => ['function', 'const', 'class'].includes(d.kind));
  const types = others.filter((d) => !functions.includes(d));
  if (functions.length) {
    toc.push('<li><a href="#loading">loading and errors</a></li>');
    parts.push('<h2 id="loading">Loading and errors</h2>', ...functions.map((d) => [section(d), ...members(d.name).map(section)].join('\n')));
  }
  if (types.length) {
    toc.push('<li><a href="#types">types</a></li>');
    parts.push('<h2 id="types">Types</h2>', ...types.map((d) => [section(d), ...members(d.name).map(section)].join('\n')));
  }
  return { body: `<nav class="toc"><ol>${toc.join('')}</ol></nav>\n${parts.join('\n')}`, search, page };
}

/**
 * What has no doc text: exported declarations, every member of the API (`Quatkit`, and any interface a
 * d.ts binds to module exports), and the methods and
 * constructors of the other interfaces and classes (their data fields are described by the type's own doc).
 */
export function undocumentedJs(api) {
  const owners = apiOwners(api);
  const needsDoc = (d) => !d.owner || owners.has(d.owner) || ['method', 'constructor'].includes(d.kind) || d.name === 'constructor';
  return api.files.flatMap((f) => f.declarations.filter((d) => needsDoc(d) && !d.doc).map((d) => `wasm/${f.file}:${d.line}: ${d.owner ? `${d.owner}.` : ''}${d.name}`));
}
