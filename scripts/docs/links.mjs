// The link check of the documentation site: every relative href / src of
// every page must name a file of the site, and its #anchor an id (or a
// name) of that page.  Links out of the site are allowed only to the pages
// it is served beside (the playground).
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';

/** Every file under `dir`, as absolute paths. */
export function filesUnder(dir) {
  const out = [];
  const visit = (d) => {
    for (const e of readdirSync(d)) {
      const p = path.join(d, e);
      if (statSync(p).isDirectory()) visit(p);
      else out.push(p);
    }
  };
  visit(dir);
  return out;
}

/** The relative links of an HTML text: [{ url, attribute }]. */
export function linksOf(html) {
  const text = html.replace(/<script\b[^>]*>[\s\S]*?<\/script>/gi, (s) => s.replace(/>[\s\S]*</, '><'));
  const out = [];
  for (const m of text.matchAll(/\s(href|src)\s*=\s*("([^"]*)"|'([^']*)')/gi)) {
    const url = (m[3] ?? m[4]).replace(/&amp;/g, '&');
    if (url === '' || /^[a-z][a-z0-9+.-]*:/i.test(url) || url.startsWith('//')) continue;
    out.push(url);
  }
  return out;
}

const idsCache = new Map();
function idsOf(file) {
  if (!idsCache.has(file)) {
    const html = readFileSync(file, 'utf8');
    idsCache.set(file, new Set([...html.matchAll(/\s(?:id|name)\s*=\s*"([^"]+)"/g)].map((m) => m[1])));
  }
  return idsCache.get(file);
}

/**
 * Checks every .html page under `site`; returns the problems, each as "page: link (why)".
 * `outside`: links out of the site that are allowed, relative to the site's folder ('../index.html').
 */
export function checkLinks(site, { outside = [] } = {}) {
  idsCache.clear();
  const allowed = new Set(outside.map((o) => path.resolve(site, o)));
  const problems = [];
  for (const page of filesUnder(site).filter((f) => f.endsWith('.html'))) {
    const html = readFileSync(page, 'utf8');
    for (const url of linksOf(html)) {
      const [rawPath, anchor] = url.split('#');
      const clean = decodeURIComponent(rawPath.split('?')[0]);
      let target = clean === '' ? page : path.resolve(path.dirname(page), clean);
      if (clean.endsWith('/')) target = path.join(target, 'index.html');
      const where = `${path.relative(site, page)}: ${url}`;
      if (allowed.has(target)) continue;
      if (!target.startsWith(site + path.sep)) {
        problems.push(`${where} (outside the site)`);
        continue;
      }
      if (!existsSync(target)) {
        problems.push(`${where} (no such file)`);
        continue;
      }
      if (anchor && target.endsWith('.html') && !idsOf(target).has(decodeURIComponent(anchor))) problems.push(`${where} (no #${anchor} there)`);
    }
  }
  return problems;
}
