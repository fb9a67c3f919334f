// The page as a product: permalinks, memory across reloads, hostile links, the CSP, no network
// beyond the page's own files, accessibility, a narrow screen, and a screenshot of every panel.
import { test, expect } from '@playwright/test';
import { artifact } from './pages/artifacts.js';
import { readFileSync, statSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import { Calculator, conventionsBar } from './pages/calculator.js';
import { axeViolations } from './pages/axe.js';
import { PANELS } from '../../web/src/operations.js';
import { EXAMPLES as PRESETS } from '../../web/src/operations.js';

test('a permalink restores the panel, its inputs and the conventions', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('pivot');
  await calc.type('angle', '45');
  await (await conventionsBar(page)).locator('#opt-unit').selectOption('rad');
  await calc.paste('angle', '0.5');
  await (await conventionsBar(page)).locator('#permalink').click();
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toContain('#pivot?s=');
  const before = await calc.matrixShown();
  const fresh = await context.newPage();
  await fresh.evaluate(() => localStorage.clear()).catch(() => {});
  await fresh.goto(link);
  await fresh.locator('body[data-ready="true"]').waitFor();
  const other = new Calculator(fresh);
  other.panel = fresh.locator('section.panel:not([hidden])');
  await expect(other.field('angle')).toHaveValue('0.5');
  await expect((await conventionsBar(fresh)).locator('#opt-unit')).toHaveValue('rad');
  expect(await other.matrixShown()).toEqual(before);
});

test('a reload restores what was typed', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('translate');
  await calc.type('d.x', '7');
  await page.reload();
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(calc.field('d.x')).toHaveValue('7');
});

for (const hostile of [
  '#pivot?s=%3Cscript%3Ealert(1)%3C%2Fscript%3E',
  '#rotate?s=eyJlZGl0b3IiOnsiYXhpcyI6InciLCJhbmdsZSI6IjMwIn19', // axis "w"
  '#nothing?s=e30',
  '#rotate?s=' + 'A'.repeat(30000),
  '#rotate?x=1',
]) {
  test(`a malformed or hostile link falls back to defaults: ${hostile.slice(0, 40)}`, async ({ page }) => {
    const problems = [];
    page.on('pageerror', (e) => problems.push(String(e)));
    page.on('dialog', (d) => { problems.push('dialog'); d.dismiss(); });
    await page.goto(`./${hostile}`);
    await page.locator('body[data-ready="true"]').waitFor();
    await expect(page.locator('#notice')).toContainText('could not be read');
    await expect(page.locator('section.panel:not([hidden])').getByTestId('result-main')).toBeVisible();
    expect(problems).toEqual([]);
  });
}

// One panel per test: a walk over all fourteen ran past its timeout on a busy 2-core machine.
for (const { id } of PANELS) {
  test(`${id}: no CSP violation and no request beyond the page's own files`, async ({ page, baseURL }) => {
    const violations = [];
    const foreign = [];
    page.on('request', (r) => { if (!r.url().startsWith(baseURL) && !r.url().startsWith('data:')) foreign.push(r.url()); });
    await page.addInitScript(() => {
      window.__csp = [];
      document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    const calc = new Calculator(page);
    await calc.open(id, { exact: true });
    const afterLoad = [];
    page.on('request', (r) => afterLoad.push(r.url()));
    // An edit after load: the first field of the panel gets a new value, computed without a request
    // (a list of rows, as the mean's rotations, gets a blank line, which leaves it the same list).
    const first = calc.panel.locator('input[data-field]:not([data-field*="sequence"]), textarea[data-field]').first();
    if ((await first.evaluate((e) => e.tagName)) === 'TEXTAREA') {
      await first.fill(`${await first.inputValue()}\n`);
    } else {
      await first.fill('2');
    }
    await expect(calc.output).not.toHaveClass(/stale/);
    await expect(calc.panel.getByTestId('result-main')).toContainText(/\d/);
    expect(await page.evaluate(() => window.__csp)).toEqual(violations);
    expect(foreign).toEqual([]);
    expect(afterLoad).toEqual([]);
  });

  test(`${id}: axe-core finds no accessibility violation`, async ({ page }) => {
    const calc = new Calculator(page);
    await calc.open(id, { exact: true });
    // Settled: not dimmed while a computation is pending (a dimmed result has less contrast).
    await expect(calc.output).not.toHaveClass(/stale/);
    expect(await axeViolations(page)).toEqual([]);
  });

  for (const scheme of ['light', 'dark']) {
    test(`${id}: a screenshot, ${scheme} (artifact), with a computed result`, async ({ page }) => {
      await page.emulateMedia({ colorScheme: scheme });
      const calc = new Calculator(page);
      await calc.open(id, { exact: true });
      const main = calc.panel.getByTestId('result-main');
      // A value, not only a box: the headline result holds numbers, and no NaN or ∞.
      await expect(main).toContainText(/\d/);
      await expect(main).not.toContainText(/NaN|∞/);
      await page.screenshot({ path: artifact(`screenshots/${scheme}-${id}.png`), fullPage: true });
    });
  }

  test(`${id}: every lecture example computes`, async ({ page }) => {
    const calc = new Calculator(page);
    await calc.open(id);
    const select = calc.panel.getByTestId('preset');
    const n = await select.locator('option').count();
    // The placeholder option plus one per example.
    expect(n).toBe((PRESETS[id] || []).length + 1);
    expect(n).toBeGreaterThan(1);
    for (let i = 0; i < n - 1; i++) {
      await select.selectOption(String(i));
      await expect(calc.output).not.toHaveClass(/stale/);
      await expect(calc.panel.getByTestId('result-main')).toContainText(/\d/);
      await expect(calc.panel.getByTestId('result-main')).not.toContainText(/NaN|∞/);
    }
  });
}

test('usable at 375 px wide: no sideways scrolling of the page', async ({ page }) => {
  await page.setViewportSize({ width: 375, height: 800 });
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis', { exact: true });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  expect(overflow).toBeLessThanOrEqual(0);
});

// Keystroke → everything painted is measured (and printed) by `make bench` (tests/bench/page.spec.js).

test('the pivot example computes the lecture\'s point', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('pivot');
  await calc.panel.getByTestId('preset').selectOption('0');
  await expect(calc.result('point.1')).toHaveText(['1', '2', '0', '1']);
});

test('the 3D view loads only when opened, and follows the result', async ({ page, baseURL }) => {
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis');
  expect(requests.some((u) => u.includes('view3d'))).toBe(false);
  const view = calc.panel.getByTestId('view3d');
  await view.getByRole('button', { name: 'Show in 3D' }).click();
  // Debian's headless Chromium gives WebGL 2 (also with --disable-gpu): a view that cannot start
  // is a failure here, not a skipped check.
  await expect(view.locator('.hint')).toHaveText(/Grey: before/);
  expect(requests.some((u) => u.includes('view3d'))).toBe(true);
  expect(requests.every((u) => u.startsWith(baseURL) || u.startsWith('data:'))).toBe(true);
  await expect(view.locator('canvas')).toBeVisible();
  // The keyboard follows the view: focus is on it (its arrow keys turn it), not on the page.
  await expect(view.locator('canvas')).toBeFocused();
  await calc.type('angle', '120'); // the view follows without an error
  await expect(calc.panel.getByTestId('output')).not.toHaveClass(/stale/);
  await view.getByRole('button', { name: 'Hide the 3D view' }).click();
  await expect(view.locator('.view3d-canvas')).toBeHidden();
  expect(await page.evaluate(() => window.__csp)).toEqual([]);
});

// The menu is a WAI-ARIA tab list: one tab in the Tab order, the arrow keys, Home and End move
// along the tabs and open their panels.
test('the arrow keys move along the tabs and open their panels', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  const tab = (id) => page.locator(`nav .tab[data-panel="${id}"]`);
  await expect(page.locator('nav [role="tablist"] [role="tab"][aria-selected="true"]')).toHaveCount(1);
  await expect(tab('rotate')).toHaveAttribute('aria-selected', 'true');
  await expect(tab('rotate')).toHaveAttribute('tabindex', '0');
  await expect(tab('euler')).toHaveAttribute('tabindex', '-1');
  await tab('rotate').focus();
  await page.keyboard.press('ArrowRight');
  await expect(tab('euler')).toBeFocused();
  await expect(page.locator('#panel-euler')).toBeVisible();
  await expect(tab('euler')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await expect(tab('shear')).toBeFocused();
  await expect(page.locator('#panel-shear')).toBeVisible();
  await page.keyboard.press('End');
  await expect(page.locator('#panel-projection')).toBeVisible();
  await page.keyboard.press('Home');
  await expect(page.locator('#panel-translate')).toBeVisible();
  await expect(page.locator('#panel-translate')).toHaveAttribute('role', 'tabpanel');
});

test('the conventions bar switches the product and the Euler sequence everywhere', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('algebra');
  await expect(calc.stepTitles().first()).toHaveText("Hamilton's product p·q");
  await (await conventionsBar(page)).locator('#opt-product').selectOption('lecture');
  await expect(calc.stepTitles().first()).toHaveText("The lecture's product qq′");
  await (await conventionsBar(page)).locator('#opt-sequence').fill('xyz');
  await (await conventionsBar(page)).locator('#opt-sequence').dispatchEvent('change');
  await page.locator('nav .tab[data-panel="euler"]').click();
  await expect(page.locator('#panel-euler [data-field="sequence"]')).toHaveValue('xyz');
  await expect(page.locator('#panel-euler .steps summary').first()).toHaveText('The convention: xyz extrinsic');
  await page.locator('nav .tab[data-panel="convert"]').click();
  await expect(page.locator('#panel-convert [data-field="to_sequence"]')).toHaveValue('xyz');
});

test('script tags typed into a field are shown as text, never run', async ({ page }) => {
  const dialogs = [];
  page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.paste('angle', '<img src=x onerror=alert(1)><script>alert(2)</script>');
  await expect(calc.errorFor('angle')).toContainText('“<img src=x onerror=alert…”');
  await calc.panel.getByTestId('answer').fill('<script>alert(3)</script>');
  await expect(calc.panel.getByTestId('verdict')).not.toBeEmpty();
  expect(await page.locator('section.panel:not([hidden]) img, section.panel:not([hidden]) script').count()).toBe(0);
  expect(dialogs).toEqual([]);
});

test('the single self-contained HTML file works from disk with no network at all', async ({ page }) => {
  const file = new URL('../../web/dist-single/index.html', import.meta.url).href;
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  await page.goto(`${file}#arbitrary_axis`);
  await page.locator('body[data-ready="true"]').waitFor();
  const panel = page.locator('section.panel:not([hidden])');
  await expect(panel.getByTestId('result-main')).toBeVisible();
  await panel.locator('[data-field="angle"]').fill('90');
  await expect(panel.getByTestId('output')).not.toHaveClass(/stale/);
  expect(requests.every((u) => u.startsWith('file:') || u.startsWith('data:'))).toBe(true);
  expect(problems).toEqual([]);
});

test('the single file carries one core, the full build, and weighs at most 1.5 MB with its font', async () => {
  const path = new URL('../../web/dist-single/index.html', import.meta.url);
  const html = readFileSync(path, 'utf8');
  expect(statSync(path).size).toBeLessThanOrEqual(1.5 * 1024 * 1024);
  // The core inlined once, gzipped (vite.config.js, singleCore), and no wasm besides: no lean
  // build, no data: URL of a wasm.
  const cores = [...html.matchAll(/["'`]([A-Za-z0-9+/]{100000,}={0,2})["'`]/g)].map((m) => m[1]);
  expect(cores).toHaveLength(1);
  expect(html).not.toContain('data:application/wasm');
  expect(gunzipSync(Buffer.from(cores[0], 'base64')).equals(readFileSync(new URL('../../web/pkg/xform3d_bg.wasm', import.meta.url)))).toBe(true);
  // Its math font, inlined.
  expect(html).toMatch(/data:font\/woff2;base64,/);
});
