// Every example of the documentation runs and prints what its doc comment
// says (its `// → ` lines): the `@example` blocks of wasm/*.d.ts, run against
// dist/ as the package's users import it (scripts/docs/js-examples.mjs), and
// the `@code` blocks of core/include/quatkit/*.hpp, compiled into one program
// with g++ and run (scripts/docs/cpp-examples.mjs).  One test per example,
// named by its function and its place.  Needs dist/ (`npm test -- docs` builds it).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { runJsExamples } from '../../scripts/docs/js-examples.mjs';
import { runCppExamples } from '../../scripts/docs/cpp-examples.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
assert.ok(existsSync(path.join(root, 'dist', 'index.js')), 'dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test -- docs` builds it)');

const js = runJsExamples();
// A C++ example that does not compile stops the program: one failing test with the compiler's messages (at the header lines).
let cpp = [];
let cppError = null;
try {
  cpp = runCppExamples();
} catch (error) {
  cppError = error;
}
test('the C++ examples compile', () => {
  if (cppError) throw cppError;
});

test('the documentation has examples in both languages', () => {
  assert.ok(js.length >= 70, `only ${js.length} JS examples`);
  assert.ok(cpp.length >= 70, `only ${cpp.length} C++ examples`);
});

for (const ex of js) {
  test(`JS example of ${ex.title} (${ex.file}:${ex.line}) prints its // → lines`, () => {
    assert.equal(ex.error, null, `it threw:\n${ex.error}`);
    assert.notEqual(ex.expected, '', 'it has no `// → ` line: say what it prints');
    assert.equal(ex.printed, ex.expected.trimEnd());
  });
}

for (const ex of cpp) {
  test(`C++ example of ${ex.name} (core/include/${ex.header}:${ex.line}) prints its // → lines`, () => {
    assert.notEqual(ex.expected, '', 'it has no `// → ` line: say what it prints');
    assert.equal(ex.printed, ex.expected.trimEnd());
  });
}

test('an example whose output differs fails (the comparison can fail)', () => {
  const [wrong] = runJsExamples({ examples: [{ ...js[0], id: 'wrong', expected: `${js[0].expected}!` }], dir: path.join(root, 'build', 'docs-examples', 'js-wrong') });
  assert.equal(wrong.ok, false);
  const [wrongCpp] = runCppExamples({ examples: [{ ...cpp[0], expected: 'not what it prints' }], dir: path.join(root, 'build', 'docs-examples', 'cpp-wrong') });
  assert.equal(wrongCpp.ok, false);
});
