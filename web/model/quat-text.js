// Reading a quaternion pasted from anywhere, and writing one in the order
// the user works in.  Four bare numbers — "(x, y, z, w)" from Unity or
// three.js, "[a b c d]" from numpy or Eigen, "a, b, c, d", a glTF
// "rotation": […] — are read in the component order the user chose (wxyz
// or xyzw), never guessed; named components ("x: … y: … z: … w: …" from
// ROS, "_x: …" from three.js) are read by name; the sheet's [s, (x, y, z)]
// and Hamilton's w + xi + yj + zk go to quatkit's parse, which also
// reports the offset of anything it cannot read.  Every result says how it
// was read, so the page can say which order it used.
import { parseNumber } from '../ui/numbers.js';

export const componentOrders = ['wxyz', 'xyzw'];

const number = String.raw`[+-]?(?:\d+(?:[.,]\d+)?\.?|[.,]\d+)(?:e[+-]?\d+)?`;
// A name not inside a word ("dtype=" is not y): after a non-letter, digits
// included, since a single-line field joins pasted lines ("0.0y: 0.0").
const named = new RegExp(String.raw`(?:^|[^a-z_])_?([wxyz])\s*[:=]\s*(${number})`, 'gi');

/** {w, x, y, z} from four named components, or null when the text does not name each exactly once. */
function byName(text) {
  const found = {};
  for (const [, name, value] of text.matchAll(named)) {
    const c = name.toLowerCase();
    if (c in found) return null;
    found[c] = parseNumber(value);
  }
  const values = ['w', 'x', 'y', 'z'].map((c) => found[c]);
  return values.every(Number.isFinite) ? { w: values[0], x: values[1], y: values[2], z: values[3] } : null;
}

/**
 * Four numbers of a bare list, or null.  A list separated by ";" may use
 * decimal commas; otherwise commas separate, unless the numbers are
 * separated by spaces only ("0,5 0,5 0,5 0,5").
 */
function listOfFour(text) {
  let body = text
    .replace(/^\s*"?\w+"?\s*[:=]\s*(?=[[(])/, '') // "rotation": [ … ]
    .replace(/,?\s*dtype\s*=\s*[\w.]+\s*\)?\s*$/, ')') // numpy's float32 repr
    .trim();
  if (/\[[^\]()]*\(/.test(body)) return null; // the sheet's [s, (x, y, z)]
  body = body.replace(/^(?:new\s+)?[A-Za-z_][\w.:]*\s*(?=\()/, ''); // np.array(…), Quaternion(…), THREE.Quaternion(…)
  if (/[^\d\s.,;:+\-eE()[\]{}]/.test(body)) return null; // letters other than exponents: not a bare list
  body = body.replace(/[()[\]{}]/g, ' ').trim();
  if (body === '') return null;
  const separators = body.includes(';') ? [/\s*;\s*/] : [/\s*,\s*|\s+/, /\s+/];
  for (const separator of separators) {
    const parts = body.split(separator).filter((p) => p !== '');
    const values = parts.map(parseNumber);
    if (parts.length === 4 && values.every(Number.isFinite)) return values;
  }
  return null;
}

/**
 * The quaternion in `text` and how it was read: 'wxyz' or 'xyzw' (a bare
 * list, in the chosen `order`), 'names', 'sheet' or 'hamilton'.  Throws
 * quatkit's parse error (with its offset) for text that is none of these.
 */
export function readQuaternion(qk, text, order) {
  const s = String(text).replaceAll('−', '-');
  const list = listOfFour(s);
  if (list !== null) return { q: order === 'xyzw' ? qk.fromXYZW(list) : qk.fromWXYZ(list), read: order };
  const names = byName(s);
  if (names !== null) return { q: qk.fromWXYZ([names.w, names.x, names.y, names.z]), read: 'names' };
  const q = qk.parse(s);
  return { q, read: /\(/.test(s) ? 'sheet' : /[ijk]/i.test(s) ? 'hamilton' : 'wxyz' };
}

/**
 * q as text in a notation ('sheet', 'hamilton', or 'array_wxyz' — the
 * array, written in `order`), every number quatkit's shortest exact text.
 */
export function writeQuaternion(qk, q, notation, order = 'wxyz') {
  if (notation === 'array_wxyz' && order === 'xyzw') return qk.format(qk.fromWXYZ(qk.toArray(q, 'xyzw')), 'array_wxyz');
  return qk.format(q, notation);
}
