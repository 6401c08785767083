// The errors the package throws.  Argument problems are TypeError (wrong
// type) or RangeError (wrong length, non-finite, out of range); failures of
// the math itself (zero quaternion, zero axis, parse failure, ...) are
// QuatkitError carrying the core's error code (the errc's name, which
// comes from the core through module.lastError(), wasm/js/surface.js).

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
  }
}

