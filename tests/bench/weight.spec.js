// What a visit fetches (`make bench`; measurements, printed, not asserted; see the README): on
// every panel, a fresh browser with its own empty cache, touching nothing after navigation, the
// bytes fetched before the first result and within 10 s, with the system's math fonts and with
// them hidden (fontconfig rejects every math font: the page then fetches its own, math-font.js).
// Each file counts once, gzipped as a static host serves it (sizes from web/dist); the service
// worker's own requests count too (the browser context sees them).
import { test, expect, chromium } from '@playwright/test';
import { gzipSync } from 'node:zlib';
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PANELS } from '../../web/src/operations.js';
import base from '../playwright.config.js';

const DIST = new URL('../../web/dist/', import.meta.url);
const NO_MATH_FONTS = fileURLToPath(new URL('../e2e/fixtures/no-math-fonts.conf', import.meta.url));
const WINDOW_MS = 10_000;
const kb = (n) => (n / 1024).toFixed(1);
const gz = new Map();
function gzipped(path) {
  if (!gz.has(path)) {
    const file = new URL(`.${path === '/' ? '/index.html' : path}`, DIST);
    gz.set(path, existsSync(file) ? gzipSync(readFileSync(file), { level: 9 }).length : 0);
  }
  return gz.get(path);
}

async function visit(browser, panel) {
  const context = await browser.newContext({ baseURL: base.use.baseURL });
  const page = await context.newPage();
  const start = Date.now();
  const asked = [];
  context.on('request', (r) => {
    const url = new URL(r.url());
    if (url.origin === new URL(base.use.baseURL).origin) asked.push({ path: url.pathname, at: Date.now() - start });
  });
  await page.goto(`./#${panel}`, { waitUntil: 'commit' });
  await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0, null, { timeout: WINDOW_MS });
  const firstAt = await page.evaluate(() => performance.timeOrigin + performance.getEntriesByName('xform3d:first-result')[0].startTime);
  const beforeFirst = await page.evaluate((first) => performance.getEntriesByType('resource')
    .filter((e) => performance.timeOrigin + e.responseEnd <= first && new URL(e.name).origin === location.origin)
    .map((e) => new URL(e.name).pathname), firstAt);
  await page.waitForTimeout(Math.max(0, WINDOW_MS - (Date.now() - start)));
  const sum = (paths) => [...new Set(['/index.html', ...paths])].reduce((s, p) => s + gzipped(p === '/' ? '/index.html' : p), 0);
  const result = { first: sum(beforeFirst), window: sum(asked.filter((a) => a.at <= WINDOW_MS).map((a) => a.path)), font: asked.some((a) => a.path.endsWith('.woff2')) };
  await context.close();
  return result;
}

test('bytes before the first result and within 10 s, every panel, with and without a system math font (printed)', async () => {
  test.setTimeout(PANELS.length * 2 * (WINDOW_MS + 15_000));
  const lines = [];
  let worst = { first: 0, window: 0 };
  for (const [name, env] of [['system math font', {}], ['no math font', { FONTCONFIG_FILE: NO_MATH_FONTS }]]) {
    const browser = await chromium.launch({ ...base.use.launchOptions, env: { ...process.env, ...env } });
    for (const p of PANELS) {
      const r = await visit(browser, p.id);
      worst = { first: Math.max(worst.first, r.first), window: Math.max(worst.window, r.window) };
      lines.push(`    ${name.padEnd(17)} #${p.id.padEnd(15)} before the first result ${kb(r.first).padStart(6)} KB · within 10 s ${kb(r.window).padStart(6)} KB${r.font ? ' (the page\'s math font fetched)' : ''}`);
    }
    await browser.close();
  }
  console.log(`what a visit fetches, gzip (KB of 1024 bytes), touching nothing:\n${lines.join('\n')}\n    largest: before the first result ${kb(worst.first)} KB, within 10 s ${kb(worst.window)} KB`);
  expect(worst.first).toBeGreaterThan(0);
});
