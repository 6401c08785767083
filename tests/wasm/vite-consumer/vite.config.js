// Copied with index.html and main.js into a temporary project that has the
// packed quatkit tarball installed; built there by the repository's Vite.
// A plain object: the temporary project does not have `vite` itself.
export default {
  logLevel: 'warn',
  clearScreen: false,
  build: {
    outDir: 'site',
    emptyOutDir: true,
  },
};
