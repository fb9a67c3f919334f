import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { messageKey } from './src/i18n/key.js';
import { firstLoad, leanBuilds } from './src/first-load.js';
import { ANSWERED, answerPath } from './src/first-answer.js';

// The page is plain static files: `vite build` writes them to dist/, which any static server can
// serve from any path (base './').
//
// `vite build --mode single` writes dist-single/index.html instead: one self-contained file (the
// JavaScript, the CSS and the wasm inlined) that works when opened from disk; scripts/single-csp.mjs
// then pins its CSP to the sha256 of the inlined script and style, and the wasm as a data: URL.
// The first load's core is found by the browser only once the script has run: preloaded from the
// HTML instead, it is fetched beside the script. Which one depends on the panel in the address
// (first-load.js), so a small inline script, the first thing in the head after the CSP (before
// the stylesheet, which would hold it back), adds the preload of that build's glue chunk and
// starts fetching and compiling its wasm; the CSP allows it by its sha256 and no other inline
// script. The math font is not preloaded: the page fetches it at start only where the system has
// no math font of its own (math-font.js, systemMathFont).
function preloadFirstLoad() {
  const schema = JSON.parse(readFileSync(new URL('./src/schema.json', import.meta.url), 'utf8'));
  const DIRS = { ...Object.fromEntries(leanBuilds(schema.panels).map((b) => [b, `pkg-lean/${b}`])), full: 'pkg' };
  return {
    name: 'xform3d-preload-first-load',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, { bundle }) {
        if (!bundle) return html;
        const files = {};
        for (const [which, dir] of Object.entries(DIRS)) {
          const glue = Object.values(bundle).find((c) => c.type === 'chunk' && c.facadeModuleId && c.facadeModuleId.split('\\').join('/').endsWith(`/web/${dir}/xform3d.js`));
          const wasm = glue && [...(glue.viteMetadata?.importedAssets || [])].find((a) => a.endsWith('.wasm'));
          if (!wasm) throw new Error(`preloadFirstLoad: no chunk with its wasm for web/${dir}`);
          files[which] = [`./${glue.fileName}`, `./${wasm}`];
        }
        // Panel id → build, for the panels whose build is not named by their id (the second
        // module's panels' 'full'), and '' → the build of the page's first
        // panel, which is shown for an empty or unknown hash. A visit the service worker serves
        // starts with the second module: the worker caches that one, not the lean builds
        // (scripts/make-sw.mjs), so its bytes are on the machine already.
        const by = { '': firstLoad(schema.panels[0]), ...Object.fromEntries(schema.panels.map((p) => [p.id, firstLoad(p)]).filter(([id, b]) => b !== id)) };
        // The wasm is fetched and compiled from here (WebAssembly.compileStreaming: V8 decodes it
        // off the main thread as it arrives), while the page's script is fetched and run; core.js
        // instantiates that module (loadFirst), or, if it failed, fetches the wasm itself.
        // Before it, the first answer of the panel in the address, where the build computed one
        // (first-answer.js): a few KB, which the first result needs instead of the core (core.js).
        // (It is not read here as it arrives: the page would then draw its result before the
        // shell's first frame, which would come later.)
        const h = 'location.hash.slice(1)';
        const code = `{const b=${JSON.stringify(by)},f=${JSON.stringify(files)},a=${JSON.stringify(ANSWERED)},p=${h}||${JSON.stringify(schema.panels[0].id)},i=${h}.split('?')[0],k=navigator.serviceWorker&&navigator.serviceWorker.controller?'full':Object.hasOwn(b,i)?b[i]:Object.hasOwn(f,i)?i:b[''],[g,w]=f[k],x=self.xform3dFirst={build:k},e=document.createElement('link');if(a.includes(p)){x.panel=p;x.answer=fetch('${answerPath("'+p+'")}');x.answer.catch(()=>{})}e.rel='modulepreload';e.href=g;document.head.append(e);if(self.WebAssembly&&WebAssembly.compileStreaming){x.module=WebAssembly.compileStreaming(fetch(w));x.module.catch(()=>{})}}`;
        const hash = createHash('sha256').update(code, 'utf8').digest('base64');
        const csp = /(<meta\s+http-equiv="Content-Security-Policy"\s+content="[^"]*script-src 'self')([^"]*"\s*\/?>)/;
        if (!csp.test(html)) throw new Error('preloadFirstLoad: the CSP meta tag was not found');
        return html.replace(csp, `$1 'sha256-${hash}'$2\n    <script>${code}</script>`);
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
