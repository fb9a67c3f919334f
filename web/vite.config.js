import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { gzipSync } from 'node:zlib';
import { messageKey } from './src/i18n/key.js';
import { ANSWERED, answerPath } from './src/first-answer.js';

// The page is plain static files: `vite build` writes them to dist/, which any static server can
// serve from any path (base './').
//
// `vite build --mode single` writes dist-single/index.html instead: one self-contained file (the
// JavaScript, the CSS and the wasm inlined) that works when opened from disk; scripts/single-csp.mjs
// then pins its CSP to the sha256 of the inlined script and style, and the wasm as a data: URL.
// The first result needs the panel's first answer (first-answer.js: the build computes one for
// every panel's starting request), a few KB, and not the core, which the page fetches once that
// result is on the screen (main.js). The page's script would find the answer only once it has
// run: fetched from the HTML instead, it comes beside the script. Which one depends on the panel
// in the address, so a small inline script, the first thing in the head after the CSP (before the
// stylesheet, which would hold it back), starts fetching it; the CSP allows it by its sha256 and
// no other inline script. (The answer is not read here as it arrives: the page would then draw
// its result before the shell's first frame, which would come later.) The math font is not
// preloaded: the page fetches it at start only where the system has no math font of its own
// (math-font.js, systemMathFont).
function fetchFirstAnswer() {
  return {
    name: 'xform3d-fetch-first-answer',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html) {
        const first = JSON.parse(readFileSync(new URL('./src/schema.json', import.meta.url), 'utf8')).panels[0].id;
        const code = `{const p=location.hash.slice(1)||${JSON.stringify(first)};if(${JSON.stringify(ANSWERED)}.includes(p)){const x=self.xform3dFirst={panel:p,answer:fetch('${answerPath("'+p+'")}')};x.answer.catch(()=>{})}}`;
        const hash = createHash('sha256').update(code, 'utf8').digest('base64');
        const csp = /(<meta\s+http-equiv="Content-Security-Policy"\s+content="[^"]*script-src 'self')([^"]*"\s*\/?>)/;
        if (!csp.test(html)) throw new Error('fetchFirstAnswer: the CSP meta tag was not found');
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

// The single file's one core: the full build (web/pkg), inlined gzipped (base64 of gzip -9, a
// third of its raw size) and unzipped at start by the browser's DecompressionStream (core.js,
// instantiate); the glue's own URL of the wasm is left out. Elsewhere `virtual:single-core` is a
// stub the page never calls.
function singleCore(single) {
  const id = 'virtual:single-core';
  return {
    name: 'xform3d-single-core',
    resolveId: (source) => (source === id ? `\0${id}` : null),
    load(source) {
      if (source !== `\0${id}`) return null;
      if (!single) return 'export const wasm = null;';
      const gz = gzipSync(readFileSync(new URL('./pkg/xform3d_bg.wasm', import.meta.url)), { level: 9 }).toString('base64');
      return `const GZ = ${JSON.stringify(gz)};
export async function wasm() {
  const bytes = Uint8Array.from(atob(GZ), (c) => c.charCodeAt(0));
  return new Response(new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
}`;
    },
    transform(code, source) {
      if (!single || !source.split('\\').join('/').endsWith('/web/pkg/xform3d.js')) return null;
      const url = "new URL('xform3d_bg.wasm', import.meta.url)";
      if (!code.includes(url)) this.error('singleCore: the glue no longer names its wasm as expected');
      return code.replace(url, "(() => { throw new Error('the single file passes its wasm'); })()");
    },
  };
}

export default defineConfig(({ mode }) => ({
  base: './',
  plugins: [keyedCatalogue(), singleCore(mode === 'single'), ...(mode === 'single' ? [viteSingleFile()] : [fetchFirstAnswer()])],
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
