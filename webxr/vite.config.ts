// vite builds the app into webxr/dist/ (relative asset paths, so flockxr-server can serve it
// from any web root).
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 1500, sourcemap: true },
});
