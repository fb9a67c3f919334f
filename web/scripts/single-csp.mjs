// After `vite build --mode single`: pins the single file's CSP to the sha256 of its inlined
// script and style (no 'unsafe-inline'), allows the wasm and the math font as data: URLs, and
// nothing else.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const path = new URL('../dist-single/index.html', import.meta.url);
let html = readFileSync(path, 'utf8');
const sha = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
const scripts = [...html.matchAll(/<script\b[^>]*>([\s\S]*?)<\/script>/g)].map((m) => sha(m[1]));
const styles = [...html.matchAll(/<style\b[^>]*>([\s\S]*?)<\/style>/g)].map((m) => sha(m[1]));
if (!scripts.length) throw new Error('no inlined script found');
const csp = [
  "default-src 'none'",
  `script-src ${scripts.join(' ')} 'wasm-unsafe-eval'`,
  `style-src ${styles.length ? styles.join(' ') : "'none'"}`,
  'img-src data:',
  // The math font (web/src/fonts), inlined as a data: URL like the wasm.
  'font-src data:',
  'connect-src data:',
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
// The single file is the download itself: no manifest, no link to itself.
html = html.replace(/<link rel="manifest"[^>]*>\s*/, '').replace(/<link rel="icon"[^>]*>/, '<link rel="icon" href="data:," />').replace(/<p id="offline">[\s\S]*?<\/p>/, '');
const before = html.length;
html = html.replace(/<meta\s+http-equiv="Content-Security-Policy"\s+content="[^"]*"\s*\/?>/, `<meta http-equiv="Content-Security-Policy" content="${csp}" />`);
if (html.length === before && !html.includes(csp)) throw new Error('the CSP meta tag was not found');
writeFileSync(path, html);
console.log(`size: single file dist-single/index.html: ${(html.length / 1024).toFixed(1)} KB raw, ${(gzipSync(html, { level: 9 }).length / 1024).toFixed(1)} KB gzipped (${scripts.length} script, ${styles.length} style hashed)`);
