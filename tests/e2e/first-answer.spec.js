// The first result without waiting for the core (web/src/first-answer.js): the build computes each
// panel's starting request with the lean core the page loads first (web/scripts/first-answers.mjs),
// and the page shows that answer once, for exactly that request. These tests check that the
// answer is used where it should be, that what it draws is what the core draws, and that any
// other request, or an edit made before the core is there, is the core's.
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { PANELS } from '../../web/src/operations.js';
import { ANSWERED, startingRequest } from '../../web/src/first-answer.js';
import { firstLoad } from '../../web/src/first-load.js';
import { holdBack } from './pages/network.js';

const FIRST = new URL('../../web/dist/first/', import.meta.url);
// No service worker: the page registers one when idle; these tests count what the page fetches.
test.use({ serviceWorkers: 'block' });

const shown = (page) => page.locator('section.panel:not([hidden])');

const usedAnswer = (page) => page.evaluate(() => performance.getEntriesByName('xform3d:first-answer').length);

/** Opens `#panel` in a fresh page, left alone until the core is there; returns what the panel drew. */
async function drawn(page, panel) {
  await page.goto(`./#${panel}`);
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('result-main')).toBeVisible();
  return shown(page).getByTestId('output').evaluate((o) => o.innerHTML);
}

test('the build answers every panel, in the lean core it loads first, for the request the page makes', async () => {
  // Each file is the core's answer to the page's starting request: computed here again by the
  // same lean build, it is the same object.
  expect(ANSWERED).toEqual(expect.arrayContaining(['translate', 'rotate', 'arbitrary_axis', 'convert', 'algebra', 'mean', 'align']));
  for (const spec of PANELS) {
    // Every panel: the chain, the inverse and the decomposition start from their first example,
    // the interpolation from its keyframes.
    const request = startingRequest(spec);
    const file = JSON.parse(readFileSync(new URL(`${spec.id}.json`, FIRST), 'utf8'));
    expect(file.request).toBe(JSON.stringify(request));
    const dir = new URL(`../../web/pkg-lean/${firstLoad(spec)}/`, import.meta.url);
    const lean = await import(new URL('xform3d.js', dir).href);
    lean.initSync({ module: readFileSync(new URL('xform3d_bg.wasm', dir)) });
    const answer = { rotation: lean.computeRotation, interpolation: lean.interpolate, transform: lean.compute }[spec.half](request);
    expect(file.answer).toEqual(answer);
    expect((spec.half === 'interpolation' ? file.answer.derivation : file.answer).results.length).toBeGreaterThan(0);
  }
});

for (const panel of ['arbitrary_axis', 'rotate', 'convert', 'chain', 'inverse', 'interpolate']) {
  test(`#${panel}: the first result is the build's answer, drawn exactly as the core's own`, async ({ browser }) => {
    const withAnswer = await browser.newPage();
    const fetched = [];
    withAnswer.on('request', (r) => fetched.push(new URL(r.url()).pathname));
    const html = await drawn(withAnswer, panel);
    expect(await usedAnswer(withAnswer)).toBe(1);
    expect(fetched).toContain(`/first/${panel}.json`);
    // The same panel where the file cannot be fetched: the core computes it.
    const without = await browser.newPage();
    await without.route('**/first/*.json', (route) => route.abort());
    const core = await drawn(without, panel);
    expect(await usedAnswer(without)).toBe(0);
    expect(html).toBe(core);
    // An edit after the first result is the core's.
    const angle = shown(withAnswer).locator('[data-field="angle"]');
    if (await angle.count()) {
      await angle.fill('45');
      await expect(shown(withAnswer).getByTestId('steps')).toContainText('45');
    }
    await withAnswer.close();
    await without.close();
  });
}

test('saved inputs or other conventions make another request: the first result is then the core\'s', async ({ page }) => {
  // Decimals only, three instead of six, saved by an earlier visit.
  await page.addInitScript(() => {
    localStorage.setItem('xform3d.state', JSON.stringify({ options: { precision: 3, exact: false } }));
  });
  await page.goto('./#rotate');
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('result-main')).toBeVisible();
  expect(await usedAnswer(page)).toBe(0);
  // Rz(30°) at three decimals: cos 30° = 0.866.
  await expect(shown(page).getByTestId('result-main')).toContainText('0.866');
  await expect(shown(page).getByTestId('result-main')).not.toContainText('0.866025');
});

test('an edit made before the core is there waits for it, then is computed', async ({ page }) => {
  // The first load's wasm is held back until the edit has been made.
  const release = await holdBack(page, '**/assets/*.wasm');
  await page.goto('./#rotate');
  await expect(shown(page).getByTestId('result-main')).toBeVisible();
  expect(await usedAnswer(page)).toBe(1);
  expect(await page.evaluate(() => document.body.dataset.ready)).toBeUndefined();
  await shown(page).locator('[data-field="angle"]').fill('45');
  // The last result stays, dimmed, until the core has computed the edit.
  await expect(shown(page).getByTestId('output')).toHaveClass(/stale/);
  release();
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('output')).not.toHaveClass(/stale/);
  // Rz(45°), in exact forms (the page's default): cos 45° = √2/2.
  await expect(shown(page).getByTestId('result-main')).toContainText('√2/2');
  await expect(shown(page).getByTestId('result-main')).not.toContainText('√3/2');
});

test('a first answer slower to come than the core is not waited for: the core computes the first result', async ({ page }) => {
  const release = await holdBack(page, '**/first/*.json');
  await page.goto('./#rotate');
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('result-main')).toContainText('√3/2');
  expect(await usedAnswer(page)).toBe(0);
  release();
});

test('when the core cannot start after the first result, the page says so, and an edit says so inline', async ({ page }) => {
  await page.route('**/assets/*.wasm', (route) => route.abort());
  await page.goto('./#rotate');
  await expect(shown(page).getByTestId('result-main')).toBeVisible();
  await expect(page.locator('#notice')).toContainText('could not start');
  await shown(page).locator('[data-field="angle"]').fill('45');
  await expect(shown(page)).toContainText('could not start');
});
