// `require('quatkit')`: the CommonJS entry.  The package is an ES module
// whose main entry waits for the WebAssembly module (top-level await), which
// require() cannot do on any Node version.  So CommonJS code gets the
// asynchronous form, `await require('quatkit').createQuatkit()`, which
// resolves to the same default instance as the ES module's exports; reading
// any other name of the API here throws a TypeError that says so.
// The same for the area entries: bundle.mjs writes this file as
// dist/index.cjs, dist/rigid.cjs (`require('quatkit/rigid').createRigid()`)
// and dist/motion.cjs (`createMotion()`), the marked values replaced.
'use strict';

const entry = /* entry */ 'quatkit';
const factory = /* factory */ 'createQuatkit';

/** Loads the entry's module and resolves to its API (the same instance as the ES module's when called without options). */
function load(options) {
  return import(/* module */ './create.js').then((m) => m[factory](options));
}
Object.defineProperty(load, 'name', { value: factory });

// The ES module's other exports; bundle.mjs writes the list when it builds dist/.
const esmOnlyNames = new Set(/* export names */ []);

module.exports = new Proxy(
  { [factory]: load, default: load },
  {
    get(target, name, receiver) {
      if (typeof name === 'string' && !(name in target) && esmOnlyNames.has(name)) {
        throw new TypeError(
          `${entry}: require('${entry}').${name} is not available: require() cannot wait for the WebAssembly module to load. ` +
            `In CommonJS use \`const { ${name} } = await import('${entry}')\`, ` +
            `or \`const qk = await require('${entry}').${factory}()\` and the functions of \`qk\``,
        );
      }
      return Reflect.get(target, name, receiver);
    },
  },
);
