// The JavaScript API as its hand-written declarations state it: every
// wasm/*.d.ts (a glob, so a new entry's d.ts is picked up without an edit),
// read into declarations with their TSDoc, the members of each interface
// included, and the `@example` blocks of each.
//
// Why not TypeDoc: the package's typescript devDependency is 7 (the native
// port), and TypeDoc 0.28 drives the JS compiler API of typescript ≤ 6; the
// d.ts files are hand-written in one regular shape (a doc comment, then one
// declaration ending in `;` or a `{ … }` body), which this reader follows, and
// tests/docs/api_lists.test.js checks what it reads against the runtime (the
// names of the created instance and of each entry's module), so a
// declaration it missed fails there.
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';

/**
 * One documented declaration.
 * @typedef {{ name: string, kind: string, group: string, doc: string, signatures: string[], examples: Example[], file: string, owner?: string }} Declaration
 * @typedef {{ code: string, expected: string, line: number }} Example
 */

/** The text of a `/** … *\/` comment without its stars. */
export function commentText(comment) {
  return comment
    .replace(/^\/\*\*/, '')
    .replace(/\*\/$/, '')
    .split('\n')
    .map((line) => line.replace(/^\s*\* ?/, ''))
    .join('\n')
    .trim();
}

/**
 * Splits a doc text into its description and its `@example` blocks.  An
 * example is a fenced ```js block after `@example`; its expected output is its
 * `// → ` lines, in order (what it prints with console.log).
 */
export function splitDoc(text, firstLine = 0) {
  const at = text.search(/^@example\b/m);
  const description = (at < 0 ? text : text.slice(0, at)).trim();
  const examples = [];
  if (at >= 0) {
    const tail = text.slice(at);
    for (const m of tail.matchAll(/```(?:js|ts|javascript)\n([\s\S]*?)```/g)) {
      const code = m[1];
      const expected = [...code.matchAll(/^\s*\/\/ → ?(.*)$/gm)].map((l) => l[1].trimEnd()).join('\n');
      const line = firstLine + text.slice(0, at + m.index).split('\n').length;
      examples.push({ code, expected, line });
    }
  }
  return { description, examples };
}

/** Index of the character after the declaration starting at `i`: its `;` (or a `{…}` body's `}`) at depth 0. */
function declarationEnd(src, i, { bodyEnds = false } = {}) {
  let depth = 0;
  for (let j = i; j < src.length; ++j) {
    const c = src[j];
    if (c === '/' && src[j + 1] === '/') j = src.indexOf('\n', j);
    else if (c === '/' && src[j + 1] === '*') j = src.indexOf('*/', j) + 1;
    else if (c === "'" || c === '"' || c === '`') j = src.indexOf(c, j + 1);
    else if (c === '(' || c === '{' || c === '[') ++depth;
    else if (c === ')' || c === '}' || c === ']') {
      --depth;
      if (depth === 0 && c === '}' && bodyEnds) return j + 1;
      if (depth < 0) return j;
    } else if (c === ';' && depth === 0) return j + 1;
    else if (c === '\n' && depth === 0 && bodyEnds === 'line') return j;
  }
  return src.length;
}

/** Walks a block (a file, or an interface body): yields { doc, text, group, line } for each declaration. */
function* declarations(src, offset, lineOf) {
  let group = '';
  let doc = null;
  let i = 0;
  while (i < src.length) {
    const rest = src.slice(i);
    const space = rest.match(/^\s+/);
    if (space) {
      i += space[0].length;
      continue;
    }
    if (rest.startsWith('/**')) {
      const end = src.indexOf('*/', i) + 2;
      doc = { text: src.slice(i, end), line: lineOf(offset + i) };
      i = end;
      continue;
    }
    if (rest.startsWith('//')) {
      const heading = rest.match(/^\/\/ ---- (.+?) ----/);
      if (heading) group = heading[1].replace(/\s*\(.*\)$/, '');
      i = src.indexOf('\n', i) + 1 || src.length;
      continue;
    }
    if (rest.startsWith('/*')) {
      i = src.indexOf('*/', i) + 2;
      continue;
    }
    const bodyEnds = /^(export\s+)?(declare\s+)?(interface|class|function|namespace|enum)\b/.test(rest);
    const end = declarationEnd(src, i, { bodyEnds });
    yield { doc, text: src.slice(i, end).trim(), group, at: offset + i, line: lineOf(offset + i) };
    doc = null;
    i = end;
  }
}

const lineCounter = (src) => (index) => src.slice(0, index).split('\n').length;

/** The name and kind of a top-level or member declaration's text. */
function nameOf(text) {
  if (/^export\s+default\s+\w+\s*;/.test(text)) return { kind: 'reexport', names: ['default'] };
  const t = text.replace(/^export\s+(default\s+)?/, '').replace(/^declare\s+/, '');
  let m;
  if ((m = t.match(/^(interface|class|type|function|enum|namespace)\s+(\w+)/))) return { kind: m[1], name: m[2] };
  if ((m = t.match(/^const\s+\{([\s\S]*?)\}\s*:\s*(\w+)/))) return { kind: 'bound', names: m[1].replace(/\/\/.*$/gm, '').split(',').map((s) => s.trim()).filter(Boolean), owner: m[2] };
  if ((m = t.match(/^(const|let|var)\s+(\w+)/))) return { kind: 'const', name: m[2] };
  if ((m = t.match(/^(type\s+)?\{([^}]*)\}\s*(from)?/))) return { kind: m[1] ? 'typereexport' : 'reexport', names: m[2].split(',').map((s) => s.trim().split(/\s+as\s+/).pop()).filter(Boolean) };
  if ((m = t.match(/^(readonly\s+)?(\w+)\s*(<[^(]*>)?\s*\(/))) return { kind: 'method', name: m[2] };
  if ((m = t.match(/^(readonly\s+)?(\w+)\??\s*:/))) return { kind: 'property', name: m[2] };
  if ((m = t.match(/^new\s*[<(]/))) return { kind: 'constructor', name: 'new' };
  return { kind: 'other' };
}

/**
 * Reads one d.ts file.  Returns { file, declarations: Declaration[], bound: { owner, names }[] }
 * where `bound` lists the `export declare const { a, b }: Owner` exports (an instance's members as module exports).
 */
export function readDeclarationFile(file) {
  const src = readFileSync(file, 'utf8');
  const lineOf = lineCounter(src);
  const out = [];
  const bound = [];
  const base = path.basename(file);
  for (const d of declarations(src, 0, lineOf)) {
    const n = nameOf(d.text);
    const doc = d.doc ? splitDoc(commentText(d.doc.text), d.doc.line - 1) : { description: '', examples: [] };
    if (n.kind === 'bound') {
      bound.push({ owner: n.owner, names: n.names, doc });
      continue;
    }
    if (n.kind === 'reexport') {
      bound.push({ owner: null, names: n.names, doc });
      continue;
    }
    // Only what the file exports is the API (a local helper type is not).
    if (!/^export\b/.test(d.text) && !/^declare\s/.test(d.text)) continue;
    if (!n.name) continue;
    const signature = n.kind === 'interface' || n.kind === 'class' ? d.text.slice(0, d.text.indexOf('{')).trim() : d.text;
    const previous = out.find((o) => o.name === n.name && !o.owner);
    if (previous && n.kind === 'function') {
      previous.signatures.push(signature);
      continue;
    }
    out.push({ name: n.name, kind: n.kind, group: d.group, doc: doc.description, examples: doc.examples, signatures: [signature], file: base, line: d.line });
    if (n.kind === 'interface' || n.kind === 'class') {
      const open = d.text.indexOf('{');
      const body = d.text.slice(open + 1, d.text.lastIndexOf('}'));
      for (const m of declarations(body, d.at + d.text.indexOf('{') + 1, lineOf)) {
        const mn = nameOf(m.text);
        if (!mn.name) continue;
        const mdoc = m.doc ? splitDoc(commentText(m.doc.text), m.doc.line - 1) : { description: '', examples: [] };
        const same = out.find((o) => o.owner === n.name && o.name === mn.name);
        if (same) {
          // An overload: one entry, every signature; a later doc adds to the first.
          same.signatures.push(m.text);
          if (mdoc.description) same.doc = same.doc ? `${same.doc}\n\n${mdoc.description}` : mdoc.description;
          same.examples.push(...mdoc.examples);
          continue;
        }
        out.push({ name: mn.name, kind: mn.kind, group: m.group, doc: mdoc.description, examples: mdoc.examples, signatures: [m.text], file: base, owner: n.name, line: m.line });
      }
    }
  }
  return { file: base, declarations: out, bound };
}

/** Every wasm/*.d.ts and *.d.cts of the repository (sorted, quatkit.d.ts first). */
export function declarationFiles(root) {
  const dir = path.join(root, 'wasm');
  return readdirSync(dir)
    .filter((f) => /\.d\.c?ts$/.test(f))
    .sort((a, b) => (a === 'quatkit.d.ts' ? -1 : b === 'quatkit.d.ts' ? 1 : a.localeCompare(b)))
    .map((f) => path.join(dir, f));
}

/**
 * The package's entries from package.json `exports`: { subpath ('quatkit', 'quatkit/create', …),
 * types (the wasm/*.d.ts it is declared by), runtime (the dist file) }, ES import condition.
 */
export function packageEntries(root) {
  const pkg = JSON.parse(readFileSync(path.join(root, 'package.json'), 'utf8'));
  const entries = [];
  for (const [key, value] of Object.entries(pkg.exports)) {
    const target = typeof value.types === 'string' ? value : value.import ?? value.default;
    if (typeof target !== 'object' || !target.types) continue;
    const specifier = key === '.' ? pkg.name : `${pkg.name}/${key.replace(/^\.\//, '')}`;
    entries.push({ specifier, types: path.basename(target.types), runtime: target.default });
  }
  return entries;
}

/** The whole documented JS API: { files: [{ file, declarations, bound }], entries }. */
export function readJsApi(root) {
  return { files: declarationFiles(root).map(readDeclarationFile), entries: packageEntries(root) };
}

/** The names a file exports as values (functions, consts, classes, and bound instance members). */
export function valueNames(parsed) {
  const names = parsed.declarations.filter((d) => !d.owner && ['function', 'const', 'class'].includes(d.kind)).map((d) => d.name);
  return [...names, ...parsed.bound.flatMap((b) => b.names)];
}

/** The interfaces whose members are the runtime API: `Quatkit` and any bound by `export declare const { … }: Owner`. */
export function apiOwners(api) {
  return new Set(['Quatkit', ...api.files.flatMap((f) => f.bound.map((b) => b.owner).filter(Boolean))]);
}

/**
 * The functions and values of the runtime API, once by name (index.d.cts repeats createQuatkit; the
 * ES file's declaration wins): the members of the API interfaces and the top-level functions,
 * constants and classes.
 */
export function apiFunctions(api) {
  const owners = apiOwners(api);
  const byName = new Map();
  // The ES declarations first: motion.d.cts sorts before motion.d.ts, and the require() face repeats only the loader.
  const files = [...api.files.filter((f) => !f.file.endsWith('.d.cts')), ...api.files.filter((f) => f.file.endsWith('.d.cts'))];
  for (const f of files) {
    for (const d of f.declarations) {
      const isApi = d.owner ? owners.has(d.owner) : ['function', 'const', 'class'].includes(d.kind);
      if (isApi && !byName.has(d.name)) byName.set(d.name, d);
    }
  }
  return [...byName.values()];
}
