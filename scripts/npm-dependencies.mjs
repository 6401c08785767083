// Installs the npm dependencies when node_modules is missing or older than
// package-lock.json (the test tools: typescript, gl-matrix, three, vite,
// playwright-core).
import { existsSync, statSync } from 'node:fs';
import path from 'node:path';
import { root, runOrExit } from './native.mjs';

export function ensureNpmDependencies() {
  const lock = path.join(root, 'package-lock.json');
  const installed = path.join(root, 'node_modules', '.package-lock.json');
  const stale = !existsSync(installed) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(installed).mtimeMs);
  if (!stale) return;
  runOrExit('npm', existsSync(lock) ? ['ci', '--no-audit', '--no-fund'] : ['install', '--no-audit', '--no-fund']);
}
