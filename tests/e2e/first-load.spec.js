// The first load is the core of the first panel's menu group only (web/src/first-load.js): its
// lean build, fetched by the HTML before any script runs where the build did not compute the
// panel's first result, else once that result is shown. What a lean build leaves out it answers
// with "Loading the rest of the calculator…", and the page computes that in the second module,
// fetched only then (or when the page keeps itself for offline use, offline.js); if that fails,
// each panel loads its own group's lean build.
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { createHash } from 'node:crypto';
import * as whole from '../../web/pkg/xform3d.js';
import { PANELS, EXAMPLES, COMPOSITES } from '../../web/src/operations.js';
import { ANSWERED } from '../../web/src/first-answer.js';
import { firstLoad, leanBuilds } from '../../web/src/first-load.js';
import { holdBack } from './pages/network.js';

const ASSETS = new URL('../../web/dist/assets/', import.meta.url);
const WASM = readdirSync(ASSETS).filter((f) => f.endsWith('.wasm'));
// The second module is the whole core: it holds every lean build's code, so it is the largest.
const FULL = WASM.reduce((a, b) => (statSync(new URL(a, ASSETS)).size >= statSync(new URL(b, ASSETS)).size ? a : b));

// No service worker in these tests. The page registers one when it is idle (main.js, dist/sw.js),
// and it fetches the second module into its cache itself: page.route does not see a service
// worker's requests. So a test that makes the module fail to load could have the page's retry
// on the next panel served from that cache, depending only on how fast the worker installed
// (seen once, beside two CPU-heavy processes). Offline use is tested in layout.spec.js.
test.use({ serviceWorkers: 'block' });

/** Opens `#panel` and returns the wasm files requested until its first result, and every wasm
 * requested until the core is there. */
async function firstWasm(page, panel) {
  const asked = [];
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) asked.push(r.url().replace(/.*\//, '')); });
  await page.goto(`./#${panel}`);
  await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
  const before = await page.evaluate(() => {
    const first = performance.getEntriesByName('xform3d:first-result')[0].startTime;
    return performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.wasm') && e.startTime <= first).map((e) => e.name);
  });
  await page.locator('body[data-ready="true"]').waitFor();
  return { before, asked };
}

test('the first result is the build\'s answer, with no wasm before it; then the first load fetches one wasm, its menu group\'s lean build, once', async ({ context }) => {
  expect(WASM).toHaveLength(leanBuilds(PANELS).length + 1);
  expect(ANSWERED).toEqual(PANELS.map((p) => p.id));
  const seen = {};
  for (const panel of ['arbitrary_axis', 'translate', 'chain', 'inverse', 'convert', 'algebra', 'mean', 'look_at', 'interpolate']) {
    const p = await context.newPage();
    const { before, asked } = await firstWasm(p, panel);
    expect(before, panel).toHaveLength(0);
    expect(await p.evaluate(() => performance.getEntriesByName('xform3d:first-answer').length), panel).toBe(1);
    expect(asked, `${panel}: one wasm, once`).toHaveLength(1);
    seen[panel] = asked[0];
    await p.close();
  }
  // Each group loads its own lean build, not the whole core, and each is smaller than it.
  const own = ['arbitrary_axis', 'translate', 'chain', 'convert', 'look_at', 'interpolate'].map((p) => seen[p]);
  expect(new Set(own).size).toBe(own.length);
  expect(own).not.toContain(FULL);
  const size = (f) => statSync(new URL(f, ASSETS)).size;
  for (const f of own) expect(size(f)).toBeLessThan(size(FULL) / 2);
  // The panels of one group share its build.
  expect(seen.inverse).toBe(seen.chain);
  expect(seen.algebra).toBe(seen.convert);
  expect(seen.mean).toBe(seen.convert);
});

test('a visit that only looks fetches no second module: it comes with the first edit that needs it', async ({ page }) => {
  const asked = [];
  page.on('request', (r) => asked.push(r.url().replace(/.*\//, '')));
  await page.goto('./#arbitrary_axis');
  await page.locator('body[data-ready="true"]').waitFor();
  // Idle for a while (the page would have fetched it when idle before).
  await page.waitForTimeout(3000);
  expect(asked).not.toContain(FULL);
  expect(await page.evaluate(() => document.body.dataset.extra)).toBeUndefined();
  // Another group's panel needs it.
  await page.goto('./#algebra');
  const panel = page.locator('section.panel:not([hidden])');
  await expect(panel.getByTestId('result-main')).toBeVisible();
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  expect(asked).toContain(FULL);
});

test('after a first load of one panel\'s build, the other panels compute (from the second module)', async ({ page }) => {
  await page.goto('./#rotate');
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
  await page.goto('./#translate');
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
  await expect(page.locator('section.panel:not([hidden]) [data-testid="output"]')).not.toHaveClass(/stale/);
  await page.goto('./#algebra');
  const panel = page.locator('section.panel:not([hidden])');
  await expect(panel.getByTestId('result-main')).toBeVisible();
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  await page.goto('./#convert');
  await expect(page.locator('section.panel:not([hidden]) [data-testid="result-main"]')).toBeVisible();
});

test('when the second module cannot be loaded, each panel loads its own group\'s lean build', async ({ page }) => {
  await page.route(`**/assets/${FULL}`, (route) => route.abort());
  await page.goto('./#convert');
  const panel = () => page.locator('section.panel:not([hidden])');
  await expect(panel().getByTestId('result-main')).toBeVisible();
  for (const id of ['interpolate', 'algebra', 'translate']) {
    await page.goto(`./#${id}`);
    await expect(panel().getByTestId('result-main'), id).toBeVisible();
    await expect(panel().getByTestId('output'), id).not.toHaveClass(/stale/);
  }
  // What no lean build holds (a conversion from an axis and angle) says so inline.
  await page.goto('./#convert');
  await panel().locator('[data-field="from"]').selectOption('axis_angle');
  await expect(panel()).toContainText('could not be loaded');
});

test('a paste before the second module is here fetches its reader, says so, and is read when it comes', async ({ page }) => {
  // The paste reader is in the second module only (crate/src/bindings.rs): held back here until
  // the paste has been made.
  const release = await holdBack(page, `**/assets/${FULL}`);
  await page.goto('./#translate');
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = page.locator('section.panel:not([hidden])');
  const note = panel.locator('.points .hint[role="status"]');
  await panel.getByTestId('points-paste').fill('[[0, 0, 0], [1, 1, 1]]');
  await expect(note).toHaveText('Reading the paste…');
  expect(await page.evaluate(() => document.body.dataset.extra)).toBeUndefined();
  release();
  await expect(note).toContainText('Read 2 point(s)');
  await expect(panel.locator('[data-field="points.1.x"]')).toHaveValue('1');
});

test('the quaternions\' lean build computes a request with pasted text itself; the page reads the paste into the fields with the second module', async ({ page }) => {
  // The convert panel's request carries its paste box's text until the page has read it into q
  // (editor.js); the quaternion group's build holds the paste reader (crate/Cargo.toml, paste:
  // the mean and the alignment read pastes), the page's paste export is in the second module,
  // held back here until the paste has been made.
  const release = await holdBack(page, `**/assets/${FULL}`);
  await page.goto('./#convert');
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = page.locator('section.panel:not([hidden])');
  await panel.locator('[data-field="q_paste"]').fill('[0, 0, 0.38268343, 0.92387953]');
  await expect(panel.getByTestId('paste-note')).toHaveText('Reading the paste…');
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  await expect(panel.getByTestId('result-main')).toContainText('0.382683');
  release();
  await expect(panel.locator('[data-field="q.z"]')).toHaveValue('0.38268343');
  await expect(panel.getByTestId('result-main')).toContainText('0.382683');
});

test('what a lean build leaves out waits for the second module, keeping the last result, and is computed when it comes', async ({ context }) => {
  // The convert panel's first load reads a quaternion only, the chain's holds the items it
  // opens with (translate, rotate, scale): another input, or another item, is computed by the
  // second module (crate/src/messages/errors.rs, NOT_HERE), held back here until the edit is made.
  const edits = [
    // An axis (1, 1, 0) and 90°: q = (1/2, 1/2, 0, √2/2) (exact values are on).
    ['convert', (panel) => panel.locator('[data-field="from"]').selectOption('axis_angle'), '1/21/20√2/2'],
    // A shear as the first item: its matrix H in the steps.
    ['chain', (panel) => panel.locator('[data-op-select="items.0"]').selectOption('shear'), 'H'],
  ];
  for (const [id, edit, shown] of edits) {
    const page = await context.newPage();
    const release = await holdBack(page, `**/assets/${FULL}`);
    await page.goto(`./#${id}`);
    await page.locator('body[data-ready="true"]').waitFor();
    const panel = page.locator('section.panel:not([hidden])');
    await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
    const before = await panel.getByTestId('result-main').textContent();
    await edit(panel);
    await expect(panel.getByTestId('output'), id).toHaveClass(/stale/);
    await expect(panel.getByTestId('pending')).toHaveText('Loading the rest of the calculator…');
    // The result still shown is the last one, and no error is.
    expect(await panel.getByTestId('result-main').textContent()).toBe(before);
    await expect(panel.locator('[role="alert"]:not(:empty)')).toHaveCount(0);
    expect(await page.evaluate(() => document.body.dataset.extra)).toBeUndefined();
    release();
    await expect(panel.getByTestId('output'), id).not.toHaveClass(/stale/);
    await expect(panel.getByTestId('pending')).toHaveCount(0);
    await expect(panel.getByTestId(id === 'chain' ? 'steps' : 'result-main')).toContainText(shown);
    await page.close();
  }
});

test('a paste when the second module cannot be loaded says so next to the paste', async ({ page }) => {
  await page.route(`**/assets/${FULL}`, (route) => route.abort());
  await page.goto('./#translate');
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = page.locator('section.panel:not([hidden])');
  await panel.getByTestId('points-paste').fill('[[0, 0, 0], [1, 1, 1]]');
  await expect(panel.locator('.points .hint[role="status"]')).toContainText('could not be loaded');
  // The panel still computes, with its lean build.
  await panel.locator('[data-field="d.x"]').fill('5');
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
});

test('a first visit when the second module cannot be loaded starts the page and computes with the lean build', async ({ page }) => {
  await page.route(`**/assets/${FULL}`, (route) => route.abort());
  await page.goto('./#mean');
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = () => page.locator('section.panel:not([hidden])');
  await expect(panel().getByTestId('result-main')).toBeVisible();
  await expect(page.locator('#status')).toHaveCount(0);
  await page.goto('./#convert');
  await expect(panel().getByTestId('result-main')).toBeVisible();
});

test('a server that sends the wasm under another type still starts the page: the glue reads the bytes whatever their type', async ({ page }) => {
  const asked = [];
  await page.route('**/assets/*.wasm', async (route) => {
    asked.push(route.request().url().replace(/.*\//, ''));
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-type': 'application/octet-stream' } });
  });
  await page.goto('./#arbitrary_axis');
  const panel = page.locator('section.panel:not([hidden])');
  await page.locator('body[data-ready="true"]').waitFor();
  await panel.locator('[data-field="angle"]').fill('45');
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  await expect(panel.getByTestId('steps')).toContainText('45');
  expect(asked).toHaveLength(1);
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
  // And the browser runs it: it fetched the first answer of the panel the address asks for.
  await page.goto('./#convert');
  await page.locator('body[data-ready="true"]').waitFor();
  expect(await page.evaluate(async () => [self.xform3dFirst.panel, (await self.xform3dFirst.answer).ok])).toEqual(['convert', true]);
});

test('the lean builds and the second module give the same answer to every lecture example a lean build holds', async () => {
  // The page computes with the lean build until the second module is here, then with the second
  // module (core.js, coreFor): the same Rust at another opt-level, so every answer (numbers,
  // exact forms, steps, MathML) must be the same, byte for byte. What a lean build leaves out (a
  // conversion from another input than q, a chain's other items) it answers with "Loading the
  // rest of the calculator…", never with another answer; the example a composite opens with it
  // computes. Run in Node.
  whole.initSync({ module: readFileSync(new URL('../../web/pkg/xform3d_bg.wasm', import.meta.url)) });
  const builds = {};
  for (const build of leanBuilds(PANELS)) {
    const dir = new URL(`../../web/pkg-lean/${build}/`, import.meta.url);
    builds[build] = await import(new URL('xform3d.js', dir).href);
    builds[build].initSync({ module: readFileSync(new URL('xform3d_bg.wasm', dir)) });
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
  const left = [];
  for (const p of PANELS.filter((p) => p.half !== 'interpolation')) {
    for (const [k, [name, state]] of (EXAMPLES[p.id] || []).entries()) {
      for (const exact of [true, false]) {
        const options = { angle_unit: 'deg', exact, precision: 6, quat_order: 'xyzw' };
        const lean = p.half === 'transform'
          ? answer(builds[firstLoad(p)].compute, { operation: operation(p.op, state.editor), options, points: state.points || [] })
          : answer(builds[firstLoad(p)].computeRotation, { operation: operation(p.op, state.editor), options });
        const full = p.half === 'transform'
          ? answer(whole.compute, { operation: operation(p.op, state.editor), options, points: state.points || [] })
          : answer(whole.computeRotation, { operation: operation(p.op, state.editor), options });
        expect(full.startsWith('error'), `${p.id}: ${name}: ${full.slice(0, 200)}`).toBe(false);
        // What the lean build does not hold it answers with the code not_here.
        if (lean.startsWith('error') && JSON.parse(lean.slice(6)).code === 'not_here') {
          expect(COMPOSITES[p.op] && k === 0, `${p.id}: the example it opens with is its first load's`).toBeFalsy();
          if (exact) left.push(`${p.id}: ${name}`);
          continue;
        }
        expect(lean, `${p.id}: ${name} (exact ${exact})`).toBe(full);
        compared++;
      }
    }
  }
  console.log(`lean = full for ${compared / 2} lecture examples (×2 settings); left to the second module: ${left.join('; ')}`);
  expect(compared).toBeGreaterThan(50);
  // Left out: the conversions from another input than q, and the inverse of a scale (the
  // inverse's first load holds the pivot it opens with); the chain's second example is of
  // translations and a rotation, which its first load holds.
  expect(left.filter((l) => !l.startsWith('convert: ')), left.join('; ')).toEqual(['inverse: A scale about a point: the general inverse']);
  expect(left.length).toBe(EXAMPLES.convert.filter(([, s]) => s.editor.from !== 'quaternion').length + 1);
});
