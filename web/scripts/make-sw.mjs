// After `vite build`: writes dist/sw.js, the service worker that keeps the page usable offline
// once it has been opened (issue "Layout", item 5). It caches every file of the build — the page,
// the second module, the math font, the 3D chunk — under a name made from their hashed names, so
// a new build replaces the old cache; requests are answered from the cache first.
import { createHash } from 'node:crypto';
import { readdirSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const dist = fileURLToPath(new URL('../dist/', import.meta.url));
const files = [];
(function walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else files.push(relative(dist, path).split('\\').join('/'));
  }
})(dist);
// Not the first answers (dist/first/, first-answer.js): only a first visit needs one, and offline
// the page computes its first result with the cached core. Not the lean builds' wasm either (every
// wasm but the largest, the second module, which holds them all): a visit the worker serves
// starts with the second module (vite.config.js), so caching the lean ones would only fetch
// their ~1 MB gzipped in the background for nothing.
const wasm = files.filter((f) => f.endsWith('.wasm'));
const full = wasm.reduce((a, b) => (statSync(join(dist, a)).size >= statSync(join(dist, b)).size ? a : b));
const cached = files.filter((f) => (f !== 'sw.js' && !f.endsWith('.html') && !f.startsWith('first/') && !(f.endsWith('.wasm') && f !== full)) || f === 'index.html').sort();
const version = createHash('sha256').update(cached.join('\n')).digest('hex').slice(0, 12);
const urls = ['./', ...cached.map((f) => `./${f}`)];
writeFileSync(join(dist, 'sw.js'), `// Made by web/scripts/make-sw.mjs from the build's files: do not edit.
const CACHE = 'xform3d-${version}';
const FILES = ${JSON.stringify(urls, null, 2)};

self.addEventListener('install', (e) => {
  e.waitUntil(caches.open(CACHE).then((c) => c.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (e) => {
  e.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('xform3d-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

// The page's own files from the cache (a permalink's #hash is not part of the request; a module
// script's Origin header does not matter: the server answers Vary: Origin); anything
// else, and anything not cached, from the network.
self.addEventListener('fetch', (e) => {
  const url = new URL(e.request.url);
  if (e.request.method !== 'GET' || url.origin !== self.location.origin) return;
  e.respondWith(
    caches.match(e.request, { ignoreSearch: true, ignoreVary: true }).then((hit) => hit || fetch(e.request)),
  );
});
`);
console.log(`size: service worker dist/sw.js caches ${urls.length} files (cache xform3d-${version})`);
