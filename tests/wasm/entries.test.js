// The package's area entries, `quatkit/rigid` and `quatkit/motion`, as
// entries: ready on import (their exports are the default instance's
// members), their factories (a forced build, bytes of the right module only,
// hostile options refused), their own heaps (a HeapArray of another entry is
// refused with a message naming that entry; its `.array` is read as an
// ordinary typed array, copied in), one QuatkitError class across entries,
// and the CommonJS forms.  Their functions are tested by rigid.test.js and
// motion.test.js, their sizes by size.test.js, their declarations by
// declarations.test.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import * as main from 'quatkit';
import * as rigid from 'quatkit/rigid';
import * as motion from 'quatkit/motion';

const require = createRequire(import.meta.url);
const wasm = (file) => new Uint8Array(readFileSync(new URL(`../../dist/${file}`, import.meta.url)));
const areas = [
  { entry: 'quatkit/rigid', ns: rigid, factory: 'createRigid', module: 'quatkit_rigid' },
  { entry: 'quatkit/motion', ns: motion, factory: 'createMotion', module: 'quatkit_motion' },
];
const identityPose = { rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: [0, 0, 0] };
/** A batch call of each entry over one array of 4 doubles (a quaternion, or a track's two times and a point). */
const batchCalls = {
  quatkit: (a) => main.normalizeArray(a),
  'quatkit/rigid': (a) => rigid.transformPoints(identityPose, a.subarray(0, 3)),
  'quatkit/motion': (a) => motion.sampleTrack(Float64Array.of(0, 1), Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0), a.subarray(0, 2)),
};

for (const { entry, ns, factory, module } of areas) {
  test(`${entry}: ready on import — each export is the default instance's member; the factory loads once, or again with options`, async () => {
    const api = await ns[factory]();
    assert.equal(ns.default, ns[factory]);
    assert.equal(await ns[factory](), api, 'without options: the same instance');
    for (const [name, value] of Object.entries(ns)) {
      if (name in api) assert.equal(value, api[name], `${entry}'s export ${name}`);
    }
    assert.equal(ns.simdSupported, main.simdSupported);
    assert.equal(ns.build, main.simdSupported ? 'simd' : 'scalar');
    for (const simd of [true, false]) {
      const other = await ns[factory]({ simd });
      assert.notEqual(other, api);
      assert.equal(other.build, simd ? 'simd' : 'scalar');
    }
    const scalar = await ns[factory]({ simd: false, wasmBinary: wasm(`${module}_scalar.wasm`) });
    assert.equal(scalar.build, 'scalar');
  });

  test(`${entry}: ${factory} refuses hostile options and another module's bytes, naming them`, async () => {
    for (const [options, Kind, name] of [
      [null, TypeError, '`options`'], [{ simd: 'yes' }, TypeError, '`options.simd`'], [{ wasmBinary: 'bytes' }, TypeError, '`options.wasmBinary`'],
      [{ wasmBinary: new Uint8Array(16) }, RangeError, '`options.wasmBinary`'],
    ]) {
      await assert.rejects(ns[factory](options), (e) => e instanceof Kind && e.message.startsWith(`${factory}: `) && e.message.includes(name));
    }
    // The main module's bytes (valid WebAssembly, not this module) are refused by name.
    await assert.rejects(ns[factory]({ simd: false, wasmBinary: wasm('quatkit_scalar.wasm') }),
      (e) => e instanceof RangeError && e.message.startsWith(`${factory}: \`options.wasmBinary\` is not a ${entry} build`));
    await assert.rejects(main.createQuatkit({ simd: false, wasmBinary: wasm(`${module}_scalar.wasm`) }),
      (e) => e instanceof RangeError && e.message.startsWith('createQuatkit: `options.wasmBinary` is not a quatkit build'));
  });
}

test("each entry has its own heap: another entry's HeapArray is refused by name, its .array is copied in", () => {
  const entries = { quatkit: main, 'quatkit/rigid': rigid, 'quatkit/motion': motion };
  for (const [owner, ns] of Object.entries(entries)) {
    const h = ns.allocF64(4);
    h.array.set([0.5, 0.5, 0.5, 0.5]);
    for (const [user, call] of Object.entries(batchCalls)) {
      if (user === owner) continue;
      const fn = { quatkit: 'normalizeArray', 'quatkit/rigid': 'transformPoints', 'quatkit/motion': 'sampleTrack' }[user];
      // A HeapArray object of another module: a TypeError that names both entries and says what to pass.
      const whole = user === 'quatkit/rigid' ? () => rigid.transformPoints(identityPose, h) : user === 'quatkit/motion' ? () => motion.sampleTrack(Float64Array.of(0, 1), Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0), h) : () => main.normalizeArray(h);
      assert.throws(whole, (e) => e instanceof TypeError && e.message.startsWith(`${fn}: `) && e.message.includes(`a HeapArray of ${owner}`) && e.message.includes('.array'), `${owner}'s HeapArray to ${user}`);
      // Its view: an ordinary typed array there, read (copied) and not written.
      const before = Array.from(h.array);
      const result = call(h.array);
      assert.ok(result instanceof Float64Array && !(result instanceof ns.HeapArray), `${user} on ${owner}'s .array: a new Float64Array`);
      assert.deepEqual(Array.from(h.array), before);
    }
    h.dispose();
  }
  // The computation is the same as on a copy.
  const h = rigid.allocF64(4);
  h.array.set([1, 0, 0, 0]);
  assert.deepEqual(Array.from(main.normalizeArray(h.array)), [1, 0, 0, 0]);
  h.dispose();
});

test('one QuatkitError class for every entry: instanceof holds across them, with the code and position', () => {
  const fromRigid = (() => { try { rigid.parsePose('{q: [1, (0, 0, 0)], t: (1, 2'); } catch (e) { return e; } })();
  const fromMotion = (() => { try { motion.sampleTrack(Float64Array.of(1, 0), Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0), 0.5); } catch (e) { return e; } })();
  for (const e of [fromRigid, fromMotion]) {
    for (const Class of [main.QuatkitError, rigid.QuatkitError, motion.QuatkitError]) assert.ok(e instanceof Class, `${e.message}`);
    assert.ok(e instanceof Error && e.name === 'QuatkitError');
  }
  assert.equal(fromRigid.code, 'parse_error');
  assert.equal(fromMotion.code, 'invalid_argument');
  assert.equal(fromMotion.position, 1);
  // Not a QuatkitError: other errors, look-alikes, a Proxy whose trap throws.
  assert.ok(!(new TypeError('x') instanceof rigid.QuatkitError));
  assert.ok(!({ name: 'QuatkitError', code: 'zero_norm' } instanceof main.QuatkitError));
  const hostile = new Proxy({}, { getOwnPropertyDescriptor() { throw new Error('trap'); } });
  assert.ok(!(hostile instanceof motion.QuatkitError));
});

test("the CommonJS forms: require('quatkit/rigid').createRigid() and createMotion() resolve to the default instances; other names say how", async () => {
  for (const { entry, ns, factory, module } of areas) {
    const cjs = require(`../../dist/${module.replace('quatkit_', '')}.cjs`);
    assert.equal(await cjs[factory](), await ns[factory]());
    assert.equal(typeof cjs.default, 'function');
    const name = entry === 'quatkit/rigid' ? 'sclerp' : 'sampleTrack';
    assert.throws(() => cjs[name], (e) => e instanceof TypeError && e.message.startsWith(`${entry}: require('${entry}').${name} is not available`) && e.message.includes(`${factory}()`));
  }
});
