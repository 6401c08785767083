// package.json's "prepare" script: refuses to make a package without dist/.
// dist/ is built by Emscripten (`npm run build:wasm`) and is not in git, so
//  - `npm install <git url>` (npm prepares a git dependency by running
//    `npm install` in its clone, with _PACOTE_NO_PREPARE_ set) and
//  - `npm pack` / `npm publish` in a tree that was never built
// would otherwise give a package whose entry does not exist.  They stop here
// instead, with the way that works.  In the development tree (`npm ci`,
// `npm install`) dist/ is built later by `npm test` / `npm start`: nothing to do.
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const built = ['index.js', 'create.js', 'index.cjs', 'quatkit.d.ts', 'quatkit_simd.wasm', 'quatkit_scalar.wasm'].every((f) =>
  existsSync(path.join(root, 'dist', f)),
);
const gitDependency = process.env._PACOTE_NO_PREPARE_ !== undefined;
const packing = ['pack', 'publish'].includes(process.env.npm_command);

if (!built && gitDependency) {
  console.error(
    'quatkit: a git install cannot work: the package is dist/, which is built with Emscripten and is not in git.\n' +
      'Install the tarball instead: in a clone, `npm run build:wasm && npm pack` makes quatkit-<version>.tgz;\n' +
      'then `npm install /path/to/quatkit-<version>.tgz` in your project (README.md, "Getting it").',
  );
  process.exit(1);
}
if (!built && packing) {
  console.error('quatkit: dist/ is not built: run `npm run build:wasm` first, then `npm pack` again.');
  process.exit(1);
}
