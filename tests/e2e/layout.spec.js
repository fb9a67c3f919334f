// Layout for the desk, the laptop, the phone and paper (issue "Layout"): on every panel, with
// its lecture example, the headline result is on the first screen right after the panel opens,
// at 1280×800 and at 375×812; at 1024×768 and on the phones (375×812 and 320×640) nothing inside
// the panel scrolls sideways and no entry breaks over two lines; on the phones, in every lecture
// example, no formula runs past the edge, every result is whole in its box, and the page never
// scrolls sideways; a homework P1–P2 derivation prints on at most two A4 pages, its brackets
// inked. Each panel's first screen is saved, light and dark, as an artifact
// (tests/artifacts/screenshots/).
import { test, expect } from '@playwright/test';
import { artifact } from './pages/artifacts.js';
import { Calculator } from './pages/calculator.js';
import { PANELS } from '../../web/src/operations.js';
import { axeViolations } from './pages/axe.js';

/** After two frames: the page has drawn, and fitted the pieces of wide formulas. */
async function settled(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

const SCREENS = [
  { name: 'desk', viewport: { width: 1280, height: 800 }, isMobile: false, hasTouch: false },
  { name: 'laptop', viewport: { width: 1024, height: 768 }, isMobile: false, hasTouch: false },
  { name: 'phone', viewport: { width: 375, height: 812 }, isMobile: true, hasTouch: true },
  // The narrowest phone in use (an iPhone SE of the first generation, small Androids).
  { name: 'narrow', viewport: { width: 320, height: 640 }, isMobile: true, hasTouch: true },
];

/** What a student could not read on the panel shown: elements that scroll sideways (or cut what
 * they hold), result entries broken over more than one line box, the open tab out of view, and
 * whether the page itself is wider than the screen. */
async function hidden(page) {
  return page.evaluate(() => {
    const vw = document.documentElement.clientWidth;
    const panel = document.querySelector('section.panel:not([hidden])');
    const scroll = [...panel.querySelectorAll('*')]
      // (A label hidden for sight but read aloud, clipped to nothing, is not hiding a formula.)
      .filter((e) => e.clientWidth > 0 && e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).clipPath === 'none')
      .map((e) => `${e.localName}.${e.className}: ${e.scrollWidth} > ${e.clientWidth} (${(e.textContent || '').slice(0, 40)})`);
    const lines = (node) => {
      const r = document.createRange();
      r.selectNodeContents(node);
      return new Set([...r.getClientRects()].filter((b) => b.width > 0).map((b) => Math.round(b.top))).size;
    };
    const broken = [...panel.querySelectorAll('table.value td')].filter((td) => td.textContent.trim() && lines(td) > 1).map((td) => td.textContent);
    const tab = document.querySelector('nav .tab[aria-selected="true"]').getBoundingClientRect();
    return { scroll, broken, tab: tab.left >= 0 && tab.right <= vw + 0.5, wide: document.documentElement.scrollWidth > vw };
  });
}

for (const screen of SCREENS) {
  test.describe(`${screen.name} ${screen.viewport.width}×${screen.viewport.height}`, () => {
    test.use({ viewport: screen.viewport, isMobile: screen.isMobile, hasTouch: screen.hasTouch });

    for (const { id } of PANELS) {
      const every = screen.name === 'phone' || screen.name === 'narrow';
      test(`${id}: ${screen.name === 'narrow' ? '' : 'the headline result is on the first screen, and '}nothing is hidden${every ? ' or past the edge, in every lecture example' : ''}`, async ({ page }) => {
        const calc = new Calculator(page);
        await calc.open(id, { exact: true });
        await page.evaluate(() => window.scrollTo(0, 0));
        await settled(page);
        const box = await calc.panel.getByTestId('result-main').boundingBox();
        const vh = screen.viewport.height;
        console.log(`layout ${screen.name}: ${id} result at y ${Math.round(box.y)}–${Math.round(box.y + box.height)} of ${vh}`);
        if (screen.name === 'desk' || screen.name === 'phone') {
          // Its top on screen, and at least its first rows (or all of it, if shorter).
          expect(box.y).toBeGreaterThanOrEqual(0);
          expect(box.y + Math.min(box.height, 60)).toBeLessThanOrEqual(vh);
        }
        // Every lecture example on the phones; the opening one elsewhere.
        const select = calc.panel.getByTestId('preset');
        const examples = every && (await select.count()) ? await select.locator('option').count() - 1 : 0;
        for (let k = -1; k < examples; k++) {
          if (k >= 0) {
            await select.selectOption(String(k));
            await expect(calc.output).not.toHaveClass(/stale/);
          }
          await settled(page);
          await settled(page);
          const seen = await hidden(page);
          const where = k < 0 ? 'opening' : `example ${k + 1}`;
          expect(seen.scroll, `${id} ${where}: hidden behind a sideways scroll`).toEqual([]);
          expect(seen.broken, `${id} ${where}: entries broken over two lines`).toEqual([]);
          expect(seen.tab, `${id}: the open tab in view`).toBe(true);
          expect(seen.wide, `${id} ${where}: the page wider than the screen`).toBe(false);
        }
        if (every) {
          const { past, cut, covered } = await page.evaluate(() => {
            const vw = document.documentElement.clientWidth;
            const maths = [...document.querySelectorAll('section.panel:not([hidden]) math')];
            const past = maths
              .map((m) => m.getBoundingClientRect())
              .filter((b) => b.width > 0 && (b.right > vw + 0.5 || b.left < -0.5)).length;
            // The results whole in their boxes (a table too wide is set smaller, not scrolled).
            const cut = [...document.querySelectorAll('section.panel:not([hidden]) .result-item')]
              .filter((f) => f.scrollWidth > f.clientWidth + 1).map((f) => `${f.dataset.key}: ${f.scrollWidth} > ${f.clientWidth}`);
            // A step's Copy button covers none of its sentence (the steps laid out so far).
            const meets = (a, b) => a.width && b.width && a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
            const covered = [...document.querySelectorAll('section.panel:not([hidden]) .step')]
              .filter((s) => meets(s.querySelector('.step-copy').getBoundingClientRect(), s.querySelector('.explanation').getBoundingClientRect()))
              .map((s) => s.querySelector('summary').textContent);
            return { past, cut, covered };
          });
          expect(past, 'formulas past the edge').toBe(0);
          expect(cut, 'results that scroll sideways').toEqual([]);
          expect(covered, 'steps whose Copy button covers their sentence').toEqual([]);
          // axe-core on the phone too (a sideways scroll would be scrollable-region-focusable).
          await expect(calc.output).not.toHaveClass(/stale/);
          expect(await axeViolations(page), 'axe-core on the phone').toEqual([]);
        }
        if (screen.name === 'desk' || screen.name === 'phone') {
          for (const scheme of ['light', 'dark']) {
            await page.emulateMedia({ colorScheme: scheme });
            await page.screenshot({ path: artifact(`screenshots/${screen.name}-${scheme}-${id}.png`) });
          }
        }
      });
    }
  });
}

/** The share of dark pixels in `clip` of a screenshot (read back through a canvas). */
async function ink(page, clip) {
  const png = (await page.screenshot({ clip })).toString('base64');
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    [c.width, c.height] = [img.width, img.height];
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let dark = 0;
    for (let k = 0; k < px.length; k += 4) if (px[k] + px[k + 1] + px[k + 2] < 300) dark++;
    return dark / (px.length / 4);
  }, png);
}

test('paper: a homework P1–P2 derivation prints on at most two A4 pages with its brackets, without controls', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis', { exact: true });
  // Ordinary homework numbers: the axis through (1, 1, 1) and (2, 3, 4), 30°.
  await calc.typeVector('p1', ['1', '1', '1']);
  await calc.typeVector('p2', ['2', '3', '4']);
  await calc.type('angle', '30');
  await expect(calc.matrix).toContainText('(2 + 13√3)/28');
  // The statement is written when the page is about to be printed.
  await page.emulateMedia({ media: 'print' });
  await expect(calc.panel.getByTestId('print-statement')).toContainText('Given: x1 = 1');
  // The browser's default print settings: no background graphics.
  const pdf = await page.pdf({ format: 'A4', printBackground: false });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
  console.log(`layout paper: the homework P1–P2 derivation prints on ${pages} A4 pages`);
  expect(pages).toBeGreaterThan(0);
  expect(pages).toBeLessThanOrEqual(2);
  for (const hidden of ['nav', '#conventions-bar', '#lang', '#glossary', 'section.panel:not([hidden]) form.inputs', 'section.panel:not([hidden]) .checker', 'section.panel:not([hidden]) button']) {
    await expect(page.locator(hidden).first()).toBeHidden();
  }
  await expect(calc.panel.getByTestId('steps')).toBeVisible();
  // The result's brackets are glyphs (SVG paths), not backgrounds: printed, and in forced
  // colours, their top and bottom ticks have ink.
  await page.emulateMedia({ media: 'print', forcedColors: 'active' });
  const box = await calc.panel.locator('[data-testid="result-main"] .bracketed').boundingBox();
  const background = await calc.matrix.evaluate((t) => getComputedStyle(t).backgroundImage);
  expect(background).toBe('none');
  for (const [name, y] of [['top', box.y], ['bottom', box.y + box.height - 3]]) {
    for (const [side, x] of [['left', box.x + 3], ['right', box.x + box.width - 7]]) {
      const dark = await ink(page, { x, y, width: 4, height: 3 });
      expect(dark, `${side} bracket's ${name} tick`).toBeGreaterThan(0.2);
    }
  }
  // Between the ticks, beside the bar, the bracket leaves the paper white.
  expect(await ink(page, { x: box.x + 4, y: box.y + box.height / 2, width: 3, height: 3 })).toBe(0);
});

test('offline: once the page has kept itself (the footer\'s button, or half a minute open), the page, the core and the 3D view work without a network', async ({ page, context }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  // The service worker (dist/sw.js) is registered when the page keeps itself (web/src/offline.js),
  // and takes control.
  await page.getByRole('button', { name: 'Keep it for offline use now' }).click();
  await page.locator('body[data-offline="kept"]').waitFor();
  await page.waitForFunction(() => !!navigator.serviceWorker.controller);
  await expect(page.locator('#offline-status')).toHaveText('Kept: the calculator now opens offline too.');
  // Offline, nothing the page asks for fails (the console stays clean).
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('requestfailed', (r) => errors.push(`failed: ${r.url()}`));
  await context.setOffline(true);
  await page.reload();
  // A visit the worker serves starts with the second module, which it keeps and which computes
  // every panel.
  await page.locator('body[data-ready="true"]').waitFor();
  await page.locator('body[data-extra="ready"]').waitFor();
  await calc.type('angle', '90');
  await expect(calc.matrix.locator('tr').first().locator('td').first()).toHaveText('0');
  await calc.panel.getByRole('button', { name: 'Show in 3D' }).click();
  await expect(calc.panel.getByTestId('view3d').locator('canvas')).toBeVisible();
  // Another panel, from the cache.
  await page.goto('./#arbitrary_axis');
  await page.reload();
  await page.locator('body[data-ready="true"]').waitFor();
  await calc.type('angle', '90');
  await expect(calc.panel.getByTestId('output')).not.toHaveClass(/stale/);
  await expect(calc.panel.getByTestId('steps')).toContainText('13');
  expect(errors, 'errors and failed requests offline').toEqual([]);
  await context.setOffline(false);
});

test('the footer offers the page as one file, and the page is installable (manifest, icons)', async ({ page, request }) => {
  const calc = new Calculator(page);
  await calc.open('translate');
  const link = page.locator('#download-single');
  await expect(link).toHaveAttribute('download', '');
  expect((await request.get(await link.getAttribute('href'))).ok()).toBe(true);
  const manifest = await (await request.get('./manifest.webmanifest')).json();
  expect(manifest.display).toBe('standalone');
  for (const icon of manifest.icons) expect((await request.get(icon.src)).ok(), icon.src).toBe(true);
});

test('the closed conventions bar says what every panel assumes, and follows each change', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('algebra', { exact: true });
  const summary = page.locator('#conventions-summary');
  await expect(summary).toHaveText('degrees · x y z w · Hamilton · ZYX · exact · 6 decimals');
  await page.locator('#conventions-bar > summary').click();
  await page.locator('#opt-unit').selectOption('rad');
  await page.locator('#opt-order').selectOption('wxyz');
  await page.locator('#opt-product').selectOption('lecture');
  await page.locator('#opt-sequence').fill('xyz');
  await page.locator('#opt-sequence').dispatchEvent('change');
  await page.locator('#opt-exact').setChecked(false);
  await page.locator('#opt-precision').fill('3');
  await page.locator('#opt-precision').dispatchEvent('input');
  await expect(summary).toHaveText("radians · w x y z · the lecture's qq′ · xyz · decimals only · 3 decimals");
  // The same state the panels use: the algebra panel's operands are now written w first.
  await expect(calc.panel.locator('legend').first()).toContainText('(w, x, y, z)');
});
