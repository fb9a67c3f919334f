import { defineConfig } from 'vite';

// The page is plain static files: `vite build` writes them to dist/, which any static server can
// serve from any path (base './').
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Never inline the wasm as a data: URL (the CSP allows only 'self').
    assetsInlineLimit: 0,
  },
  server: { host: '127.0.0.1', port: 5173, strictPort: true, fs: { allow: ['..'] } },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
});
