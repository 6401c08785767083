// The references list exactly the API:
//  - JS: the members documented on the `Quatkit` interface are the names of
//    the object createQuatkit() resolves to, and the value exports each d.ts
//    declares are those of its entry's module (package.json `exports`), as
//    scripts/docs/js-api.mjs reads them (the reader the site is made with);
//  - C++: the functions of the Doxygen reference (its XML) are the ones clang
//    finds in namespace quatkit after #include <quatkit/quatkit.hpp>.
// Needs dist/ and the site (`npm test -- docs` builds both).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { readJsApi, valueNames } from '../../scripts/docs/js-api.mjs';
import { cppDocumented, cppExports } from '../../scripts/docs/cpp-api.mjs';
import { docsOut, buildSite } from '../../scripts/docs/build.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const api = readJsApi(root);
const sorted = (names) => [...new Set(names)].sort();

test('the documented members of Quatkit are the names of the created instance', async () => {
  const { createQuatkit } = await import(pathToFileURL(path.join(root, 'dist', 'create.js')).href);
  const instance = await createQuatkit();
  const documented = api.files.flatMap((f) => f.declarations.filter((d) => d.owner === 'Quatkit').map((d) => d.name));
  assert.deepEqual(sorted(documented), sorted(Object.keys(instance)));
});

for (const entry of api.entries) {
  test(`the value exports documented in wasm/${entry.types} are those of ${entry.specifier} (${entry.runtime})`, async () => {
    const parsed = api.files.find((f) => f.file === entry.types);
    assert.ok(parsed, `wasm/${entry.types} is not read`);
    const module = await import(pathToFileURL(path.join(root, entry.runtime)).href);
    assert.deepEqual(sorted(valueNames(parsed)), sorted(Object.keys(module)));
  });
}

test('the C++ reference documents exactly the functions quatkit.hpp exports', async () => {
  const xml = `${docsOut}-doxygen/xml`;
  if (!existsSync(xml)) await buildSite({ quiet: true });
  const exported = cppExports(root);
  const documented = [...cppDocumented(xml)].filter(([, d]) => !d.file.includes('/interop/')).map(([name]) => name);
  assert.ok(exported.size > 150, `clang found only ${exported.size} functions`);
  assert.deepEqual(sorted(documented), sorted(exported.keys()));
});
