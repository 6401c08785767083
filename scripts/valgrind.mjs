// The Catch2 suite (the g++ build in build/native) under valgrind memcheck:
// every test executable of tests/core, two at a time, failing on any memory
// error or definite/indirect leak.
//
//   node scripts/valgrind.mjs            (after `node scripts/native.mjs` or `npm test` built build/native)
//
// Valgrind runs x87 long double arithmetic at double precision, so the
// assertions that measure accuracy against a long double reference (tag
// [long_double_reference]) are excluded here; they run natively and under
// the sanitizers.
import { existsSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { pathToFileURL } from 'node:url';
import { root } from './native.mjs';

const valgrindArgs = ['--tool=memcheck', '--error-exitcode=99', '--leak-check=full', '--show-leak-kinds=definite,indirect',
  '--errors-for-leak-kinds=definite,indirect', '--track-origins=no', '-q'];
const catchArgs = ['~[long_double_reference]'];

function runOne(exe) {
  return new Promise((resolve) => {
    const started = Date.now();
    const child = spawn('valgrind', [...valgrindArgs, exe, ...catchArgs], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (d) => (output += d));
    child.stderr.on('data', (d) => (output += d));
    child.on('close', (status) => resolve({ exe: path.basename(exe), status, output, seconds: (Date.now() - started) / 1000 }));
  });
}

/** Runs every test executable under memcheck, `jobs` at a time; returns 0 when all pass. */
export async function valgrindSuite({ jobs = 2 } = {}) {
  const dir = path.join(root, 'build', 'native', 'tests', 'core');
  if (!existsSync(dir)) {
    console.error('[quatkit] build/native is missing: run `node scripts/native.mjs` (or npm test) first');
    return 1;
  }
  // Not test_batch_native: it is built for this machine (-march=native), and
  // valgrind does not emulate AVX-512.
  const exes = readdirSync(dir).filter((f) => /^test_\w+$/.test(f) && !f.endsWith('_native')).map((f) => path.join(dir, f)).sort();
  console.log(`\n[quatkit] valgrind memcheck over ${exes.length} Catch2 executables (${jobs} at a time)`);
  const queue = [...exes];
  const results = [];
  await Promise.all(Array.from({ length: jobs }, async () => {
    while (queue.length > 0) {
      const r = await runOne(queue.shift());
      console.log(`  ${r.exe.padEnd(28)} ${r.status === 0 ? 'ok    ' : 'FAILED'} ${r.seconds.toFixed(1)} s`);
      if (r.status !== 0) process.stderr.write(r.output.split('\n').slice(-80).join('\n') + '\n');
      results.push(r);
    }
  }));
  return results.every((r) => r.status === 0) ? 0 : 1;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exit(await valgrindSuite());
}
