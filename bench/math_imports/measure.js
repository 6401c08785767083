// The measurements of run.mjs, run as they are in Node and in Chromium's page
// (plain functions, no imports): microbench(bytes, now) times the loops of
// loops.c with Math.* imported directly, wrapped in a JS function, and musl's
// compiled in, and counts where each differs from JS's Math on 10⁶ inputs;
// jsloops(now) times the same loops in JS.
/** The median of 9 timings of f(...a), in ns per each of its n iterations (now() in ms). */
function medianNs(now, n, f, ...a) {
  const ts = [];
  for (let r = 0; r < 9; ++r) { const t0 = now(); f(...a); ts.push((now() - t0) * 1e6 / n); }
  ts.sort((p, q) => p - q);
  return ts[4].toFixed(2);
}
async function microbench(bytes, now) {
  const lines = [];
  const direct = { m_sin: Math.sin, m_cos: Math.cos, m_atan2: Math.atan2, m_exp: Math.exp, m_log: Math.log };
  const wrapped = { m_sin: (x) => Math.sin(x), m_cos: (x) => Math.cos(x), m_atan2: (x, y) => Math.atan2(x, y), m_exp: (x) => Math.exp(x), m_log: (x) => Math.log(x) };
  async function inst(env) {
    const { instance } = await WebAssembly.instantiate(bytes, { env, wasi_snapshot_preview1: new Proxy({}, { get: () => () => 0 }) });
    instance.exports._initialize?.();
    return instance.exports;
  }
  const D = await inst(direct), W = await inst(wrapped);
  const N = 1e6;
  const time = (f, ...a) => medianNs(now, N, f, ...a);
  for (const [name, x0, step] of [['sin', 0.1, 1e-6], ['atan2', 0.1, 1e-6], ['sincos', 0.1, 1e-6], ['sin', 1, 1e-3]]) {
    lines.push(`${name} x0=${x0}: direct import ${time(D['loop_js_' + name], x0, step, N)} ns, wrapped import ${time(W['loop_js_' + name], x0, step, N)} ns, musl in wasm ${time(D['loop_musl_' + name], x0, step, N)} ns`);
  }
  const mem = new Float64Array(D.memory.buffer);
  const inp = D.in_ptr() / 8, outp = D.out_ptr() / 8;
  let seed = 12345;
  const rnd = () => { seed = (seed * 1103515245 + 12345) >>> 0; return seed / 2 ** 32; };
  const buf = new Float64Array(2);
  const u32 = new Uint32Array(buf.buffer);
  const diffs = new Array(5).fill(0), muslDiffs = new Array(5).fill(0);
  const fns = [Math.sin, Math.cos, Math.atan2, Math.exp, Math.log];
  let total = 0;
  const same = (a, b) => Object.is(a, b) || (a !== a && b !== b);
  for (let round = 0; round < 16; ++round) {
    const n = 65536;
    for (let i = 0; i < n; ++i) {
      const k = i % 4;
      let x, y;
      if (k === 0) { x = (rnd() - 0.5) * 8; y = (rnd() - 0.5) * 8; }
      else if (k === 1) { x = (rnd() - 0.5) * 2 ** (rnd() * 60 - 30); y = rnd() * 2 ** (rnd() * 20 - 10); }
      else if (k === 2) { u32[0] = Math.floor(rnd() * 2 ** 32); u32[1] = Math.floor(rnd() * 2 ** 32); x = buf[0]; y = (rnd() - 0.5) * 1e300; }
      else { const e = [0, -0, Infinity, -Infinity, NaN, 5e-324, 1e308, Math.PI, -Math.PI / 2, 1e22, 2 ** 1023]; x = e[i % e.length]; y = e[(i >> 3) % e.length]; }
      mem[inp + 2 * i] = x; mem[inp + 2 * i + 1] = y;
    }
    total += n;
    for (let f = 0; f < 5; ++f) {
      D.apply(f, n);
      for (let i = 0; i < n; ++i) { const ref = fns[f](mem[inp + 2 * i], mem[inp + 2 * i + 1]); if (!same(mem[outp + i], ref)) diffs[f]++; }
      D.apply(f + 5, n);
      for (let i = 0; i < n; ++i) { const ref = fns[f](mem[inp + 2 * i], mem[inp + 2 * i + 1]); if (!same(mem[outp + i], ref)) muslDiffs[f]++; }
    }
  }
  lines.push(`inputs ${total}; direct import vs JS Math (sin cos atan2 exp log): ${diffs}; musl vs JS Math: ${muslDiffs}`);
  return lines.join('\n');
}
function jsloops(now) {
  const N = 1e6;
  const time = (f, ...a) => medianNs(now, N, f, ...a);
  function sinLoop(x, step, n) { let s = 0; for (let i = 0; i < n; ++i) { s += Math.sin(x); x += step; } return s; }
  function atan2Loop(x, step, n) { let s = 0; for (let i = 0; i < n; ++i) { s += Math.atan2(x, 1.5 - x); x += step; } return s; }
  function sincosLoop(x, step, n) { let s = 0; for (let i = 0; i < n; ++i) { s += Math.sin(x) * Math.cos(x); x += step; } return s; }
  return `JS loops: sin ${time(sinLoop, 0.1, 1e-6, N)} ns, atan2 ${time(atan2Loop, 0.1, 1e-6, N)} ns, sincos ${time(sincosLoop, 0.1, 1e-6, N)} ns, sin x0=1 ${time(sinLoop, 1, 1e-3, N)}`;
}
