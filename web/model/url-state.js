// The page's state in the URL query, so a view can be shared:
//   ?q1=1,0,0,0&q2=0.5,0.5,0.5,0.5&t=0.25&seq=ZYX&norm=1&arc=shortest…
// (order: the component order of text and arrays, unit: deg or rad,
// mat: column- or row-vector matrices).
// Quaternions are written by quatkit's format (shortest exact text) and read
// back by quatkit's parse, so a shared link reproduces the same doubles.

import { modeParams, writeModes, readModes } from './mode-url.js';

const flag = (v) => (v ? '1' : '0');

export function toQuery(qk, state) {
  const p = new URLSearchParams();
  const compact = (q) => qk.format(q, 'array_wxyz').slice(1, -1).replaceAll(' ', '');
  p.set('q1', compact(state.q1));
  p.set('q2', compact(state.q2));
  p.set('t', String(state.t));
  p.set('seq', state.eulerSeq);
  p.set('norm', flag(state.keepNormalized));
  p.set('m4', flag(state.show4x4));
  p.set('short', flag(state.shortest));
  p.set('mode', state.mode);
  p.set('speed', String(state.speed));
  p.set('show', state.subject);
  p.set('paths', Object.keys(state.paths).filter((k) => state.paths[k]).join('.'));
  p.set('text', state.notation);
  p.set('order', state.order);
  p.set('unit', state.angleUnit);
  p.set('mat', state.matrixLayout);
  p.set('cam', `${state.camera.yaw},${state.camera.pitch}`);
  p.set('lang', state.lang);
  if (state.view) writeModes(qk, state, p); // the keyframe and rigid-motion modes (model/mode-url.js)
  return p.toString();
}

/**
 * Reads what is valid in `search` over a copy of `defaults`; the names of
 * the parameters it could not use (malformed, out of range, unknown) are
 * pushed to `ignored`, so the page can say the link was not fully understood.
 * A quaternion must also pass `usable` (the page refuses what it cannot show).
 */
export function fromQuery(qk, search, defaults, choices, ignored = [], usable = () => true) {
  const p = new URLSearchParams(search);
  const s = structuredClone(defaults);
  const known = new Set(['q1', 'q2', 't', 'speed', 'seq', 'mode', 'show', 'text', 'lang', 'norm', 'm4', 'short', 'paths', 'cam', 'order', 'unit', 'mat', ...(defaults.view ? modeParams : [])]);
  for (const name of new Set(p.keys())) if (!known.has(name)) ignored.push(name);
  const quat = (name) => {
    if (!p.has(name)) return;
    try {
      const q = qk.parse(`[${p.get(name)}]`);
      if (usable(q)) s[name] = q;
      else ignored.push(name);
    } catch {
      ignored.push(name); // keep the default
    }
  };
  const number = (name, key, lo, hi) => {
    if (!p.has(name)) return;
    const v = p.get(name).trim() === '' ? NaN : Number(p.get(name));
    if (Number.isFinite(v) && v >= lo && v <= hi) s[key] = v;
    else ignored.push(name);
  };
  const oneOf = (name, key, values) => {
    if (!p.has(name)) return;
    if (values.includes(p.get(name))) s[key] = p.get(name);
    else ignored.push(name);
  };
  const bool = (name, key) => {
    if (!p.has(name)) return;
    if (p.get(name) === '1') s[key] = true;
    else if (p.get(name) === '0') s[key] = false;
    else ignored.push(name);
  };
  quat('q1');
  quat('q2');
  number('t', 't', 0, 1);
  number('speed', 'speed', 0.1, 3);
  oneOf('seq', 'eulerSeq', choices.eulerConventions);
  oneOf('mode', 'mode', ['loop', 'pingpong']);
  oneOf('show', 'subject', ['slerp', 'nlerp', 'lerp', 'q1', 'q2']);
  oneOf('text', 'notation', ['sheet', 'hamilton', 'array_wxyz']);
  oneOf('lang', 'lang', choices.languages);
  oneOf('order', 'order', ['wxyz', 'xyzw']);
  oneOf('unit', 'angleUnit', ['deg', 'rad']);
  oneOf('mat', 'matrixLayout', ['column', 'row']);
  bool('norm', 'keepNormalized');
  bool('m4', 'show4x4');
  bool('short', 'shortest');
  if (p.has('paths')) {
    const on = p.get('paths').split('.').filter((k) => k !== '');
    if (on.every((k) => k in s.paths)) for (const k of Object.keys(s.paths)) s.paths[k] = on.includes(k);
    else ignored.push('paths');
  }
  if (p.has('cam')) {
    const parts = p.get('cam').split(',');
    const [yaw, pitch] = parts.map((x) => (x.trim() === '' ? NaN : Number(x)));
    if (parts.length === 2 && Number.isFinite(yaw) && Number.isFinite(pitch)) s.camera = { yaw, pitch: Math.max(-1.5, Math.min(1.5, pitch)) };
    else ignored.push('cam');
  }
  if (s.view) readModes(qk, p, s, ignored, usable, choices.views);
  return s;
}
