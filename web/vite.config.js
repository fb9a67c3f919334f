import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { readFileSync } from 'node:fs';
import { messageKey } from './src/i18n/key.js';

// The page is plain static files: `vite build` writes them to dist/, which any static server can
// serve from any path (base './').
//
// `vite build --mode single` writes dist-single/index.html instead: one self-contained file (the
// JavaScript, the CSS and the wasm inlined) that works when opened from disk; scripts/single-csp.mjs
// then pins its CSP to the sha256 of the inlined script and style, and the wasm as a data: URL.
// The first load's wasm is found by the browser only once the script has run: preloaded from the
// HTML instead, it is fetched beside the script. The wasm is the one the entry chunk imports
// (web/pkg-lite). The math font is not preloaded: the page fetches it at start only where the
// system has no math font of its own (main.js, systemMathFont).
function preloadFirstLoad() {
  return {
    name: 'xform3d-preload-first-load',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, { bundle }) {
        if (!bundle) return html;
        const entry = Object.values(bundle).find((c) => c.type === 'chunk' && c.isEntry);
        const assets = [...(entry?.viteMetadata?.importedAssets || [])];
        const wasm = assets.filter((a) => a.endsWith('.wasm'));
        const tags = [
          ...wasm.map((href) => ({ tag: 'link', attrs: { rel: 'preload', href: `./${href}`, as: 'fetch', type: 'application/wasm', crossorigin: '' }, injectTo: 'head' })),
        ];
        return { html, tags };
      },
    },
  };
}

// The Korean catalogue as shipped: web/src/i18n/ko.json (English template → Korean) keyed by
// each template's messageKey (web/src/i18n/key.js) instead of its English text.
function keyedCatalogue() {
  return {
    name: 'xform3d-keyed-catalogue',
    enforce: 'pre',
    load(id) {
      if (!/[\\/]src[\\/]i18n[\\/]ko\.json$/.test(id)) return null;
      const source = JSON.parse(readFileSync(id, 'utf8'));
      const keyed = {};
      const by = {};
      for (const [english, korean] of Object.entries(source)) {
        const key = messageKey(english);
        if (key in keyed) this.error(`ko.json: "${english}" and "${by[key]}" have the same key ${key}; change one`);
        keyed[key] = korean;
        by[key] = english;
      }
      return JSON.stringify(keyed);
    },
  };
}

export default defineConfig(({ mode }) => ({
  base: './',
  plugins: [keyedCatalogue(), ...(mode === 'single' ? [viteSingleFile()] : [preloadFirstLoad()])],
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
