// What the user waits for (`make bench`; measurements, printed, not asserted; see the README):
//   - first load, in English and in Korean, of a transformation and a quaternion panel: every
//     file fetched until the first result is on screen, gzipped as served by a static host
//     (sizes from web/dist), and when that first result was painted (median of 7 fresh loads);
//   - keystroke → everything painted (formulas included) on the 7-matrix and rotate panels over
//     60 edits, and the one call into the core per edit (the page's `xform3d:compute` measure);
//   - the floor of that measurement: the same wait when an edit changes one text node of the
//     output and calls nothing (the next frame, ~16.7 ms away at 60 Hz, is in every figure);
//   - the floor of the first result: when a fresh context paints a one-line page, and this
//     page's shell with its scripts taken out; and the first call into the core, cold, where the
//     first result was the core's and not the build's answer (web/src/first-answer.js).
import { test, expect } from '@playwright/test';
import { gzipSync } from 'node:zlib';
import { readFileSync, existsSync } from 'node:fs';

const DIST = new URL('../../web/dist/', import.meta.url);
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
const quantile = (xs, q) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(q * xs.length))];

// In English and in Korean (the course's language: its catalogue is fetched before the first
// result), on the 7-matrix panel and, in English, on the convert panel (the first load is the
// half of the core the panel needs: web/src/first-load.js). Each load is a fresh browser context
// (empty cache), left alone until its first result: Playwright's own script, which it puts into
// the page when it first looks at it (~40 ms of the page's main thread here), would otherwise
// run in the middle of the load and delay the result it is timing (by 49–66 ms in the median of
// 12 loads).
const LOADS = 7;
async function firstLoad(browser, locale, panel) {
  const context = await browser.newContext({ locale });
  const page = await context.newPage();
  await page.goto(`./#${panel}`, { waitUntil: 'commit' });
  await page.waitForTimeout(1200);
  await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
  const seen = await page.evaluate(() => {
    const first = performance.getEntriesByName('xform3d:first-result')[0].startTime;
    const files = performance.getEntriesByType('resource')
      .filter((e) => e.responseEnd <= first && new URL(e.name).origin === location.origin)
      .map((e) => new URL(e.name).pathname);
    // The first call into the core: cold (V8 compiles each wasm function on its first call). None
    // before the first result where that was the build's answer (web/src/first-answer.js).
    const answered = performance.getEntriesByName('xform3d:first-answer').length > 0;
    const call = answered ? null : performance.getEntriesByName('xform3d:compute')[0];
    // Where the time went: the page's script ran (DOMContentLoaded), the core was instantiated,
    // the first result was computed and put on the page, then painted (main.js's marks).
    const mark = (name) => { const m = performance.getEntriesByName(`xform3d:${name}`)[0]; return m ? m.startTime : NaN; };
    const steps = {
      script: performance.getEntriesByType('navigation')[0].domContentLoadedEventStart,
      core: mark('core-ready'),
      computed: call ? call.startTime + call.duration : mark('first-answer'),
      shown: mark('shown'),
    };
    return { first, files, call: call ? call.duration : NaN, answered, steps };
  });
  await context.close();
  return seen;
}

for (const [language, locale, panel] of [['English', 'en-US', 'arbitrary_axis'], ['English', 'en-US', 'convert'], ['English', 'en-US', 'chain'], ['Korean', 'ko-KR', 'arbitrary_axis']]) {
  test(`first load in ${language} of #${panel}: bytes until the first result, and when it is painted (printed)`, async ({ browser }) => {
    const loads = [];
    for (let k = 0; k < LOADS; k++) loads.push(await firstLoad(browser, locale, panel));
    // Every file any of the loads fetched before its first result (the icon comes before it in
    // some loads, after it in others).
    const files = ['/index.html', ...new Set(loads.flatMap((l) => l.files))];
    let total = 0;
    let wasm = 0;
    const lines = [];
    for (const f of files) {
      const path = new URL(`.${f === '/' ? '/index.html' : f}`, DIST);
      if (!existsSync(path)) continue;
      const gz = gzipSync(readFileSync(path), { level: 9 }).length;
      total += gz;
      if (f.endsWith('.wasm')) wasm += gz;
      lines.push(`    ${f.padEnd(52)} ${kb(gz).padStart(9)} gzip`);
    }
    const firsts = loads.map((l) => l.first);
    const calls = loads.filter((l) => !l.answered).map((l) => l.call);
    const answered = loads.filter((l) => l.answered).length;
    const cold = calls.length ? `the first (cold) core call ${quantile(calls, 0.5).toFixed(1)} ms (median of ${calls.length})` : 'no core call before it';
    const at = (k) => quantile(loads.map((l) => l.steps[k]), 0.5).toFixed(0);
    console.log(`first load in ${language} of #${panel} until the first result (${files.length} files):\n${lines.join('\n')}\n    total ${kb(total)} gzip, of it wasm ${kb(wasm)}; over ${LOADS} fresh contexts: first result painted ${quantile(firsts, 0.5).toFixed(0)} ms after navigation (median; min ${Math.min(...firsts).toFixed(0)}, max ${Math.max(...firsts).toFixed(0)}); the build's answer in ${answered} of ${LOADS} loads; ${cold}\n    on the way (medians, ms after navigation): script run (DOMContentLoaded) ${at('script')}, core instantiated ${at('core')}, first result computed (or the build's answer read) ${at('computed')}, on the page ${at('shown')}, painted ${quantile(firsts, 0.5).toFixed(0)}`);
    expect(total).toBeGreaterThan(0);
    expect(wasm).toBeGreaterThan(0);
    // Every load fetched one wasm, the same: the half of the core the panel needs.
    for (const l of loads) expect(l.files.filter((f) => f.endsWith('.wasm'))).toEqual(loads[0].files.filter((f) => f.endsWith('.wasm')).slice(0, 1));
    expect(files.some((f) => /\/ko-[^/]*\.js$/.test(f))).toBe(locale === 'ko-KR');
    expect(firsts.every((ms) => Number.isFinite(ms) && ms > 0)).toBe(true);
  });
}

// The first result over a slow connection (1.6 Mbit/s down, 150 ms round trip: a mobile network
// seen often), with the build's answer (web/src/first-answer.js) and with that file refused, as
// a page without it would load: what the answer saves a user whose bytes are slow to come.
test('first result of #arbitrary_axis over a slow connection, with and without the build\'s answer (printed)', async ({ browser }) => {
  test.setTimeout(120_000);
  const SLOW = { offline: false, latency: 150, downloadThroughput: 1.6e6 / 8, uploadThroughput: 0.75e6 / 8 };
  const lines = [];
  for (const [name, refuse] of [['with the answer', false], ['without it', true]]) {
    const firsts = [];
    const cores = [];
    const received = [];
    for (let k = 0; k < 5; k++) {
      const context = await browser.newContext({ serviceWorkers: 'block' });
      const page = await context.newPage();
      if (refuse) await page.route('**/first/*.json', (route) => route.abort());
      const cdp = await context.newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', SLOW);
      await page.goto('./#arbitrary_axis', { waitUntil: 'commit' });
      // The first result and the core, whichever comes last (the core may come before the frame
      // that marks the first result, main.js).
      await page.waitForFunction(() => document.body.dataset.ready === 'true' && performance.getEntriesByName('xform3d:first-result').length > 0, null, { timeout: 30_000 });
      const [first, core, answered, files] = await page.evaluate(() => {
        const at = performance.getEntriesByName('xform3d:first-result')[0].startTime;
        return [
          at,
          performance.getEntriesByName('xform3d:core-ready')[0].startTime,
          performance.getEntriesByName('xform3d:first-answer').length,
          // (a refused request has a timing entry too, with status 0)
          performance.getEntriesByType('resource').filter((e) => e.responseEnd <= at && e.responseStatus !== 0 && new URL(e.name).origin === location.origin).map((e) => new URL(e.name).pathname),
        ];
      });
      expect(answered).toBe(refuse ? 0 : 1);
      firsts.push(first);
      cores.push(core);
      // The bytes that had come when the first result was painted (gzipped, from web/dist).
      received.push(['/index.html', ...files].reduce((n, f) => {
        const path = new URL(`.${f}`, DIST);
        return n + (existsSync(path) ? gzipSync(readFileSync(path), { level: 9 }).length : 0);
      }, 0));
      await context.close();
    }
    lines.push(`${name}: first result ${quantile(firsts, 0.5).toFixed(0)} ms (median of 5; min ${Math.min(...firsts).toFixed(0)}), ${kb(quantile(received, 0.5))} gzip fetched by then, core ready ${quantile(cores, 0.5).toFixed(0)} ms`);
  }
  console.log(`speed: first result of #arbitrary_axis over 1.6 Mbit/s with 150 ms round trips, fresh contexts: ${lines.join('; ')}`);
});

// The floor of the first result: when a fresh browser context paints a page at all, for a
// one-line page and for this page's own shell (its HTML and stylesheet, every script taken out),
// served from the same origin. The first result cannot come before the shell is painted.
test('floor of the first result: first paint of a one-line page and of the shell without scripts (printed)', async ({ browser, baseURL }) => {
  const html = readFileSync(new URL('index.html', DIST), 'utf8');
  const shell = html.replace(/<script\b[^>]*>[\s\S]*?<\/script>/g, '').replace(/<link rel="modulepreload"[^>]*>/g, '');
  expect(shell).not.toContain('<script');
  expect(shell).toContain('rel="stylesheet"');
  const pages = { 'one-line page': '<!doctype html><meta charset="utf-8"><title>floor</title><p>Hello</p>', 'shell without scripts': shell };
  const lines = [];
  for (const [name, body] of Object.entries(pages)) {
    const paints = [];
    for (let k = 0; k < 7; k++) {
      const context = await browser.newContext();
      const page = await context.newPage();
      await page.route('**/first-result-floor.html', (route) => route.fulfill({ body, contentType: 'text/html' }));
      // Left alone until it has painted, as the page's own loads above.
      await page.goto(new URL('first-result-floor.html', baseURL).href, { waitUntil: 'commit' });
      await page.waitForTimeout(800);
      await page.waitForFunction(() => performance.getEntriesByType('paint').length > 0);
      paints.push(await page.evaluate(() => performance.getEntriesByType('paint')[0].startTime));
      await context.close();
    }
    lines.push(`${name} median ${quantile(paints, 0.5).toFixed(0)} ms (min ${Math.min(...paints).toFixed(0)})`);
    expect(paints.every((ms) => Number.isFinite(ms) && ms > 0)).toBe(true);
  }
  console.log(`speed: floor of the first result, first paint after navigation in a fresh context, 7 loads each: ${lines.join('; ')}`);
});

for (const [panel, name, floor] of [['arbitrary_axis', '7-matrix', false], ['rotate', 'rotate', false], ['rotate', 'floor', true]]) {
  test(`keystroke → everything painted on the ${name} panel (printed)`, async ({ page }) => {
    await page.goto(`./#${panel}`);
    await page.locator('body[data-ready="true"]').waitFor();
    await page.locator('section.panel:not([hidden]) [data-testid="result-main"]').waitFor();
    // The panel's own lean build computes its edits (the second module comes only when something
    // needs it, core.js).
    const paint = [];
    const frames = [];
    const compute = [];
    for (let k = 0; k < 60; k++) {
      const r = await page.evaluate(([k, floor]) => new Promise((resolve) => {
        const input = document.querySelector('section.panel:not([hidden]) [data-field="angle"]');
        const out = document.querySelector('section.panel:not([hidden]) [data-testid="output"]');
        const before = performance.getEntriesByName('xform3d:compute').length;
        const t0 = performance.now();
        // Everything painted: the paint after the last change to the output, once two frames in
        // a row changed nothing (so work deferred to later frames is counted too).
        let changed = false;
        let painted = NaN;
        let quiet = 0;
        // Frames begun since the edit, and how many had begun when the last change was painted
        // (1: the edit was painted in the first frame after it).
        let begun = 0;
        let framesToPaint = NaN;
        const obs = new MutationObserver(() => { changed = true; });
        const frame = () => requestAnimationFrame(() => setTimeout(() => {
          begun += 1;
          if (changed) {
            changed = false;
            quiet = 0;
            painted = performance.now();
            framesToPaint = begun;
          } else if (!Number.isNaN(painted) && ++quiet >= 2) {
            obs.disconnect();
            const m = performance.getEntriesByName('xform3d:compute');
            resolve({ ms: painted - t0, frames: framesToPaint, compute: m.length > before ? m[m.length - 1].duration : NaN });
            return;
          }
          frame();
        }, 0));
        frame();
        obs.observe(out, { childList: true, subtree: true, characterData: true, attributes: true });
        if (floor) {
          // The least an edit can do: one text node of the output changes, nothing is called.
          out.querySelector('td').textContent = String(k);
          return;
        }
        input.value = String(11 + ((k * 37) % 300) + 0.5);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }), [k, floor]);
      paint.push(r.ms);
      frames.push(r.frames);
      compute.push(r.compute);
    }
    const f = (xs, q) => quantile(xs, q).toFixed(2);
    // The measurement starts just after a frame (each edit is made from the task after the last
    // one's frame), so an edit whose work fits in one frame is painted one frame later: at 60 Hz
    // ~16.7 ms, which no panel can beat. How many edits were painted in that first frame says
    // whether the work fitted.
    const first = `painted in the first frame after the edit in ${frames.filter((n) => n === 1).length} of ${frames.length}`;
    if (floor) {
      console.log(`speed: floor of the measurement (one text node of the output changed, no call), 60 edits: median ${f(paint, 0.5)} ms, p95 ${f(paint, 0.95)} ms; ${first}`);
      expect(paint.every((ms) => Number.isFinite(ms) && ms > 0)).toBe(true);
      expect(frames.every((n) => Number.isInteger(n) && n >= 1)).toBe(true);
      return;
    }
    console.log(`speed: ${name} panel, 60 edits: keystroke → painted median ${f(paint, 0.5)} ms, p95 ${f(paint, 0.95)} ms, ${first}; core call median ${f(compute, 0.5)} ms, p95 ${f(compute, 0.95)} ms`);
    expect(paint.every((ms) => Number.isFinite(ms) && ms > 0)).toBe(true);
    expect(frames.every((n) => Number.isInteger(n) && n >= 1)).toBe(true);
    expect(compute.every((ms) => Number.isFinite(ms))).toBe(true);
    // The last edit is what is shown, not a stale result.
    await expect(page.locator('section.panel:not([hidden]) [data-testid="output"]')).not.toHaveClass(/stale/);
    await expect(page.locator('section.panel:not([hidden]) [data-testid="steps"]')).toContainText('189');
  });
}
