// The hand-written declarations list exactly what the package has at run
// time, read with the TypeScript compiler's API (the typescript
// devDependency; its checker, not a regular expression):
//  - the members of the `Quatkit` interface (wasm/quatkit.d.ts) are the names
//    of the object `createQuatkit()` resolves to;
//  - the value exports of quatkit.d.ts, create.d.ts and index.d.cts are the
//    exports of dist/index.js, dist/create.js and dist/index.cjs;
//  - the same for each area entry (quatkit/rigid, quatkit/motion): the
//    members of its API interface (QuatkitRigid in rigid.d.ts, QuatkitMotion
//    in motion.d.ts) are the names of the object its factory resolves to,
//    and the value exports of <area>.d.ts and <area>.d.cts those of
//    dist/<area>.js and dist/<area>.cjs.
// A function added to the JS layer without its declaration (or the reverse)
// fails here; types.test-d.ts checks what the declarations say about each.
// Needs dist/ built (`node scripts/build-wasm.mjs`; `npm test` does it).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { API, SymbolFlags } from 'typescript/unstable/sync';
import { SyntaxKind } from 'typescript/unstable/ast';

const root = fileURLToPath(new URL('../../', import.meta.url));
const dist = path.join(root, 'dist');
/** The area entries: their declaration files, API interface and factory. */
const areas = [
  { name: 'rigid', api: 'QuatkitRigid', factory: 'createRigid' },
  { name: 'motion', api: 'QuatkitMotion', factory: 'createMotion' },
];
const declarations = ['quatkit.d.ts', 'create.d.ts', 'index.d.cts', ...areas.flatMap(({ name }) => [`${name}.d.ts`, `${name}.d.cts`])].map((f) =>
  path.join(root, 'wasm', f),
);

let api;
let work;
let project;

before(async () => {
  assert.ok(existsSync(path.join(dist, 'index.js')), 'dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test` builds it)');
  work = await mkdtemp(path.join(os.tmpdir(), 'quatkit-declarations-'));
  const config = path.join(work, 'tsconfig.json');
  await writeFile(
    config,
    JSON.stringify({
      compilerOptions: { strict: true, noEmit: true, target: 'es2022', lib: ['es2022'], module: 'nodenext', moduleResolution: 'nodenext', types: [] },
      files: declarations,
    }),
  );
  api = new API({ cwd: root });
  project = api.updateSnapshot({ openProjects: [config] }).getProject(config);
  assert.ok(project, `the TypeScript API opened no project for ${config}`);
});

after(async () => {
  api?.close();
  if (work) await rm(work, { recursive: true, force: true });
});

function sourceFile(name) {
  const file = project.program.getSourceFile(path.join(root, 'wasm', name));
  assert.ok(file, `wasm/${name} is not in the program`);
  return file;
}

/** The names a declaration file exports as values (functions, constants, classes; re-exports followed). */
function valueExports(name) {
  const { checker } = project;
  const moduleSymbol = checker.getSymbolAtLocation(sourceFile(name));
  assert.ok(moduleSymbol, `wasm/${name} is not a module`);
  return checker
    .getExportsOfModule(moduleSymbol)
    .filter((symbol) => {
      const target = symbol.flags & SymbolFlags.Alias ? checker.getAliasedSymbol(symbol) : symbol;
      return (target.flags & SymbolFlags.Value) !== 0;
    })
    .map((symbol) => symbol.name)
    .sort();
}

/** What `actual` (the runtime) and `declared` (the d.ts) do not share, for a readable failure. */
function assertSameNames(actual, declared, what) {
  const missing = actual.filter((n) => !declared.includes(n));
  const extra = declared.filter((n) => !actual.includes(n));
  assert.deepEqual({ missing, extra }, { missing: [], extra: [] }, `${what}: "missing" are at run time but not declared, "extra" declared but not there`);
}

/** The member names of interface `name` of a declaration file (inherited ones included). */
function interfaceMembers(file, name) {
  const declaration = sourceFile(file).statements.find((s) => s.kind === SyntaxKind.InterfaceDeclaration && s.name.text === name);
  assert.ok(declaration, `${file} declares interface ${name}`);
  const { checker } = project;
  return checker.getPropertiesOfType(checker.getDeclaredTypeOfSymbol(checker.getSymbolAtLocation(declaration.name))).map((s) => s.name).sort();
}

test('the members of the Quatkit interface are the names of the API object', async () => {
  const members = interfaceMembers('quatkit.d.ts', 'Quatkit');
  const { createQuatkit } = await import(pathToFileURL(path.join(dist, 'create.js')).href);
  for (const simd of [true, false]) {
    const qk = await createQuatkit({ simd });
    assertSameNames(Object.keys(qk).sort(), members, `Quatkit (${qk.build} build)`);
  }
});

for (const { name, api: apiName, factory } of areas) {
  test(`quatkit/${name}: ${apiName}'s members are its API object's names; ${name}.d.ts and ${name}.d.cts declare dist/${name}.js and .cjs`, async () => {
    const members = interfaceMembers(`${name}.d.ts`, apiName);
    const entry = await import(pathToFileURL(path.join(dist, `${name}.js`)).href);
    for (const simd of [true, false]) {
      const instance = await entry[factory]({ simd });
      assertSameNames(Object.keys(instance).sort(), members, `${apiName} (${instance.build} build)`);
    }
    assertSameNames(Object.keys(entry).sort(), valueExports(`${name}.d.ts`), `quatkit/${name}`);
    const commonJs = createRequire(import.meta.url)(path.join(dist, `${name}.cjs`));
    assertSameNames(Object.keys(commonJs).sort(), valueExports(`${name}.d.cts`), `require('quatkit/${name}')`);
  });
}

test('quatkit.d.ts declares the exports of dist/index.js, create.d.ts those of dist/create.js', async () => {
  const entry = await import(pathToFileURL(path.join(dist, 'index.js')).href);
  assertSameNames(Object.keys(entry).sort(), valueExports('quatkit.d.ts'), 'the main entry');
  const create = await import(pathToFileURL(path.join(dist, 'create.js')).href);
  assertSameNames(Object.keys(create).sort(), valueExports('create.d.ts'), 'quatkit/create');
});

test('index.d.cts declares the exports of dist/index.cjs', () => {
  const commonJs = createRequire(import.meta.url)(path.join(dist, 'index.cjs'));
  assertSameNames(Object.keys(commonJs).sort(), valueExports('index.d.cts'), "require('quatkit')");
});
