// Prints the size of the built page's wasm and JavaScript, raw and gzipped (level 9).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

const dir = new URL('../dist/assets/', import.meta.url).pathname;
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
let total = 0;
let totalGz = 0;
for (const name of readdirSync(dir).sort()) {
  const path = join(dir, name);
  const raw = statSync(path).size;
  const gz = gzipSync(readFileSync(path), { level: 9 }).length;
  total += raw;
  totalGz += gz;
  const kind = name.endsWith('.wasm') ? 'wasm' : name.split('.').pop();
  console.log(`size: ${kind.padEnd(4)} ${name}: ${kb(raw)} raw, ${kb(gz)} gzipped`);
}
console.log(`size: all assets: ${kb(total)} raw, ${kb(totalGz)} gzipped`);
