import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

// The page is plain static files: `vite build` writes them to dist/, which any static server can
// serve from any path (base './').
//
// `vite build --mode single` writes dist-single/index.html instead: one self-contained file (the
// JavaScript, the CSS and the wasm inlined) that works when opened from disk; scripts/single-csp.mjs
// then pins its CSP to the sha256 of the inlined script and style, and the wasm as a data: URL.
export default defineConfig(({ mode }) => ({
  base: './',
  plugins: mode === 'single' ? [viteSingleFile()] : [],
  build: {
    outDir: mode === 'single' ? 'dist-single' : 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Never inline the wasm as a data: URL in the served build (the CSP allows only 'self').
    assetsInlineLimit: mode === 'single' ? 100_000_000 : 0,
  },
  server: { host: '127.0.0.1', port: 5173, strictPort: true, fs: { allow: ['..'] } },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
}));
