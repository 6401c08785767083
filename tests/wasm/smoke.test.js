// The package loads through its public entry and computes with the core.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit, QuatkitError } from 'quatkit';

let qk;
before(async () => {
  qk = await createQuatkit();
});

test('loads once: the same API object for every call', async () => {
  assert.equal(await createQuatkit(), qk);
  assert.match(qk.build, /^(simd|scalar)$/);
});

test('90° about z takes x to y', () => {
  const v = qk.rotate(qk.fromAxisAngle([0, 0, 1], Math.PI / 2), [1, 0, 0]);
  assert.ok(Math.abs(v.x) < 1e-15 && Math.abs(v.y - 1) < 1e-15 && Math.abs(v.z) < 1e-15);
});

test('the scalar build gives the same answers as the SIMD build', async () => {
  const scalar = await createQuatkit({ simd: false });
  assert.equal(scalar.build, 'scalar');
  const a = { w: 0.5, x: -0.5, y: 0.5, z: 0.5 }, b = qk.fromAxisAngle([1, 2, 3], 1.1);
  assert.deepEqual(scalar.multiply(a, b), qk.multiply(a, b));
  assert.deepEqual(scalar.slerp(a, b, 0.3), qk.slerp(a, b, 0.3));
});

test('errors name the function and the argument, and the module keeps working', () => {
  assert.throws(() => qk.multiply({ w: 1, x: 0, y: 0 }, qk.identity()), { name: 'TypeError', message: /multiply: `a\.z`/ });
  assert.throws(() => qk.rotate(qk.identity(), [1, 2]), { name: 'RangeError', message: /rotate: `v` must have 3 components/ });
  assert.throws(() => qk.normalize({ w: 0, x: 0, y: 0, z: 0 }), (e) => e instanceof QuatkitError && e.code === 'zero_norm');
  assert.throws(() => qk.parse('[1, (2, 3)]'), (e) => e instanceof QuatkitError && e.code === 'parse_error' && e.position > 0);
  assert.deepEqual(qk.multiply(qk.identity(), qk.identity()), { w: 1, x: 0, y: 0, z: 0 });
});
