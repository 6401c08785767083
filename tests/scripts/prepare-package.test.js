// package.json's "prepare" script (scripts/prepare-package.mjs) in a copy of
// the tree without dist/ and then with it: silent for `npm ci` / `npm install`
// in the development tree; a refusal that names the fix for `npm pack` and for
// the preparation of a git dependency; silent for both once dist/ is built.
// (tests/wasm/packaging.test.js makes a real git install meet it.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { copyFile, mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const script = fileURLToPath(new URL('../../scripts/prepare-package.mjs', import.meta.url));

test('prepare refuses to pack or install from git without dist/, and only then', async (t) => {
  const tree = await mkdtemp(path.join(os.tmpdir(), 'quatkit-prepare-'));
  t.after(() => rm(tree, { recursive: true, force: true }));
  await mkdir(path.join(tree, 'scripts'));
  await copyFile(script, path.join(tree, 'scripts', 'prepare-package.mjs'));
  const prepare = (env) => {
    const clean = Object.fromEntries(Object.entries(process.env).filter(([k]) => k !== '_PACOTE_NO_PREPARE_' && k !== 'npm_command'));
    const r = spawnSync(process.execPath, ['scripts/prepare-package.mjs'], { cwd: tree, env: { ...clean, ...env }, encoding: 'utf8' });
    return { status: r.status, message: r.stderr };
  };
  const gitDependency = { npm_command: 'install', _PACOTE_NO_PREPARE_: 'git+ssh://example.invalid/quatkit.git' };

  assert.deepEqual(prepare({ npm_command: 'ci' }), { status: 0, message: '' }, 'npm ci in a fresh clone: dist/ comes later');
  const pack = prepare({ npm_command: 'pack' });
  assert.equal(pack.status, 1);
  assert.match(pack.message, /dist\/ is not built: run `npm run build:wasm` first/);
  const git = prepare(gitDependency);
  assert.equal(git.status, 1);
  assert.match(git.message, /a git install cannot work/);
  assert.match(git.message, /npm run build:wasm && npm pack/);

  await mkdir(path.join(tree, 'dist'));
  for (const f of ['index.js', 'create.js', 'index.cjs', 'quatkit.d.ts', 'quatkit_simd.wasm', 'quatkit_scalar.wasm']) {
    await writeFile(path.join(tree, 'dist', f), '');
  }
  assert.deepEqual(prepare({ npm_command: 'pack' }), { status: 0, message: '' }, 'npm pack once dist/ is built');
  assert.deepEqual(prepare(gitDependency), { status: 0, message: '' });
});
