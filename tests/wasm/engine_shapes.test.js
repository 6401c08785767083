// The package must not slow down the user's own objects.  V8 gives objects
// built with the same keys in the same order one hidden class, and a field
// that has only ever held numbers is stored as an unboxed double.  If any
// object on the same path of keys (w, x, y, z) once held something else —
// embind's bookkeeping did, when the text functions went through embind and
// a quaternion value_object — the field becomes "tagged" for every such
// object in the program, and each store of a number into it allocates (a
// single-op multiply into an `out` object went from 12 to 38 ns).
//
// Checked with V8's --trace-generalization in a child process: load the
// package, call every part of it that returns a structured outcome
// (wasm/js/surface.js: text, errors, Euler names, the mean) and a sample of
// the rest, then build quaternions and vectors the way users do and store
// doubles into them.  Outside Emscripten's glue, every
// generalization of a w, x, y or z field must stay within the number
// representations (none → Smi → double), never a heap object or tagged.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));

const child = `
import { createQuatkit } from 'quatkit';
const qk = await createQuatkit();
// Everything that returns a structured outcome, successes and errors.
const q = qk.fromAxisAngle({ x: 0, y: 0, z: 1 }, 0.5);
qk.parse(qk.format(q));
qk.parse(qk.format(q, 'hamilton', 6));
try { qk.parse('[1, (2'); } catch {}
qk.mean([q, qk.identity()], [1, 2]);
try { qk.mean([]); } catch {}
qk.toEuler(q, 'ZYX');
try { qk.toEuler(q, 'xyq'); } catch {}
try { qk.normalize({ w: 0, x: 0, y: 0, z: 0 }); } catch {}
qk.rotateVectors(q, new Float64Array(6), { order: 'xyzw' });
qk.heapBytes();
// The user's objects: literals, and objects built key by key.
const quats = [], vectors = [];
for (let i = 0; i < 4; ++i) {
  quats.push({ w: 0, x: 0, y: 0, z: 0 });
  const p = {}; p.w = 1; p.x = 0; p.y = 0; p.z = 0; quats.push(p);
  vectors.push({ x: 0, y: 0, z: 0 });
}
for (const o of quats) { o.w = 0.5; o.x = 0.25; o.y = -0.125; o.z = 1.5; qk.multiply(q, q, o); }
for (const o of vectors) { o.x = 0.5; o.y = 0.25; o.z = -0.125; qk.rotate(q, o, o); }
// A shape of its own, whose Smi → double generalization shows that the trace works.
const probe = { quatkitProbe: 1 };
probe.quatkitProbe = 0.5;
console.log('done');
`;

test("the package's outcome records leave the fields of users' {w, x, y, z} and {x, y, z} objects unboxed doubles", () => {
  const r = spawnSync(process.execPath, ['--trace-generalization', '--input-type=module', '-e', child], {
    cwd: root,
    encoding: 'utf8',
  });
  assert.equal(r.status, 0, r.stderr);
  assert.match(r.stdout, /done/);
  const lines = r.stdout.split('\n');
  assert.ok(lines.some((l) => l.startsWith('[generalizing]quatkitProbe:s{')), 'the trace shows generalizations at all');
  // e.g. "[generalizing]w:s{Any;const}->d{Any;mutable} ... [~f+12 at file:///…/index.js:1]" (Smi → double: fine; v = none yet)
  //      "[generalizing]w:h{Class(0x…);const}->t{Any;const} ..." (heap object → tagged: the regression)
  const glue = /at file:\/\/\S*\/quatkit_(simd|scalar)\.mjs:/;
  const bad = lines.filter(
    (l) => /^\[generalizing\][wxyz]:/.test(l) && !glue.test(l) && !/^\[generalizing\][wxyz]:[vsd]\{[^}]*\}->[sd]\{/.test(l),
  );
  assert.deepEqual(bad, []);
});
