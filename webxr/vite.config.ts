// vite builds the app into webxr/dist/ (relative asset paths, so flockxr-server can serve it
// from any web root). `vite build --mode test` makes the test build instead: the same app with
// its test hooks (window.__flockxr) and a preserved drawing buffer for the browser tests and
// the frame-time benchmark; every other mode leaves both out (__FLOCKXR_TEST_BUILD__ false,
// and the hooks are tree-shaken away).
import { defineConfig } from 'vite';

export default defineConfig(({ mode }) => ({
  base: './',
  define: { __FLOCKXR_TEST_BUILD__: JSON.stringify(mode === 'test') },
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 1500, sourcemap: true },
}));
