// `require('quatkit')`: the CommonJS entry.  The package is an ES module
// whose main entry waits for the WebAssembly module (top-level await), which
// require() cannot do on any Node version.  So CommonJS code gets the
// asynchronous form, `await require('quatkit').createQuatkit()`, which
// resolves to the same default instance as the ES module's exports; reading
// any other name of the API here throws a TypeError that says so.
'use strict';

/** Loads quatkit and resolves to the API (the same instance as `import 'quatkit'` when called without options). */
function createQuatkit(options) {
  return import('./create.js').then((m) => m.createQuatkit(options));
}

// The ES module's other exports; bundle.mjs writes the list when it builds dist/.
const esmOnlyNames = new Set(/* export names */ []);

module.exports = new Proxy(
  { createQuatkit, default: createQuatkit },
  {
    get(target, name, receiver) {
      if (typeof name === 'string' && !(name in target) && esmOnlyNames.has(name)) {
        throw new TypeError(
          `quatkit: require('quatkit').${name} is not available: require() cannot wait for the WebAssembly module to load. ` +
            `In CommonJS use \`const { ${name} } = await import('quatkit')\`, ` +
            "or `const qk = await require('quatkit').createQuatkit()` and the functions of `qk`",
        );
      }
      return Reflect.get(target, name, receiver);
    },
  },
);
