// Copied with index.html, main.js, areas.html and areas.js into a temporary
// project that has the packed quatkit tarball installed; built there by the
// repository's Vite.  A plain object: the temporary project does not have
// `vite` itself.  Two pages: the main entry alone, and the area entries alone.
import { fileURLToPath } from 'node:url';

export default {
  logLevel: 'warn',
  clearScreen: false,
  build: {
    outDir: 'site',
    emptyOutDir: true,
    rolldownOptions: {
      input: {
        main: fileURLToPath(new URL('./index.html', import.meta.url)),
        areas: fileURLToPath(new URL('./areas.html', import.meta.url)),
      },
    },
  },
};
