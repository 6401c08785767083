// The shipped bundles are minified without whitespace and broken into lines
// at statements (wasm/line_breaks.mjs): each line a thrown error can print is
// short, the code is the code rolldown produced (it parses, and the whole
// wasm suite runs on it), and the rewritten source maps still point at the
// right place of wasm/js/*.js — checked here against the sources themselves:
// errors thrown by the package, their top frame mapped with Node's own
// source-map support, must land on a line of wasm/js that makes an error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const dist = path.join(root, 'dist');
const bundles = ['create.js', 'rigid.js', 'motion.js'];

test('every line of the bundles that can throw is short; the bundles are many lines, not one', () => {
  assert.ok(existsSync(path.join(dist, 'create.js')), 'dist/ is not built: run `node scripts/build-wasm.mjs`');
  for (const file of bundles) {
    const lines = readFileSync(path.join(dist, file), 'utf8').split('\n');
    assert.ok(lines.length > 200, `dist/${file} has ${lines.length} lines`);
    for (const [i, line] of lines.entries()) {
      if (/throw|Error\(/.test(line)) assert.ok(line.length <= 420, `dist/${file}:${i + 1} (a line that throws) is ${line.length} characters`);
    }
  }
});

test('the source maps put thrown errors on the wasm/js line that makes them', () => {
  // Bad arguments of several areas, each through the bundle; the stack's
  // first frame is mapped by Node (--enable-source-maps).
  const script = `
    const calls = [
      async () => (await import('./dist/index.js')).multiply(1, 2),
      async () => (await import('./dist/index.js')).fromAxisAngle([0, 0, 1], 'x'),
      async () => (await import('./dist/index.js')).slerp({ w: 1, x: 0, y: 0, z: 0 }, null, 0.5),
      async () => (await import('./dist/index.js')).fromEulerArray(new Float64Array(3), 'QQQ'),
      async () => (await import('./dist/index.js')).parse(17),
      async () => (await import('./dist/rigid.js')).composePoses(1, 2),
      async () => (await import('./dist/motion.js')).sampleTrack(new Float64Array([1, 0]), new Float64Array(8), 0.5),
    ];
    const frames = [];
    for (const call of calls) {
      try { await call(); frames.push('did not throw'); }
      catch (e) { frames.push(e.stack.split('\\n').find((l) => /wasm\\/js\\/|dist\\//.test(l)) ?? e.stack); }
    }
    console.log(JSON.stringify(frames));`;
  const out = execFileSync(process.execPath, ['--enable-source-maps', '--input-type=module', '-e', script], { cwd: root, encoding: 'utf8' });
  const frames = JSON.parse(out.trim().split('\n').pop());
  for (const frame of frames) {
    const at = frame.match(/wasm\/js\/(\w+)\.js:(\d+):(\d+)/);
    assert.ok(at, `a frame mapped into wasm/js: ${frame}`);
    const line = readFileSync(path.join(root, 'wasm', 'js', `${at[1]}.js`), 'utf8').split('\n')[Number(at[2]) - 1];
    assert.ok(line !== undefined, `${at[0]} is a line of wasm/js/${at[1]}.js`);
    // The frame's column is where the error object is made (new X(…) or a
    // helper returning one): that line of the source makes an error.
    assert.match(line, /Error|throw|fail|refuse|reject/, `${at[0]}: ${line.trim()}`);
  }
});
