// The C++ API three ways, each read independently:
//  - what quatkit.hpp exports: the functions clang's AST has in namespace
//    quatkit (not detail) and the public member functions of its classes,
//    declared in core/include/quatkit/ (clang++ -Xclang -ast-dump=json);
//  - what the reference documents: Doxygen's XML of the same headers;
//  - the examples: `@code … @endcode` blocks of the headers' `///` comments,
//    each belonging to the declaration that follows its comment; its expected
//    output is its `// → ` lines (what it prints on std::cout).
// Headers are globbed (core/include/quatkit/*.hpp and interop/): a new one is
// picked up without an edit.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import path from 'node:path';

export const includeDir = (root) => path.join(root, 'core', 'include');
const headerDir = (root) => path.join(includeDir(root), 'quatkit');

/** Every public header, as paths relative to core/include (quatkit/x.hpp, quatkit/interop/y.hpp). */
export function headers(root) {
  const top = readdirSync(headerDir(root)).filter((f) => f.endsWith('.hpp')).sort().map((f) => `quatkit/${f}`);
  const interop = path.join(headerDir(root), 'interop');
  const more = existsSync(interop) ? readdirSync(interop).filter((f) => f.endsWith('.hpp')).sort().map((f) => `quatkit/interop/${f}`) : [];
  return [...top, ...more];
}

/**
 * The functions quatkit.hpp exports, by clang's AST: names like `normalized`,
 * `operator*`, `quaternion::from_wxyz` (overloads once).  Maps name → header (quatkit/x.hpp).
 */
export function cppExports(root, { compiler = 'clang++' } = {}) {
  const json = execFileSync(
    compiler,
    ['-std=c++17', '-fsyntax-only', `-I${includeDir(root)}`, '-Xclang', '-ast-dump=json', '-Xclang', '-ast-dump-filter=quatkit', '-x', 'c++', '-'],
    { input: '#include <quatkit/quatkit.hpp>\n', encoding: 'utf8', maxBuffer: 1 << 30 },
  );
  const base = headerDir(root) + path.sep;
  const names = new Map();
  let file = null; // clang writes loc.file only when it changes
  const track = (node) => {
    for (const loc of [node.loc, node.range?.begin]) if (loc?.file) file = loc.file;
  };
  const visit = (node, scope, inClass) => {
    track(node);
    for (const child of node.inner ?? []) {
      track(child);
      const here = file;
      if (child.kind === 'NamespaceDecl') {
        if (child.name !== 'detail') visit(child, scope, false);
        else skip(child);
        continue;
      }
      if (['CXXRecordDecl', 'ClassTemplateDecl'].includes(child.kind) && child.name && !child.isImplicit) {
        visit(child, child.kind === 'ClassTemplateDecl' ? scope : `${child.name}::`, true);
        continue;
      }
      if (child.kind === 'ClassTemplateSpecializationDecl' || child.kind === 'ClassTemplatePartialSpecializationDecl') {
        skip(child);
        continue;
      }
      // A CXXMethodDecl at namespace scope is a member's out-of-line definition, named in its class.
      const isFunction = ['FunctionDecl', 'FunctionTemplateDecl'].includes(child.kind) || (inClass && ['CXXMethodDecl', 'CXXConversionDecl'].includes(child.kind));
      const isPublic = !inClass || child.access === undefined || child.access === 'public';
      if (isFunction && !child.isImplicit && isPublic && here?.startsWith(base) && !/\/detail\//.test(here)) {
        const name = `${scope}${child.name}`;
        if (!names.has(name)) names.set(name, path.relative(includeDir(root), here));
      }
      skip(child);
    }
  };
  // Walk the rest of a node only to keep track of the current file.
  const skip = (node) => {
    track(node);
    for (const child of node.inner ?? []) skip(child);
  };
  for (const part of json.split(/^\}\n(?=\{)/m)) {
    const node = JSON.parse(part.trimEnd().endsWith('}') ? part : `${part}}`);
    if (node.kind === 'NamespaceDecl' && node.name === 'quatkit') visit(node, '', false);
  }
  return names;
}

const unescapeXml = (s) => s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&amp;/g, '&');
const textOf = (xml) => unescapeXml(xml.replace(/<[^>]+>/g, ' ')).replace(/\s+/g, ' ').trim();

/**
 * The functions Doxygen documents (its XML in `xmlDir`): name → { file, documented (brief or detail text), anchor (html page#id) }.
 * Namespace functions and the public member functions of the classes in namespace quatkit.
 */
export function cppDocumented(xmlDir) {
  const out = new Map();
  const read = (xmlFile, prefix) => {
    const xml = readFileSync(path.join(xmlDir, xmlFile), 'utf8');
    for (const m of xml.matchAll(/<memberdef kind="function" id="([^"]+)" prot="public"[\s\S]*?<\/memberdef>/g)) {
      const def = m[0];
      const name = unescapeXml(def.match(/<name>([^<]*)<\/name>/)[1]);
      const brief = textOf(def.match(/<briefdescription>([\s\S]*?)<\/briefdescription>/)[1]);
      const detail = textOf(def.match(/<detaileddescription>([\s\S]*?)<\/detaileddescription>/)[1]);
      const file = def.match(/<location file="([^"]+)"/)[1];
      const key = `${prefix}${name}`;
      if (prefix === `${name}::` || name.startsWith('~')) continue; // constructors and destructors: not functions of the API
      const id = m[1];
      const page = `${id.replace(/_1[0-9a-f]{33}$/, '')}.html#${id.replace(/^.*_1/, '')}`;
      const previous = out.get(key);
      const documented = brief !== '' || detail !== '';
      if (previous) previous.documented ||= documented;
      else out.set(key, { file, documented, page });
    }
  };
  read('namespacequatkit.xml', '');
  for (const f of readdirSync(xmlDir)) {
    const m = f.match(/^(?:struct|class)quatkit_1_1(\w+?)\.xml$/);
    if (!m) continue;
    const xml = readFileSync(path.join(xmlDir, f), 'utf8');
    const compound = unescapeXml(xml.match(/<compoundname>quatkit::([^<]+)<\/compoundname>/)?.[1] ?? '');
    if (!compound || compound.includes('::')) continue;
    read(f, `${compound.replace(/<.*$/, '')}::`);
  }
  return out;
}

/** The name a declaration's text declares (the function after its template header and return type). */
export function declaredName(text) {
  let t = text.replace(/\s+/g, ' ').trim();
  // Drop template headers, balanced on <>.
  while (t.startsWith('template')) {
    let depth = 0;
    let i = t.indexOf('<');
    for (; i < t.length; ++i) {
      if (t[i] === '<') ++depth;
      else if (t[i] === '>' && --depth === 0) break;
    }
    t = t.slice(i + 1).trim();
  }
  const op = t.match(/\b(operator\s*(?:\(\)|[^\s(\w]+|\w+))\s*\(/);
  if (op) return op[1].replace(/^operator\s*(?=\w)/, 'operator ').replace(/^operator\s+(?=\W)/, 'operator');
  const m = t.match(/(?:^|[\s*&>:])(~?\w+)\s*\(/);
  return m ? m[1] : null;
}

/**
 * Every example of the headers: { header, line (of its first code line), name (the declaration it documents,
 * `class::name` inside a class), code, expected }.
 */
export function cppExamples(root) {
  const out = [];
  for (const header of headers(root)) {
    const lines = readFileSync(path.join(includeDir(root), header), 'utf8').split('\n');
    const classes = []; // [{ name, depth (of its body) }], to name members `class::name`
    let pendingClass = null;
    let depth = 0;
    for (let i = 0; i < lines.length; ++i) {
      const line = lines[i];
      if (!/^\s*\/\/\//.test(line)) {
        const code = line.replace(/\/\/.*$/, '').replace(/"(?:[^"\\]|\\.)*"|'(?:[^'\\]|\\.)*'/g, '""');
        const cls = code.match(/^\s*(?:template\s*<.*>\s*)?(?:struct|class)\s+(\w+)\b(?![^{]*;)/);
        if (cls) pendingClass = cls[1];
        for (const c of code) {
          if (c === '{') {
            ++depth;
            if (pendingClass) classes.push({ name: pendingClass, depth });
            pendingClass = null;
          } else if (c === '}') {
            if (classes.length && classes.at(-1).depth === depth) classes.pop();
            --depth;
          } else if (c === ';') pendingClass = null;
        }
        continue;
      }
      // A /// comment block: collect it, then the declaration after it.
      const start = i;
      while (i + 1 < lines.length && /^\s*\/\/\//.test(lines[i + 1])) ++i;
      const block = lines.slice(start, i + 1).map((l) => l.replace(/^\s*\/\/\/ ?/, ''));
      let decl = '';
      for (let j = i + 1; j < lines.length && j < i + 8; ++j) {
        decl += ` ${lines[j]}`;
        if (/[;{]/.test(lines[j])) break;
      }
      const declared = declaredName(decl);
      const owner = classes.length && classes.at(-1).depth === depth ? `${classes.at(-1).name}::` : '';
      for (let k = 0; k < block.length; ++k) {
        if (!/^\s*@code\b/.test(block[k])) continue;
        let end = k + 1;
        while (end < block.length && !/^\s*@endcode\b/.test(block[end])) ++end;
        const code = block.slice(k + 1, end).join('\n');
        const expected = [...code.matchAll(/^\s*\/\/ → ?(.*)$/gm)].map((m) => m[1].trimEnd()).join('\n');
        out.push({ header, line: start + k + 2, name: declared ? `${owner}${declared}` : null, code, expected });
        k = end;
      }
    }
  }
  return out;
}
