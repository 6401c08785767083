// The modes' part of the URL query (model/url-state.js holds the rest):
//   view=keys&kt=0,1,2.5,4&kq=w,x,y,z;w,x,y,z;…&ks=1      the keyframe mode
//   view=rigid&p1=x,y,z&p2=x,y,z&twist=150&bend=30        the rigid-motion mode
// Nothing is written for the single-rotation mode (the page's default), so
// the links made before the modes existed read and write as they did.
// Quaternions are written by quatkit's format and read by its parse.
import { validKeys } from './keyframes.js';

export const views = ['single', 'keys', 'rigid'];
export const modeParams = ['view', 'kt', 'kq', 'ks', 'p1', 'p2', 'twist', 'bend'];

const compact = (qk, q) => qk.format(q, 'array_wxyz').slice(1, -1).replaceAll(' ', '');
const numbers = (text) => text.split(',').map((x) => (x.trim() === '' ? NaN : Number(x)));

export function writeModes(qk, state, p) {
  if (state.view === 'single') return;
  p.set('view', state.view);
  if (state.view === 'keys') {
    p.set('kt', state.keys.times.map(String).join(','));
    p.set('kq', state.keys.rots.map((q) => compact(qk, q)).join(';'));
    p.set('ks', String(state.keys.sel));
  } else {
    p.set('p1', state.rigid.p1.map(String).join(','));
    p.set('p2', state.rigid.p2.map(String).join(','));
    p.set('twist', String(state.rigid.twist));
    p.set('bend', String(state.rigid.bend));
  }
}

/**
 * Reads the modes' parameters of `p` into the state `s` (over its defaults);
 * the names not understood go to `ignored`, and so does a mode this build of
 * the package cannot show (not in `available`).
 */
export function readModes(qk, p, s, ignored, usable, available = views) {
  if (p.has('view')) {
    if (available.includes(p.get('view'))) s.view = p.get('view');
    else ignored.push('view');
  }
  if (p.has('kt') || p.has('kq') || p.has('ks')) {
    try {
      const times = p.has('kt') ? numbers(p.get('kt')) : s.keys.times;
      const rots = p.has('kq') ? p.get('kq').split(';').map((text) => qk.parse(`[${text}]`)) : s.keys.rots;
      const sel = p.has('ks') ? Number(p.get('ks')) : Math.min(s.keys.sel, times.length - 1);
      const keys = { times, rots, sel };
      if (validKeys(keys) && rots.every(usable)) s.keys = keys;
      else ignored.push(...['kt', 'kq', 'ks'].filter((n) => p.has(n)));
    } catch {
      ignored.push(...['kt', 'kq', 'ks'].filter((n) => p.has(n)));
    }
  }
  // In the keyframe mode the q₁ editor holds the selected key.
  if (s.view === 'keys') s.q1 = s.keys.rots[s.keys.sel];
  for (const name of ['p1', 'p2']) {
    if (!p.has(name)) continue;
    const v = numbers(p.get(name));
    if (v.length === 3 && v.every((x) => Number.isFinite(x) && Math.abs(x) <= 10)) s.rigid[name] = v;
    else ignored.push(name);
  }
  for (const name of ['twist', 'bend']) {
    if (!p.has(name)) continue;
    const v = p.get(name).trim() === '' ? NaN : Number(p.get(name));
    if (Number.isFinite(v) && Math.abs(v) <= 180) s.rigid[name] = v;
    else ignored.push(name);
  }
}
