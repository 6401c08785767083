// Runs the `@example` blocks of the d.ts files (scripts/docs/js-api.mjs) and
// compares what each prints with its `// → ` lines.  Each example becomes a
// module under build/docs-examples/js/ importing the names it uses from its
// entry ('quatkit', 'quatkit/motion', …) — the package resolves itself by
// name (package.json `exports`), so what runs is dist/, as a user imports it.
// All run in one node process, one after the other, console.log captured.
//
//   node scripts/docs/js-examples.mjs          run them, report, exit 1 on a difference
//   node scripts/docs/js-examples.mjs --print  also print what each printed (to write an example)
import { execFileSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { readDeclarationFile, readJsApi, valueNames } from './js-api.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));

/** The value names of the main entry (quatkit.d.ts), read once: what an area entry's example may also use. */
let mainNames = null;
const mainEntryNames = () => (mainNames ??= valueNames(readDeclarationFile(path.join(root, 'wasm', 'quatkit.d.ts'))));

/**
 * The import lines an example needs: the names of its entry that it uses, and
 * — for an area entry ('quatkit/motion', 'quatkit/rigid') — the names of the
 * main entry it uses besides (fromAxisAngle, …), from 'quatkit', as a user
 * writes them.  A main-entry name used as an object key (`scale: […]`) is not an import.
 */
export function importLine(code, names, specifier, main = specifier === 'quatkit' ? [] : mainEntryNames()) {
  if (/^\s*import\b/m.test(code)) return '';
  const text = code.replace(/\/\/.*$/gm, '').replaceAll('...', ' ');
  const uses = (n, key = '') => n !== 'default' && new RegExp(`(?<![\\w.$])${n}\\b${key}`).test(text);
  const used = names.filter((n) => uses(n));
  const own = new Set(names);
  const alsoMain = main.filter((n) => !own.has(n) && uses(n, '(?!\\s*:)'));
  return [[used, specifier], [alsoMain, 'quatkit']].map(([list, from]) => (list.length ? `import { ${list.join(', ')} } from '${from}';\n` : '')).join('');
}

/** Every example of the JS API: { id, title, file, line, specifier, source (what runs), expected }. */
export function jsExamples(api = readJsApi(root)) {
  const out = [];
  for (const parsed of api.files) {
    const entry = api.entries.find((e) => e.types === parsed.file);
    const specifier = entry ? entry.specifier : 'quatkit';
    const names = valueNames(api.files.find((f) => f.file === (entry?.types ?? 'quatkit.d.ts')) ?? parsed);
    for (const d of parsed.declarations) {
      d.examples.forEach((ex, k) => {
        const title = `${d.owner && d.owner !== 'Quatkit' ? `${d.owner}.` : ''}${d.name}`;
        const id = `${parsed.file.replace(/\..*$/, '')}-${title.replace(/\W/g, '_')}-${k + 1}`;
        out.push({ id, title, file: `wasm/${parsed.file}`, line: ex.line, specifier, source: importLine(ex.code, names, specifier) + ex.code, expected: ex.expected });
      });
    }
  }
  return out;
}

/** The runner module: imports each example in turn with console.log captured, prints JSON. */
const runnerSource = (files) => `import { format } from 'node:util';
const results = [];
for (const [id, file] of ${JSON.stringify(files)}) {
  const lines = [];
  const log = console.log;
  console.log = (...args) => lines.push(format(...args));
  let error = null;
  try { await import(file); } catch (e) { error = String(e?.stack ?? e); }
  console.log = log;
  results.push({ id, printed: lines.join('\\n'), error });
}
process.stdout.write(JSON.stringify(results));
`;

/**
 * Runs every example; resolves to [{ ...example, printed, error, ok }].  `dir`
 * must be inside the repository (the package resolves itself from there).
 */
export function runJsExamples({ examples = jsExamples(), dir = path.join(root, 'build', 'docs-examples', 'js') } = {}) {
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const files = examples.map((ex) => {
    const file = path.join(dir, `${ex.id}.mjs`);
    writeFileSync(file, ex.source);
    return [ex.id, pathToFileURL(file).href];
  });
  const runner = path.join(dir, 'run.mjs');
  writeFileSync(runner, runnerSource(files));
  const stdout = execFileSync(process.execPath, [runner], { cwd: root, encoding: 'utf8', maxBuffer: 64 << 20, env: { ...process.env, NODE_OPTIONS: '' } });
  const results = new Map(JSON.parse(stdout).map((r) => [r.id, r]));
  return examples.map((ex) => {
    const r = results.get(ex.id);
    const printed = r.printed.split('\n').map((l) => l.trimEnd()).join('\n').trimEnd();
    return { ...ex, printed, error: r.error, ok: r.error === null && printed === ex.expected.trimEnd() };
  });
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const print = process.argv.includes('--print');
  const results = runJsExamples();
  for (const r of results) {
    if (!r.ok || print) {
      console.log(`${r.ok ? 'ok  ' : 'FAIL'} ${r.title} (${r.file}:${r.line})`);
      if (r.error) console.log(r.error);
      if (!r.ok || print) console.log(r.printed.replace(/^/gm, '    // → '));
    }
  }
  const failed = results.filter((r) => !r.ok).length;
  console.log(`[quatkit] JS examples: ${results.length - failed} of ${results.length} print what their doc comment says`);
  process.exit(failed ? 1 : 0);
}
