// After `vite build`: writes dist/sw.js, the service worker that keeps the page usable offline
// (web/src/offline.js says when it fetches what): its cache is named from the kept files' hashed
// names, so a new build replaces the old cache; requests are answered from the cache first.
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
// What offline use needs: every file of the build but the single file and the lean builds'
// wasm (dist/assets/ holds one per menu group): a visit the worker serves starts with the second
// module, the largest wasm, which computes every panel (core.js, loadFirst), and with the first
// answers (dist/first/, a few KB each).
const wasm = files.filter((f) => f.endsWith('.wasm'));
const full = wasm.reduce((a, b) => (statSync(join(dist, a)).size >= statSync(join(dist, b)).size ? a : b));
const kept = files.filter((f) => f !== 'sw.js' && f !== 'xform3d-calculator.html' && !(f.endsWith('.wasm') && f !== full)).sort();
const version = createHash('sha256').update(kept.join('\n')).digest('hex').slice(0, 12);
const urls = ['./', ...kept.map((f) => `./${f}`)];
writeFileSync(join(dist, 'sw.js'), `// Made by web/scripts/make-sw.mjs from the build's files: do not edit.
const CACHE = 'xform3d-${version}';
// Everything offline use needs, kept as the worker installs (the page registers it when it is
// to keep itself: web/src/offline.js).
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

// The page's own files from the cache, else from the network, kept as they come (a permalink's
// #hash is not part of the request; a module script's Origin header does not matter: the server
// answers Vary: Origin); anything else straight from the network.
self.addEventListener('fetch', (e) => {
  const url = new URL(e.request.url);
  if (e.request.method !== 'GET' || url.origin !== self.location.origin) return;
  e.respondWith(
    caches.match(e.request, { ignoreSearch: true, ignoreVary: true }).then((hit) => hit || fetch(e.request).then((r) => {
      if (r.ok && r.type === 'basic') {
        const copy = r.clone();
        caches.open(CACHE).then((c) => c.put(e.request, copy)).catch(() => {});
      }
      return r;
    })),
  );
});
`);
console.log(`size: service worker dist/sw.js keeps ${urls.length} files (cache xform3d-${version})`);
