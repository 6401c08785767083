// How numbers are written on the page and read back from its fields.  The
// values come from quatkit; this only rounds them for reading (the exact
// value is kept in data-value) and reads what a person types.
//
// One minus sign on display: U+2212 "−" everywhere the page writes a
// number, never "−0"; fields accept "-" and "−" alike, and a decimal comma
// as well as a point, whatever the language (45,5 is 45.5).

const minus = (s) => s.replaceAll('-', '−');
/**
 * Text from quatkit (qk.format) as the page displays it: never "−0" (a negative zero component is
 * shown as 0), and the one minus sign, U+2212. Copied text keeps quatkit's exact ASCII form.
 */
export const displayMinus = (s) => minus(s.replace(/-0(?![\d.eE])/g, '0'));
const superscripts = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };

/** Fixed decimals, without "−0.000". */
export function fixed(x, digits = 4) {
  if (!Number.isFinite(x)) return String(x);
  let s = x.toFixed(digits);
  if (/^-0\.?0*$/.test(s)) s = s.slice(1);
  return minus(s);
}

/** Small errors in scientific form, others fixed. */
export function small(x) {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  if (Math.abs(x) >= 1e-3) return fixed(x, 4);
  return scientific(x, 1);
}

/** x as "m × 10ⁿ" with `digits` decimals in m (NaN and ±∞ as String gives them). */
export function scientific(x, digits = 3) {
  if (!Number.isFinite(x)) return String(x);
  const [mantissa, exponent] = x.toExponential(digits).split('e');
  const sup = exponent.replace(/^\+/, '').replace(/[-0-9]/g, (c) => superscripts[c]);
  return `${minus(mantissa)} × 10${sup}`;
}

/**
 * The text an editable field shows for x: at most `decimals` decimals,
 * trailing zeros dropped; scientific ("1e50", "1.5e−50") where fixed
 * decimals would lose the value (|x| < 10^−decimals) or spell it at length
 * (|x| ≥ 1e6).  Never "−0".
 */
export function fieldText(x, decimals = 4) {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  let s;
  if (a >= 1e6 || a < 10 ** -decimals) {
    const [mantissa, exponent] = x.toExponential(Math.max(decimals - 1, 0)).split('e');
    s = `${mantissa.replace(/\.?0+$/, '')}e${exponent.replace(/^\+/, '')}`;
  } else {
    s = x.toFixed(decimals).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
    if (/^-0$/.test(s)) s = '0';
  }
  return minus(s);
}

/**
 * The number a person typed, or NaN: an optional sign ("-", "−" or "+"),
 * digits with a decimal point or comma, an optional exponent (e−5 too).
 * Surrounding spaces are ignored; anything else (empty text, thousands
 * separators, "1..2", hexadecimal, "NaN") is not a number.
 */
export function parseNumber(text) {
  const s = String(text).trim().replaceAll('−', '-').replace(',', '.');
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(s)) return NaN;
  const v = Number(s);
  return Number.isFinite(v) ? v : NaN;
}
