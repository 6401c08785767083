// Type test of the package's declarations: every export used with the types
// it takes and returns, and misuse that must not compile (@ts-expect-error).
// Checked by `npx tsc --noEmit -p tests/wasm/tsconfig.json`; never run.
import createQuatkitDefault, {
  createQuatkit,
  simdSupported,
  QuatkitError,
  type Quat,
  type Vec3,
  type Vec3Like,
  type Mat3,
  type Mat4,
  type EulerAngles,
  type EulerSequence,
  type ErrorCode,
  type HeapArray,
  type Quatkit,
  type Arc,
  type Notation,
  type ComponentOrder,
} from 'quatkit';

/** Compile-time equality of two types. */
type Equal<A, B> = (<T>() => T extends A ? 1 : 2) extends <T>() => T extends B ? 1 : 2 ? true : false;
function expectType<T>(_value: T): void {}
function assertType<T extends true>(): void {}

export async function main(): Promise<void> {
  const qk: Quatkit = await createQuatkit();
  const qk2 = await createQuatkitDefault({ simd: false });
  const qk3 = await createQuatkit({ wasmBinary: new Uint8Array(8) });
  expectType<Quatkit>(qk2);
  expectType<Quatkit>(qk3);
  expectType<boolean>(simdSupported);
  expectType<'simd' | 'scalar'>(qk.build);
  // @ts-expect-error options are { simd?, wasmBinary? }
  await createQuatkit({ simd: 'yes' });

  const q: Quat = qk.identity();
  const v: Vec3 = { x: 1, y: 0, z: 0 };
  const out: Quat = { w: 1, x: 0, y: 0, z: 0 };
  const vout: Vec3 = { x: 0, y: 0, z: 0 };

  // ---- construction and order ----
  expectType<Quat>(qk.fromWXYZ([1, 0, 0, 0]));
  expectType<Quat>(qk.fromXYZW(new Float32Array([0, 0, 0, 1])));
  expectType<Quat>(qk.fromScalarVector(1, [0, 0, 0]));
  expectType<[number, number, number, number]>(qk.toArray(q));
  expectType<[number, number, number, number]>(qk.toArray(q, 'xyzw'));
  // @ts-expect-error the order is 'wxyz' or 'xyzw'
  qk.toArray(q, 'zyxw');
  // @ts-expect-error arrays are not quaternions: name the order with fromWXYZ / fromXYZW
  qk.multiply([1, 0, 0, 0], q);
  // @ts-expect-error a quaternion has w, x, y, z
  qk.normalize({ x: 0, y: 0, z: 0 });

  // ---- algebra ----
  expectType<Quat>(qk.add(q, q));
  expectType<Quat>(qk.add(q, q, out));
  expectType<Quat>(qk.subtract(q, q, out));
  expectType<Quat>(qk.negate(q));
  expectType<Quat>(qk.scale(q, 2));
  expectType<Quat>(qk.divide(q, 2));
  expectType<Quat>(qk.multiply(q, q));
  expectType<Quat>(qk.multiply(q, q, out));
  expectType<Quat>(qk.compose(q, q));
  expectType<number>(qk.dot(q, q));
  expectType<number>(qk.norm(q));
  expectType<number>(qk.squaredNorm(q));
  expectType<Quat>(qk.conjugate(q, out));
  expectType<Quat>(qk.inverse(q));
  expectType<Quat>(qk.normalize(q, out));
  expectType<boolean>(qk.isUnit(q));
  expectType<boolean>(qk.isUnit(q, 1e-9));
  expectType<boolean>(qk.approxEqual(q, q, 1e-12));
  expectType<boolean>(qk.sameRotation(q, q, 1e-12));
  expectType<Quat>(qk.canonical(q));
  // @ts-expect-error approxEqual needs a tolerance
  qk.approxEqual(q, q);
  // @ts-expect-error k is a number
  qk.scale(q, '2');

  // ---- rotation ----
  const vl: Vec3Like[] = [v, [1, 2, 3], new Float64Array(3), new Float32Array(3)];
  expectType<Vec3>(qk.rotate(q, vl[0]));
  expectType<Vec3>(qk.rotate(q, [1, 0, 0], vout));
  expectType<Float32Array>(qk.rotate(q, [1, 0, 0], new Float32Array(3)));
  expectType<Quat>(qk.fromAxisAngle([0, 0, 1], 90, { degrees: true }));
  expectType<number>(qk.angle(q, { degrees: true }));
  expectType<EulerAngles>(qk.toEuler(q, 'ZYX', { degrees: true }));
  expectType<number>(qk.degreesFromRadians(qk.radiansFromDegrees(45)));
  expectType<Mat3>(qk.toMat3(q, { layout: 'row-major' }));
  expectType<Quat>(qk.fromMat4(qk.toMat4(q, undefined, { layout: 'row-major' }), undefined, { layout: 'row-major' }));
  expectType<Float64Array>(qk.toMat3Array(new Float64Array(4), { layout: 'row-major', order: 'xyzw' }));
  // @ts-expect-error a layout is one of two names
  qk.toMat3(q, { layout: 'rows' });
  // @ts-expect-error degrees is a boolean
  qk.angle(q, { degrees: 'yes' });
  expectType<number[]>(qk.rotateInverse(q, [1, 0, 0], [0, 0, 0]));
  expectType<Vec3>(qk.rotateSandwich(q, v));
  expectType<Vec3>(qk.rotateInverse(q, v, vout));
  expectType<Quat>(qk.fromAxisAngle([0, 0, 1], Math.PI / 2));
  const aa = qk.toAxisAngle(q);
  expectType<Vec3>(aa.axis);
  expectType<number>(aa.angle);
  expectType<number>(qk.angle(q));
  expectType<Quat>(qk.fromRotationVector(v));
  expectType<Vec3>(qk.toRotationVector(q));
  // @ts-expect-error a vector has three components
  qk.rotate(q, [1, 2] as const);
  // @ts-expect-error the angle comes second
  qk.fromAxisAngle(Math.PI, [0, 0, 1]);

  // ---- matrices ----
  const m3: Mat3 = qk.toMat3(q);
  const m4: Mat4 = qk.toMat4(q, [1, 2, 3]);
  expectType<Mat3>(qk.toMat3Normalized(q));
  expectType<Mat4>(qk.toMat4(q));
  expectType<Quat>(qk.fromMat3(m3));
  expectType<Quat>(qk.fromMat3(new Float32Array(m3), 1e-6));
  expectType<Quat>(qk.fromMat3Orthogonalized(m3));
  expectType<Quat>(qk.fromMat4(m4));
  expectType<Quat>(qk.fromMat4(m4, 1e-9));
  expectType<number>(qk.orthogonalityError(m3));
  expectType<number>(qk.determinant(m3));
  expectType<boolean>(qk.isRotation(m3, 1e-9));
  // @ts-expect-error a matrix is an array of numbers
  qk.fromMat3({ m: m3 });

  // ---- interpolation ----
  const arc: Arc = 'longest';
  expectType<Quat>(qk.slerp(q, q, 0.5));
  expectType<Quat>(qk.slerp(q, q, 0.5, arc));
  expectType<Quat>(qk.slerp(q, q, 0.5, out));
  expectType<Quat>(qk.slerp(q, q, 0.5, 'shortest', out));
  expectType<Quat>(qk.nlerp(q, q, 0.5));
  expectType<Quat>(qk.nlerp(q, q, 0.5, out));
  expectType<Quat>(qk.nlerp(q, q, 0.5, 'as_given', out));
  expectType<Quat>(qk.squad(q, q, q, q, 0.5));
  expectType<Quat>(qk.squadControlPoint(q, q, q));
  expectType<Quat>(qk.squadKeys([q, q, q], 1, 0.5));
  expectType<Quat[]>(qk.makeSignConsistent([q, q]));
  expectType<Quat>(qk.exp(q));
  expectType<Quat>(qk.log(q));
  expectType<Quat>(qk.pow(q, 0.5));
  // @ts-expect-error the arc is 'shortest', 'longest' or 'as_given'
  qk.slerp(q, q, 0.5, 'short');
  // @ts-expect-error t is a number
  qk.slerp(q, q, '0.5');

  // ---- Euler ----
  const seqs: readonly EulerSequence[] = qk.eulerConventions;
  const e: EulerAngles = qk.toEuler(q, 'ZYX');
  expectType<[number, number, number]>(e.angles);
  expectType<boolean>(e.gimbalLock);
  expectType<Quat>(qk.fromEuler([0.1, 0.2, 0.3], 'xyz'));
  expectType<Quat>(qk.fromEuler(new Float64Array(3), seqs[0]));
  // @ts-expect-error not one of the 24 conventions (mixed case)
  qk.fromEuler([0, 0, 0], 'xYz');
  // @ts-expect-error not one of the 24 conventions (repeated axis)
  qk.toEuler(q, 'xxy');
  // @ts-expect-error eulerConventions is read-only
  qk.eulerConventions.push('xyz');

  // ---- geometry ----
  expectType<number>(qk.angularDistance(q, q));
  expectType<Quat>(qk.fromTwoVectors([1, 0, 0], v));
  expectType<Quat>(qk.lookRotation([0, 0, -1], [0, 1, 0]));
  expectType<Quat>(qk.lookRotation([0, 0, -1], [0, 1, 0], '+z'));
  const st = qk.swingTwist(q, [0, 0, 1]);
  expectType<Quat>(st.swing);
  expectType<Quat>(st.twist);
  // @ts-expect-error the forward axis is '-z' or '+z'
  qk.lookRotation([0, 0, -1], [0, 1, 0], 'z');

  // ---- sets ----
  expectType<Quat>(qk.mean([q, q]));
  expectType<Quat>(qk.mean([q, q], [1, 2]));
  expectType<Quat>(qk.mean([q, q], new Float64Array([1, 2])));
  expectType<Quat>(qk.alignVectors([v, [0, 1, 0]], [v, [0, 1, 0]]));
  expectType<Quat>(qk.alignVectors([v], [v], [1]));
  // @ts-expect-error mean takes an array of quaternions
  qk.mean(q);

  // ---- random ----
  expectType<Quat>(qk.randomRotation());
  expectType<Quat>(qk.randomRotation(Math.random));
  expectType<Quat>(qk.randomRotation(0.1, 0.2, 0.3));
  // @ts-expect-error three numbers or a generator
  qk.randomRotation(0.1, 0.2);

  // ---- integration ----
  expectType<Quat>(qk.integrate(q, [0, 0, 1], 0.01, 'body'));
  expectType<Vec3>(qk.angularVelocity(q, q, 0.01, 'world'));
  // @ts-expect-error the frame is 'body' or 'world'
  qk.integrate(q, [0, 0, 1], 0.01, 'local');
  // @ts-expect-error the frame is required
  qk.angularVelocity(q, q, 0.01);

  // ---- text ----
  const notation: Notation = 'hamilton';
  expectType<string>(qk.format(q));
  expectType<string>(qk.format(q, notation, 6));
  expectType<Quat>(qk.parse('[1, (0, 0, 0)]'));
  // @ts-expect-error not a notation
  qk.format(q, 'latex');

  // ---- errors ----
  try {
    qk.normalize({ w: 0, x: 0, y: 0, z: 0 });
  } catch (error) {
    if (error instanceof QuatkitError) {
      expectType<ErrorCode>(error.code);
      expectType<number>(error.position);
      expectType<string>(error.message);
      // @ts-expect-error code is read-only
      error.code = 'zero_norm';
    }
  }
  expectType<QuatkitError>(new QuatkitError('m', 'parse_error', 3));
  // @ts-expect-error not an error code
  new QuatkitError('m', 'oops');

  // ---- heap arrays and batches ----
  const order: ComponentOrder = 'xyzw';
  const f32 = new Float32Array(8);
  const f64 = new Float64Array(8);
  const h32: HeapArray<'f32'> = qk.allocF32(8);
  const h64: HeapArray<'f64'> = qk.allocF64(6);
  expectType<Float32Array>(h32.array);
  expectType<Float64Array>(h64.array);
  expectType<number>(h32.length);
  expectType<'f32'>(h32.kind);
  expectType<boolean>(h32.disposed);
  h32.dispose();
  expectType<number>(qk.heapBytes());
  const h = new qk.HeapArray('f64', 4);
  expectType<HeapArray<'f64'>>(h);
  expectType<boolean>(h instanceof qk.HeapArray);

  expectType<Float32Array>(qk.rotateVectors(q, new Float32Array(6)));
  expectType<Float64Array>(qk.rotateVectors(q, new Float64Array(6), { order }));
  expectType<HeapArray<'f64'>>(qk.rotateVectors(q, h64));
  expectType<Float32Array>(qk.rotateVectorsEach(f32, new Float32Array(6)));
  expectType<Float64Array>(qk.multiplyPairs(f64, f64, { order: 'xyzw', out: new Float64Array(8) }));
  expectType<HeapArray<'f32'>>(qk.multiplyPairs(f32, f32, { out: qk.allocF32(8) }));
  expectType<Float32Array>(qk.slerpPairs(f32, f32, 0.5));
  expectType<Float32Array>(qk.slerpPairs(f32, f32, new Float32Array(2)));
  expectType<Float64Array>(qk.normalizeArray(f64));
  expectType<Float32Array>(qk.toMat3Array(f32));
  expectType<HeapArray<'f32'>>(qk.toMat4Array(qk.allocF32(4)));
  expectType<Float32Array>(qk.rotateVectorsInverse(q, new Float32Array(6)));
  expectType<HeapArray<'f64'>>(qk.rotateVectorsInverseEach(h64, h64, { out: qk.allocF64(3) }));
  expectType<Float64Array>(qk.conjugateArray(f64, { order: 'xyzw' }));
  expectType<Float32Array>(qk.inverseArray(f32));
  expectType<Float64Array>(qk.canonicalArray(f64));
  expectType<Float32Array>(qk.angularDistancePairs(f32, f32));
  expectType<Float64Array>(qk.fromMat3Array(new Float64Array(9), { layout: 'row-major', order: 'xyzw' }));
  expectType<Float32Array>(qk.fromEulerArray(new Float32Array(3), 'ZYX'));
  expectType<HeapArray<'f32'>>(qk.toEulerArray(qk.allocF32(4), 'xyz'));
  expectType<Float64Array>(qk.fromRotationVectorArray(new Float64Array(3)));
  expectType<Float64Array>(qk.toRotationVectorArray(f64, { out: new Float64Array(3) }));
  // @ts-expect-error a convention is one of the 24 names
  qk.toEulerArray(f32, 'xyy');
  // @ts-expect-error the layout is only for the matrix functions
  qk.inverseArray(f32, { layout: 'row-major' });
  // @ts-expect-error batches take typed arrays, not number[]
  qk.normalizeArray([1, 0, 0, 0]);
  // @ts-expect-error the order is 'wxyz' or 'xyzw'
  qk.toMat3Array(f32, { order: 'zyx' });
  // @ts-expect-error HeapArray.array is read-only
  h32.array = new Float32Array(8);

  assertType<Equal<ReturnType<Quatkit['toEuler']>, EulerAngles>>();
  assertType<Equal<Parameters<Quatkit['integrate']>[3], 'body' | 'world'>>();
}
