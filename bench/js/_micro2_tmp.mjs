import createQuatkit from 'quatkit';
const qk = await createQuatkit();
const M = 1024, a = [], b = [];
const q = () => { const c=[Math.random()-.5,Math.random()-.5,Math.random()-.5,Math.random()-.5]; const n=Math.hypot(...c); return {w:c[0]/n,x:c[1]/n,y:c[2]/n,z:c[3]/n}; };
for (let i = 0; i < M; ++i) { a.push(q()); b.push(q()); }
const o = { w: 0, x: 0, y: 0, z: 0 };
const numbers4 = (w, x, y, z) => typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number';
const finite4 = (w, x, y, z) => typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && w - w + (x - x) + (y - y) + (z - z) === 0;
function bad() { throw new Error('x'); }
function m1(a, b, o) {
  if (typeof a !== 'object' || a === null) bad('multiply', 'a', a);
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  if (!numbers4(aw, ax, ay, az)) bad('multiply', 'a', a, aw, ax, ay, az);
  if (typeof b !== 'object' || b === null) bad('multiply', 'b', b);
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  if (!numbers4(bw, bx, by, bz)) bad('multiply', 'b', b, bw, bx, by, bz);
  const w = aw * bw - ax * bx - ay * by - az * bz, x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx, z = aw * bz + ax * by - ay * bx + az * bw;
  if (finite4(w, x, y, z)) { o.w = w; o.x = x; o.y = y; o.z = z; return o; }
  return bad();
}
function m2(a, b, o) {
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  o.w = aw * bw - ax * bx - ay * by - az * bz; o.x = aw * bx + ax * bw + ay * bz - az * by;
  o.y = aw * by - ax * bz + ay * bw + az * bx; o.z = aw * bz + ax * by - ay * bx + az * bw;
  return o;
}
const isOut = (out) => typeof out === 'object' && out !== null && typeof out.length !== 'number';
function writeQuat(fn, o, w, x, y, z) {
  if (!('w' in o && 'x' in o && 'y' in o && 'z' in o)) bad(fn, o);
  try { o.w = w; o.x = x; o.y = y; o.z = z; return o; } catch (error) { return bad(fn, error); }
}
function m3(a, b, o) {
  if (typeof a !== 'object' || a === null) bad('multiply', 'a', a);
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  if (!numbers4(aw, ax, ay, az)) bad('multiply', 'a', a, aw, ax, ay, az);
  if (typeof b !== 'object' || b === null) bad('multiply', 'b', b);
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  if (!numbers4(bw, bx, by, bz)) bad('multiply', 'b', b, bw, bx, by, bz);
  if (o !== undefined && !isOut(o)) bad('multiply', o);
  const w = aw * bw - ax * bx - ay * by - az * bz, x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx, z = aw * bz + ax * by - ay * bx + az * bw;
  if (finite4(w, x, y, z)) return o === undefined ? { w, x, y, z } : writeQuat('multiply', o, w, x, y, z);
  return bad();
}
const time = (name, f) => {
  for (let k = 0; k < 3000; ++k) f();
  let best = Infinity;
  for (let s = 0; s < 15; ++s) {
    const c0 = process.cpuUsage(); const R = 300;
    for (let k = 0; k < R; ++k) f();
    const u = process.cpuUsage(c0);
    best = Math.min(best, (u.user + u.system) * 1000 / (R * M));
  }
  console.log(name, best.toFixed(2), 'ns');
};
const which = process.argv[2];
if (which === 'all') for (let r = 0; r < 3; ++r) {
  time('m1', () => { for (let i = 0; i < M; ++i) m1(a[i], b[i], o); });
  time('m3', () => { for (let i = 0; i < M; ++i) m3(a[i], b[i], o); });
  time('qk', () => { for (let i = 0; i < M; ++i) qk.multiply(a[i], b[i], o); });
  const mul = qk.multiply;
  time('mul', () => { for (let i = 0; i < M; ++i) mul(a[i], b[i], o); });
}
if (which === 'm1') time('m1', () => { for (let i = 0; i < M; ++i) m1(a[i], b[i], o); });
if (which === 'm2') time('m2', () => { for (let i = 0; i < M; ++i) m2(a[i], b[i], o); });
if (which === 'qk') time('qk', () => { for (let i = 0; i < M; ++i) qk.multiply(a[i], b[i], o); });
if (which === 'qkn') time('qkn', () => { for (let i = 0; i < M; ++i) qk.normalize(a[i], o); });
