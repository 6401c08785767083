// A few MathML elements, built in the DOM (MathML Core: native in Chromium,
// Firefox and Safari — no library, nothing to download).  Formulas are built
// once; only the numbers substituted in them change (`put`), and only when
// their value does, so the panel costs nothing while nothing moves.
import { fixed, scientific } from '../ui/numbers.js';

const NS = 'http://www.w3.org/1998/Math/MathML';

/** m('mfrac', {}, a, b); strings become text. */
export function m(tag, attrs = {}, ...children) {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  for (const c of children.flat()) if (c !== null && c !== undefined) el.append(c);
  return el;
}
export const mi = (t) => m('mi', t.length > 1 ? { mathvariant: 'normal' } : {}, t);
const fences = new Set(['(', ')', '[', ']', '‖', '|']);
/** An operator; fences do not stretch (use `fence` for one that should). */
export const mo = (t) => m('mo', fences.has(t) ? { stretchy: 'false' } : {}, t);
export const fence = (t) => m('mo', {}, t);
export const mn = (t) => m('mn', {}, t);
export const row = (...c) => m('mrow', {}, ...c);
export const frac = (a, b) => m('mfrac', {}, a, b);
export const sqrt = (...c) => m('msqrt', {}, ...c);
export const sub = (b, s) => m('msub', {}, b, s);
export const sup = (b, s) => m('msup', {}, b, s);
export const block = (...c) => m('math', { display: 'block' }, ...c);
export const table = (rows) => m('mtable', { columnalign: 'right center left' }, rows.map((cells) => m('mtr', {}, cells.map((c) => m('mtd', {}, c)))));

const operators = new Set(['=', '+', '−', '·', '×', '[', ']', '(', ')', ',', '‖', '≠', '/', '≤', '>', '<', '|', '∘']);
/** One token: a number, an operator, a name; `a_b` is a subscript, `a^b` a superscript (b read the same way). */
function token(t) {
  const both = /^([^_^]+)_([^_^]+)\^(.+)$/.exec(t); // q_2^−1
  if (both) return m('msubsup', {}, token(both[1]), token(both[2]), token(both[3]));
  const u = t.indexOf('_');
  if (u > 0) return sub(token(t.slice(0, u)), token(t.slice(u + 1)));
  const c = t.indexOf('^');
  if (c > 0) return sup(token(t.slice(0, c)), token(t.slice(c + 1)));
  if (/^−\d/.test(t)) return row(mo('−'), mn(t.slice(1)));
  if (/^[\d.]+$/.test(t)) return mn(t);
  if (operators.has(t)) return mo(t);
  return mi(t);
}
/** A formula written as space-separated tokens: f('q = [ s , v ]'). */
export const f = (text) => text.split(' ').filter(Boolean).map(token);

/** A number slot (an <mn>), named by data-role for the tests, its exact value kept in data-value. */
export function slot(role) {
  const el = mn('');
  el.dataset.role = role;
  return el;
}
/** Writes x into a slot (in parentheses when negative, for a factor); nothing when it holds x already. */
export function put(el, x, { digits = 4, paren = false, text } = {}) {
  const exact = String(x);
  if (el.dataset.value === exact && el.dataset.digits === String(digits)) return;
  el.dataset.value = exact;
  el.dataset.digits = String(digits);
  let s = text ?? (Math.abs(x) >= 1e6 && Number.isFinite(x) ? scientific(x, 3) : fixed(x, digits)); // (sin θ ≈ 0 makes huge coefficients)
  if (s === 'NaN') s = 'NaN';
  else if (s === 'Infinity' || s === '-Infinity') s = s.replace('Infinity', '∞').replace('-', '−');
  el.textContent = paren && s.startsWith('−') ? `(${s})` : s;
}

/** [s, (x, y, z)] with four slots; `set(q)` fills them. */
export function quatSlots(role) {
  const el = { w: slot(`${role}-w`), x: slot(`${role}-x`), y: slot(`${role}-y`), z: slot(`${role}-z`) };
  const node = row(mo('['), el.w, mo(','), mo('('), el.x, mo(','), el.y, mo(','), el.z, mo(')'), mo(']'));
  node.dataset.role = role;
  return {
    node,
    set(q, digits = 4) {
      const exact = q === null ? '' : JSON.stringify([q.w, q.x, q.y, q.z]);
      if (node.dataset.q !== exact) node.dataset.q = exact;
      for (const c of ['w', 'x', 'y', 'z']) put(el[c], q === null ? NaN : q[c], { digits });
    },
  };
}
/** (x, y, z) with three slots. */
export function vecSlots(role, { paren = false } = {}) {
  const el = [slot(`${role}-x`), slot(`${role}-y`), slot(`${role}-z`)];
  const node = row(mo('('), el[0], mo(','), el[1], mo(','), el[2], mo(')'));
  node.dataset.role = role;
  return {
    node,
    set(v, digits = 4) {
      const exact = JSON.stringify(v);
      if (node.dataset.v !== exact) node.dataset.v = exact;
      v.forEach((x, i) => put(el[i], x, { digits, paren }));
    },
  };
}
