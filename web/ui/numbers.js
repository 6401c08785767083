// How numbers are written on the page.  The values come from quatkit; this
// only rounds them for reading (the exact value is kept in data-value).

const minus = (s) => s.replace(/^-/, '−');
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
  const [mantissa, exponent] = x.toExponential(1).split('e');
  const sup = exponent.replace(/^\+/, '').replace(/[-0-9]/g, (c) => superscripts[c]);
  return `${minus(mantissa)} × 10${sup}`;
}

/** A value for an <input type="number">: rounded, plain ASCII minus. */
export function inputValue(x, digits = 4) {
  let s = x.toFixed(digits).replace(/\.?0+$/, '');
  if (s === '-0' || s === '') s = '0';
  return s;
}
