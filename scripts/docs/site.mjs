// The pages of the documentation site that are not Doxygen's: the layout
// every page shares, Markdown rendering (marked) with heading anchors, and the
// mapping of the repository's documents to pages.
import { Marked } from 'marked';

export const escapeHtml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** GitHub's heading anchors: lower case, punctuation dropped, spaces to dashes. */
export const slug = (text) =>
  text
    .toLowerCase()
    .replace(/<[^>]+>/g, '')
    .replace(/&[a-z]+;|&#\d+;/g, '')
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .trim()
    .replace(/\s/g, '-');

/**
 * The repository's documents that become pages: source path → page (relative to the site's root).
 * Markdown is rendered; text files are shown as they are.  A link to any other repository file is a broken link.
 */
export function documentPages(guides) {
  const pages = {};
  // The guides a user reads first, in this order, then the other docs/ files, then the project's pages.
  const first = ['docs/conventions.md', 'docs/coming-from.md', 'docs/reference-sheet.md', 'docs/quaternions-reference-sheet.fr.txt', 'docs/hardening.md'];
  const titles = { 'docs/quaternions-reference-sheet.fr.txt': 'The reference sheet itself (French, as written)' };
  for (const file of [...first.filter((f) => guides.includes(f)), ...guides.filter((f) => !first.includes(f))]) {
    const name = file.replace(/^docs\//, '').replace(/\.(md|txt)$/, '').replace(/\./g, '-');
    pages[file] = { page: `guides/${name}.html`, text: file.endsWith('.txt'), title: titles[file] };
  }
  // The error policy, as the README states it (its section, not a copy): after the reference sheet.
  const policy = { 'README.md#errors-and-degenerate-input': { page: 'guides/errors.html', title: 'The error policy', section: ['README.md', 'Errors and degenerate input'] } };
  const ordered = Object.entries(pages);
  const at = ordered.findIndex(([f]) => f === 'docs/hardening.md');
  ordered.splice(at < 0 ? ordered.length : at, 0, ...Object.entries(policy));
  for (const k of Object.keys(pages)) delete pages[k];
  Object.assign(pages, Object.fromEntries(ordered));
  Object.assign(pages, {
    'README.md': { page: 'guides/readme.html', title: 'Overview (README)' },
    'CONTRIBUTING.md': { page: 'guides/contributing.html', title: 'Contributing' },
    'bench/results.md': { page: 'guides/bench-results.html', title: 'Benchmark results' },
    LICENSE: { page: 'guides/license.html', title: 'License', text: true },
  });
  return pages;
}

/**
 * A Markdown renderer whose relative links to repository documents point at their pages, and whose
 * code spans that name a function of the API (`slerp`, `compose(second, first)`, `quatkit::to_mat3`)
 * link to its reference: `symbols` maps a name to its page in the site.  The documents stay plain
 * Markdown that reads (and links) the same in the repository and in the npm package.
 */
export function markdown({ source, pages, toSite, broken, symbols = new Map() }) {
  const marked = new Marked({ gfm: true });
  const ids = new Map();
  marked.use({
    renderer: {
      heading({ tokens, depth }) {
        const html = this.parser.parseInline(tokens);
        let id = slug(html);
        const n = ids.get(id) ?? 0;
        ids.set(id, n + 1);
        if (n) id = `${id}-${n}`;
        return `<h${depth} id="${id}"><a class="anchor" href="#${id}">#</a>${html}</h${depth}>\n`;
      },
      codespan({ text }) {
        const html = `<code>${text}</code>`; // marked has escaped `text` already
        const name = text.replace(/&[a-z]+;/g, '').match(/^(?:quatkit::)?([A-Za-z_]\w*)(?:\(.*\))?$/)?.[1];
        return name && symbols.has(name) && !this.inLink ? `<a href="${escapeHtml(toSite(symbols.get(name)))}">${html}</a>` : html;
      },
      link({ href, title, tokens }) {
        this.inLink = true;
        const inner = this.parser.parseInline(tokens);
        this.inLink = false;
        return `<a href="${escapeHtml(resolveLink(href, { source, pages, toSite, broken }))}"${title ? ` title="${escapeHtml(title)}"` : ''}>${inner}</a>`;
      },
    },
  });
  return (text) => marked.parse(text);
}

/** A link of repository file `source` as a link of the site: documents to their pages, anchors kept. */
export function resolveLink(href, { source, pages, toSite, broken }) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(href) || href.startsWith('#')) return href;
  const [file, anchor] = href.split('#');
  const dir = source.includes('/') ? source.slice(0, source.lastIndexOf('/') + 1) : '';
  const target = normalize(dir + file);
  // A page the build generates (the references), named by its path in the site.
  if (/^(js|cpp)\//.test(target)) return toSite(target) + (anchor ? `#${anchor}` : '');
  const page = pages[target];
  if (!page) {
    broken.push(`${source}: a link to ${href}, which is not a page of the site`);
    return href;
  }
  return toSite(page.page) + (anchor ? `#${anchor}` : '');
}

const normalize = (p) => {
  const parts = [];
  for (const part of p.split('/')) {
    if (part === '..') parts.pop();
    else if (part !== '.' && part !== '') parts.push(part);
  }
  return parts.join('/');
};

/** The path from page `from` to page `to` (both relative to the site's root). */
export function relative(from, to) {
  const up = from.split('/').length - 1;
  return '../'.repeat(up) + to;
}

/** A page of the site: the shared header (navigation and search), then `body`. */
export function layout({ page, title, body, nav }) {
  const r = (to) => relative(page, to);
  const links = nav.map(({ href, label }) => `<a href="${r(href)}"${href === page ? ' aria-current="page"' : ''}>${escapeHtml(label)}</a>`).join('\n      ');
  return `<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <meta name="viewport" content="width=device-width, initial-scale=1">
  <title>${escapeHtml(title)} — quatkit</title>
  <link rel="icon" href="${r('favicon.svg')}" type="image/svg+xml">
  <link rel="stylesheet" href="${r('assets/docs.css')}">
  <script defer src="${r('assets/search-index.js')}"></script>
  <script defer src="${r('assets/search.js')}" data-root="${r('')}"></script>
</head>
<body>
  <header class="site">
    <a class="brand" href="${r('index.html')}">quatkit docs</a>
    <nav>
      ${links}
    </nav>
    <div class="search">
      <label for="search-box" class="visually-hidden">Search</label>
      <input id="search-box" type="search" placeholder="Search functions, guides…" autocomplete="off">
      <ol id="search-results" hidden></ol>
    </div>
  </header>
  <main>
${body}
  </main>
</body>
</html>
`;
}
