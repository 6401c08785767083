// Vite builds the playground (web/) into build/web: a static folder with
// relative paths (base './') that any static host can serve.  The page
// imports the package by its name, `quatkit`, which Vite resolves through the
// repository's own package.json "exports" (self-reference) to dist/index.js.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  publicDir: false,
  clearScreen: false,
  build: {
    outDir: fileURLToPath(new URL('../build/web', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
    reportCompressedSize: false,
  },
  server: { port: 5173 },
});
