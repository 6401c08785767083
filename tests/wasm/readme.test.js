// The README's JavaScript examples run as written: each ```js block between
// `<!-- example: NAME.js -->` and `<!-- end example -->` is run with node in
// a fresh project that has the packed tarball installed (offline), and its
// stdout must equal the ```text block after `<!-- expected output: NAME.js -->`.
// Needs dist/ built (`node scripts/build-wasm.mjs`; `npm test` does it).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const readmePath = path.join(root, 'README.md');

function run(command, args, { cwd, env, timeout = 30_000 } = {}) {
  return new Promise((resolve, reject) => {
    execFile(command, args, { cwd, env: { ...process.env, ...env }, timeout, maxBuffer: 16 << 20 }, (error, stdout, stderr) => {
      if (error) reject(new Error(`\`${command} ${args.join(' ')}\` failed (exit ${error.code ?? error.signal}) in ${cwd}\n${stdout}\n${stderr}`));
      else resolve({ stdout, stderr });
    });
  });
}
const npmEnv = { npm_config_audit: 'false', npm_config_fund: 'false', npm_config_update_notifier: 'false', npm_config_loglevel: 'error' };

/** The first fenced block of `language` after `marker` (and before `end`, when given). */
function fencedBlock(text, marker, language, end) {
  const at = text.indexOf(marker);
  assert.ok(at >= 0, `README.md has no \`${marker}\``);
  let rest = text.slice(at + marker.length);
  if (end !== undefined) {
    const stop = rest.indexOf(end);
    assert.ok(stop >= 0, `README.md: no \`${end}\` after \`${marker}\``);
    rest = rest.slice(0, stop);
  }
  const match = rest.match(new RegExp('^```' + language + '[^\\n]*\\n([\\s\\S]*?)^```[ \\t]*$', 'm'));
  assert.ok(match, `README.md: no \`\`\`${language} block after \`${marker}\``);
  return match[1];
}

let work;
let project;

before(async () => {
  if (!existsSync(path.join(root, 'dist', 'index.js'))) {
    throw new Error('dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test` builds it before the suites)');
  }
  work = await mkdtemp(path.join(os.tmpdir(), 'quatkit-readme-'));
  project = path.join(work, 'app');
  await mkdir(project);
  const { stdout } = await run('npm', ['pack', '--json', '--pack-destination', work], { cwd: root, env: npmEnv });
  const tarball = path.join(work, JSON.parse(stdout)[0].filename);
  await writeFile(path.join(project, 'package.json'), JSON.stringify({ name: 'readme-example', private: true, type: 'module' }));
  await run('npm', ['install', '--offline', '--no-package-lock', tarball], { cwd: project, env: npmEnv });
});

after(async () => {
  if (work) await rm(work, { recursive: true, force: true, maxRetries: 3 });
});

const readme = await readFile(readmePath, 'utf8');
const examples = [...readme.matchAll(/<!-- example: ([\w-]+\.c?js) -->/g)].map((m) => m[1]);

test('the README has its JavaScript examples', () => {
  assert.ok(examples.includes('readme.js'), 'no `<!-- example: readme.js -->` in README.md');
});

for (const name of examples) {
  test(`the README JavaScript example ${name} prints what the README says`, async () => {
    const code = fencedBlock(readme, `<!-- example: ${name} -->`, 'js', '<!-- end example -->');
    const expected = fencedBlock(readme, `<!-- expected output: ${name} -->`, 'text');
    await writeFile(path.join(project, name), code);
    const { stdout } = await run(process.execPath, [name], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } });
    assert.equal(stdout.replace(/\r\n/g, '\n').trimEnd(), expected.trimEnd());
  });
}
