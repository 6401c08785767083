// How much of the API has an example, by name, and which functions lack one:
// printed (a diagnostic), failing only on what is broken — an example that
// documents no function of the API.  The figures are also in the site's
// coverage.json and on its index page.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';
import { apiFunctions, readJsApi } from '../../scripts/docs/js-api.mjs';
import { cppExamples, cppExports } from '../../scripts/docs/cpp-api.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));

test('JS: the functions of the API with an example in their own doc comment', (t) => {
  const members = new Map(apiFunctions(readJsApi(root)).map((d) => [d.name, d.examples.length]));
  const missing = [...members].filter(([, n]) => n === 0).map(([name]) => name);
  const examples = [...members.values()].reduce((a, b) => a + b, 0);
  t.diagnostic(`JS: ${members.size - missing.length} of ${members.size} functions have an example (${examples} examples)`);
  if (missing.length) t.diagnostic(`JS functions without an example: ${missing.join(', ')}`);
  assert.ok(members.size > 0);
});

test('C++: the functions quatkit.hpp exports with an example in their own doc comment', (t) => {
  const exported = cppExports(root);
  const examples = cppExamples(root);
  const stray = examples.filter((e) => !exported.has(e.name) && !e.header.includes('/interop/'));
  assert.deepEqual(stray.map((e) => `core/include/${e.header}:${e.line} (${e.name})`), [], 'examples that document no exported function');
  const covered = new Set(examples.map((e) => e.name));
  const missing = [...exported.keys()].filter((n) => !covered.has(n));
  t.diagnostic(`C++: ${exported.size - missing.length} of ${exported.size} functions have an example (${examples.length} examples)`);
  if (missing.length) t.diagnostic(`C++ functions without an example: ${missing.join(', ')}`);
});
