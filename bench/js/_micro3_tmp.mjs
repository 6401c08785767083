import { sin, cos, atan2, hypot } from '../../wasm/js/musl_math.js';
const M = 1024, X = new Float64Array(M), Y = new Float64Array(M);
for (let i = 0; i < M; ++i) { X[i] = Math.random() * 1.5; Y[i] = Math.random(); }
const time = (name, f) => {
  for (let k = 0; k < 2000; ++k) f();
  let best = Infinity;
  for (let s = 0; s < 10; ++s) {
    const c0 = process.cpuUsage(); const R = 300;
    for (let k = 0; k < R; ++k) f();
    const u = process.cpuUsage(c0);
    best = Math.min(best, (u.user + u.system) * 1000 / (R * M));
  }
  console.log(name, best.toFixed(2), 'ns');
};
const A = new Float64Array(1);
time('sin', () => { for (let i = 0; i < M; ++i) A[0] += sin(X[i]); });
time('Math.sin', () => { for (let i = 0; i < M; ++i) A[0] += Math.sin(X[i]); });
time('cos', () => { for (let i = 0; i < M; ++i) A[0] += cos(X[i]); });
time('atan2', () => { for (let i = 0; i < M; ++i) A[0] += atan2(Y[i], X[i]); });
time('Math.atan2', () => { for (let i = 0; i < M; ++i) A[0] += Math.atan2(Y[i], X[i]); });
time('hypot', () => { for (let i = 0; i < M; ++i) A[0] += hypot(Y[i], X[i]); });
time('empty', () => { for (let i = 0; i < M; ++i) A[0] += X[i]; });

