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
    // Two pages: the playground and the benchmark page (bench.html), which
    // bundles bench/js (the code `npm run bench` runs in Node) with gl-matrix and three.js.
    rollupOptions: {
      input: {
        index: fileURLToPath(new URL('./index.html', import.meta.url)),
        bench: fileURLToPath(new URL('./bench.html', import.meta.url)),
      },
    },
  },
  server: { port: 5173 },
});
