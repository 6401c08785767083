import createQuatkit from 'quatkit';
const qk = await createQuatkit();
const M = 1024, a = [], b = [], v = [];
for (let i = 0; i < M; ++i) { const q = () => { const c=[Math.random()-.5,Math.random()-.5,Math.random()-.5,Math.random()-.5]; const n=Math.hypot(...c); return {w:c[0]/n,x:c[1]/n,y:c[2]/n,z:c[3]/n}; }; a.push(q()); b.push(q()); v.push({x:Math.random(),y:Math.random(),z:Math.random()}); }
const o = { w: 0, x: 0, y: 0, z: 0 }, ov = { x: 0, y: 0, z: 0 };
const cases = {
  multiply: () => { for (let i = 0; i < M; ++i) qk.multiply(a[i], b[i], o); },
  rotate: () => { for (let i = 0; i < M; ++i) qk.rotate(a[0], v[i], ov); },
  normalize: () => { for (let i = 0; i < M; ++i) qk.normalize(a[i], o); },
  slerp: () => { for (let i = 0; i < M; ++i) qk.slerp(a[i], b[i], 0.3, o); },
  conjugate: () => { for (let i = 0; i < M; ++i) qk.conjugate(a[i], o); },
  inverse: () => { for (let i = 0; i < M; ++i) qk.inverse(a[i], o); },
  dot: () => { let s = 0; for (let i = 0; i < M; ++i) s += qk.dot(a[i], b[i]); return s; },
  fromAxisAngle: () => { for (let i = 0; i < M; ++i) qk.fromAxisAngle(v[i], 0.7); },
};
for (const [name, f] of Object.entries(cases)) {
  if (process.argv[2] && process.argv[2] !== name) continue;
  for (let k = 0; k < 3000; ++k) f();
  const c0 = process.cpuUsage(); const R = 5000;
  for (let k = 0; k < R; ++k) f();
  console.log(name, (((u) => (u.user + u.system) * 1000)(process.cpuUsage(c0)) / (R * M)).toFixed(2), 'ns');
}
const finite4 = (w, x, y, z) => typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && w - w + (x - x) + (y - y) + (z - z) === 0;
function mydot(a, b) {
  if (typeof a !== 'object' || a === null) throw 1;
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  if (!finite4(aw, ax, ay, az)) throw 2;
  if (typeof b !== 'object' || b === null) throw 3;
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  if (!finite4(bw, bx, by, bz)) throw 4;
  const d = aw * bw + ax * bx + ay * by + az * bz;
  if (d - d === 0) return d;
  throw 5;
}
{
  const f = () => { let s = 0; for (let i = 0; i < M; ++i) s += mydot(a[i], b[i]); return s; };
  for (let k = 0; k < 3000; ++k) f();
  const c0 = process.cpuUsage(); const R = 5000;
  for (let k = 0; k < R; ++k) f();
  console.log('mydot', (((u) => (u.user + u.system) * 1000)(process.cpuUsage(c0)) / (R * M)).toFixed(2), 'ns');
}
