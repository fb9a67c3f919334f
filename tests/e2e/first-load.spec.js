// The first load is one half of the core (web/src/first-load.js): the lean build of the first
// panel's half, preloaded by the HTML before any script runs, or the whole core for a panel only
// it computes. The other half and everything else come in the second module, fetched when the
// page is idle; if that fails, the panels that need it say so inline and the others work.
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { createHash } from 'node:crypto';
import * as transformHalf from '../../web/pkg-transform/xform3d.js';
import * as rotationHalf from '../../web/pkg-rotation/xform3d.js';
import * as whole from '../../web/pkg/xform3d.js';
import { PANELS, EXAMPLES, COMPOSITES } from '../../web/src/operations.js';

const ASSETS = new URL('../../web/dist/assets/', import.meta.url);
const WASM = readdirSync(ASSETS).filter((f) => f.endsWith('.wasm'));
// The second module is the whole core: it holds both halves, so it is the largest of the three.
const FULL = WASM.reduce((a, b) => (statSync(new URL(a, ASSETS)).size >= statSync(new URL(b, ASSETS)).size ? a : b));

// No service worker in these tests. The page registers one when it is idle (main.js, dist/sw.js),
// and it fetches the second module into its cache itself: page.route does not see a service
// worker's requests. So a test that makes the module fail to load could have the page's retry
// on the next panel served from that cache, depending only on how fast the worker installed
// (seen once, beside two CPU-heavy processes). Offline use is tested in layout.spec.js.
test.use({ serviceWorkers: 'block' });

/** Opens `#panel` and returns the wasm files requested until its first result, each with how
 * often it was requested, what fetched it and whether that was before the page's script was
 * requested (the HTML's inline script fetches and compiles it, vite.config.js). */
async function firstWasm(page, panel) {
  const asked = [];
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) asked.push(r.url().replace(/.*\//, '')); });
  await page.goto(`./#${panel}`);
  await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
  const before = await page.evaluate(() => {
    const first = performance.getEntriesByName('xform3d:first-result')[0].startTime;
    return performance.getEntriesByType('resource')
      .filter((e) => e.name.endsWith('.wasm') && e.startTime <= first)
      .map((e) => {
        const script = performance.getEntriesByType('resource').find((r) => /\/assets\/index-[^/]*\.js$/.test(r.name));
        return { file: e.name.replace(/.*\//, ''), by: e.initiatorType, beforeScript: e.startTime <= script.startTime };
      });
  });
  return { before, asked };
}

test('the first load fetches one wasm, the one the first panel needs, once, from the HTML\'s inline script', async ({ page, context }) => {
  expect(WASM).toHaveLength(3);
  const seen = {};
  for (const panel of ['arbitrary_axis', 'translate', 'convert', 'algebra', 'mean', 'interpolate']) {
    const p = await context.newPage();
    const { before, asked } = await firstWasm(p, panel);
    expect(before, panel).toHaveLength(1);
    // By the head's script, before the page's own script was requested; and only once, so the
    // page instantiated the module that script compiled (main.js, instantiate) and did not fetch
    // the wasm again.
    expect(before[0].by, `${panel}: fetched by the HTML's inline script`).toBe('fetch');
    expect(before[0].beforeScript, `${panel}: fetched before the page's script was requested`).toBe(true);
    expect(asked.filter((f) => f === before[0].file), `${panel}: requested once`).toHaveLength(1);
    seen[panel] = before[0].file;
    await p.close();
  }
  // A transformation panel and a quaternion panel each load their own half, not the whole core.
  expect(seen.arbitrary_axis).toBe(seen.translate);
  expect(seen.convert).toBe(seen.algebra);
  expect(seen.arbitrary_axis).not.toBe(seen.convert);
  expect(seen.arbitrary_axis).not.toBe(FULL);
  expect(seen.convert).not.toBe(FULL);
  // The panels only the second module computes load it first.
  expect(seen.mean).toBe(FULL);
  expect(seen.interpolate).toBe(FULL);
});

test('after a first load of one half, the other half\'s panels compute (from the second module)', async ({ page }) => {
  await page.goto('./#rotate');
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
  await page.goto('./#algebra');
  const panel = page.locator('section.panel:not([hidden])');
  await expect(panel.getByTestId('result-main')).toBeVisible();
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  await page.goto('./#convert');
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
});

test('when the second module cannot be loaded, the panels that need it say so inline; the first half works', async ({ page }) => {
  await page.route(`**/assets/${FULL}`, (route) => route.abort());
  await page.goto('./#convert');
  const panel = () => page.locator('section.panel:not([hidden])');
  await expect(panel().getByTestId('result-main')).toBeVisible();
  await page.goto('./#interpolate');
  await expect(panel()).toContainText('could not be loaded');
  await expect(panel().getByTestId('pending')).toHaveCount(0);
  await page.goto('./#algebra');
  await expect(panel().getByTestId('result-main')).toBeVisible();
});

test('a first visit to a panel of the second module, when it cannot be loaded, still starts the page', async ({ page }) => {
  await page.route(`**/assets/${FULL}`, (route) => route.abort());
  await page.goto('./#mean');
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = () => page.locator('section.panel:not([hidden])');
  await expect(panel()).toContainText('could not be loaded');
  await expect(page.locator('#status')).toHaveCount(0);
  // The mean panel is a quaternion panel: the page started with that half, which works.
  await page.goto('./#convert');
  await expect(panel().getByTestId('result-main')).toBeVisible();
});

test('a server that sends the wasm under another type still starts the page: the glue fetches it itself', async ({ page }) => {
  // compileStreaming refuses a response that is not application/wasm, so the module the HTML
  // began to compile is not there; main.js (instantiate) falls back to the glue's own fetch, which
  // reads the bytes whatever their type.
  const asked = [];
  await page.route('**/assets/*.wasm', async (route) => {
    asked.push(route.request().url().replace(/.*\//, ''));
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-type': 'application/octet-stream' } });
  });
  await page.goto('./#arbitrary_axis');
  const panel = page.locator('section.panel:not([hidden])');
  // The first result needs no core (the build's answer, first-answer.js): the core is there
  // when the page says it is ready.
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(panel.getByTestId('result-main')).toBeVisible();
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  await expect(panel.getByTestId('steps')).toContainText('13');
  expect(await page.evaluate(async () => self.xform3dFirst.module.then(() => 'compiled', () => 'refused'))).toBe('refused');
  // The first load's wasm twice: the HTML's fetch, then the glue's.
  expect(asked.filter((f) => f === asked[0])).toHaveLength(2);
  // The second module may still be on its way (fetched when idle).
  await page.unrouteAll({ behavior: 'ignoreErrors' });
});

test('the built page\'s CSP allows its one inline script by hash, and no other inline script', async ({ page }) => {
  const html = readFileSync(new URL('../index.html', ASSETS), 'utf8');
  const csp = /http-equiv="Content-Security-Policy"\s+content="([^"]*)"/.exec(html)[1];
  const inline = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]);
  expect(inline).toHaveLength(1);
  const hash = createHash('sha256').update(inline[0], 'utf8').digest('base64');
  const scriptSrc = csp.split(';').map((d) => d.trim()).find((d) => d.startsWith('script-src'));
  expect(scriptSrc).toBe(`script-src 'self' 'sha256-${hash}' 'wasm-unsafe-eval'`);
  expect(csp).not.toContain('unsafe-inline');
  // And the browser runs it: the glue's preload is in the head, and the wasm was compiled from
  // there, the build the address asks for.
  await page.goto('./#convert');
  await expect(page.locator('head link[rel="modulepreload"]')).toHaveCount(1);
  expect(await page.evaluate(async () => [self.xform3dFirst.build, (await self.xform3dFirst.module) instanceof WebAssembly.Module])).toEqual(['rotation', true]);
});

test('the lean builds and the second module give the same answer to every lecture example', () => {
  // The page computes with the lean build until the second module is here, then with the second
  // module (main.js, coreFor): the same Rust at another opt-level, so every answer (numbers,
  // exact forms, steps, MathML) must be the same, byte for byte. Run in Node.
  for (const [m, dir] of [[transformHalf, 'pkg-transform'], [rotationHalf, 'pkg-rotation'], [whole, 'pkg']]) {
    m.initSync({ module: readFileSync(new URL(`../../web/${dir}/xform3d_bg.wasm`, import.meta.url)) });
  }
  // A composite's editor state as its request: a chain's items, or the one item inverted.
  const item = (it) => ({ op: it.op, ...(it.op === 'chain' ? { items: it.values.items.map(item) } : it.values) });
  const operation = (op, editor) => {
    const f = COMPOSITES[op] && COMPOSITES[op].fields[0];
    if (!f) return { op, ...editor };
    return { op, [f.id]: f.kind === 'items' ? editor.items.map(item) : item(editor) };
  };
  const answer = (fn, req) => {
    try {
      return JSON.stringify(fn(req));
    } catch (err) {
      return `error ${JSON.stringify(err)}`;
    }
  };
  let compared = 0;
  for (const p of PANELS.filter((p) => !p.extra && p.half !== 'interpolation')) {
    for (const [name, state] of EXAMPLES[p.id] || []) {
      for (const exact of [true, false]) {
        const options = { angle_unit: 'deg', exact, precision: 6, quat_order: 'xyzw' };
        const lean = p.half === 'transform'
          ? answer(transformHalf.compute, { operation: operation(p.op, state.editor), options, points: state.points || [] })
          : answer(rotationHalf.computeRotation, { operation: operation(p.op, state.editor), options });
        const full = p.half === 'transform'
          ? answer(whole.compute, { operation: operation(p.op, state.editor), options, points: state.points || [] })
          : answer(whole.computeRotation, { operation: operation(p.op, state.editor), options });
        expect(lean.startsWith('error'), `${p.id}: ${name}: ${lean.slice(0, 200)}`).toBe(false);
        expect(lean, `${p.id}: ${name} (exact ${exact})`).toBe(full);
        compared++;
      }
    }
  }
  expect(compared).toBeGreaterThan(60);
});
