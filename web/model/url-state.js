// The page's state in the URL query, so a view can be shared:
//   ?q1=1,0,0,0&q2=0.5,0.5,0.5,0.5&t=0.25&seq=ZYX&norm=1&arc=shortest…
// Quaternions are written by quatkit's format (shortest exact text) and read
// back by quatkit's parse, so a shared link reproduces the same doubles.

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
  p.set('cam', `${state.camera.yaw},${state.camera.pitch}`);
  p.set('lang', state.lang);
  return p.toString();
}

/** Reads what is valid in `search` over a copy of `defaults`; ignores the rest. */
export function fromQuery(qk, search, defaults, choices) {
  const p = new URLSearchParams(search);
  const s = structuredClone(defaults);
  const quat = (name) => {
    if (!p.has(name)) return;
    try {
      s[name] = qk.parse(`[${p.get(name)}]`);
    } catch {
      /* keep the default */
    }
  };
  const number = (name, key, lo, hi) => {
    const v = Number(p.get(name));
    if (p.has(name) && Number.isFinite(v) && v >= lo && v <= hi) s[key] = v;
  };
  const oneOf = (name, key, values) => {
    if (values.includes(p.get(name))) s[key] = p.get(name);
  };
  const bool = (name, key) => {
    if (p.get(name) === '1') s[key] = true;
    if (p.get(name) === '0') s[key] = false;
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
  bool('norm', 'keepNormalized');
  bool('m4', 'show4x4');
  bool('short', 'shortest');
  if (p.has('paths')) {
    const on = p.get('paths').split('.');
    for (const k of Object.keys(s.paths)) s.paths[k] = on.includes(k);
  }
  if (p.has('cam')) {
    const [yaw, pitch] = p.get('cam').split(',').map(Number);
    if (Number.isFinite(yaw) && Number.isFinite(pitch)) s.camera = { yaw, pitch: Math.max(-1.5, Math.min(1.5, pitch)) };
  }
  return s;
}
