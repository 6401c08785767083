// Emscripten JS library (--js-library): the imports of wasm/src/js_math.c.
// Each value is the Math function itself, never a wrapper ('=Math.sin'
// makes Emscripten write `var _qk_math_sin = Math.sin;`, and the import
// object hands that very function to the module): the module's sin is JS's
// Math.sin, and V8 can compile the call with no JS transition (js_math.c).
// addToLibrary is current Emscripten's name; mergeInto 3.1.x's.
(typeof addToLibrary === 'function' ? addToLibrary : (entries) => mergeInto(LibraryManager.library, entries))({
  qk_math_sin: '=Math.sin',
  qk_math_cos: '=Math.cos',
  qk_math_atan2: '=Math.atan2',
  qk_math_exp: '=Math.exp',
  qk_math_log: '=Math.log',
});
