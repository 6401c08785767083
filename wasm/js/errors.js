// The errors the package throws.  Argument problems are TypeError (wrong
// type) or RangeError (wrong length, non-finite, out of range); failures of
// the math itself (zero quaternion, zero axis, parse failure, ...) are
// QuatkitError carrying the core's error code (the errc's name, which
// comes from the core through module.lastError(), wasm/js/surface.js).
//
// Each entry of the package (quatkit, quatkit/rigid, quatkit/motion) is a
// bundle with its own copy of this class; `instanceof QuatkitError` is true
// for the errors of every copy (a registered symbol marks them), so one
// `catch (e) { if (e instanceof QuatkitError) … }` serves all entries.
const brand = Symbol.for('quatkit.QuatkitError');

/** A degenerate-math failure reported by the C++ core (`try_*` forms). */
export class QuatkitError extends Error {
  /**
   * @param {string} message names the function and the argument
   * @param {string} code the core's errc name: 'zero_norm', 'non_finite', 'parse_error', ...
   * @param {number} position parse offset or array index, else 0
   */
  constructor(message, code, position = 0) {
    super(message);
    this.name = 'QuatkitError';
    this.code = code;
    this.position = position;
    Object.defineProperty(this, brand, { value: true });
  }

  /** True for a QuatkitError of any entry's copy of this class . */
  static [Symbol.hasInstance](value) {
    try {
      return typeof value === 'object' && value !== null && Object.prototype.hasOwnProperty.call(value, brand);
    } catch {
      return false; // a Proxy's throwing trap: not one of ours
    }
  }
}
