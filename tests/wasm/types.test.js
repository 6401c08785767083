// The hand-written declarations (wasm/quatkit.d.ts) checked by tsc --noEmit
// against types.test-d.ts, which uses every export and marks misuse with
// @ts-expect-error: a declaration that is missing, wrong or too loose fails.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const tsc = fileURLToPath(new URL('../../node_modules/typescript/bin/tsc', import.meta.url));

test('tsc --noEmit -p tests/wasm/tsconfig.json: quatkit.d.ts matches types.test-d.ts', () => {
  const r = spawnSync(process.execPath, [tsc, '-p', 'tests/wasm/tsconfig.json'], { cwd: root, encoding: 'utf8' });
  assert.equal(r.status, 0, `tsc reported:\n${r.stdout}${r.stderr}`);
});
