// Layout for the desk, the phone and paper (issue "Layout"): on every panel, with its lecture
// example, the headline result is on the first screen right after the panel opens, at
// 1280×800 and at 375×812; on the phone no formula runs past the edge and the page never
// scrolls sideways; the P1–P2 derivation prints on at most two A4 pages. Each panel's first
// screen is saved, light and dark, as an artifact (tests/artifacts/screenshots/).
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';
import { PANELS } from '../../web/src/operations.js';

/** After two frames: the page has drawn, and fitted the pieces of wide formulas. */
async function settled(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

const SCREENS = [
  { name: 'desk', viewport: { width: 1280, height: 800 }, isMobile: false, hasTouch: false },
  { name: 'phone', viewport: { width: 375, height: 812 }, isMobile: true, hasTouch: true },
];

for (const screen of SCREENS) {
  test.describe(`${screen.name} ${screen.viewport.width}×${screen.viewport.height}`, () => {
    test.use({ viewport: screen.viewport, isMobile: screen.isMobile, hasTouch: screen.hasTouch });

    for (const { id } of PANELS) {
      test(`${id}: the headline result is on the first screen${screen.name === 'phone' ? ', and nothing is past the edge' : ''}`, async ({ page }) => {
        const calc = new Calculator(page);
        await calc.open(id, { exact: true });
        await page.evaluate(() => window.scrollTo(0, 0));
        await settled(page);
        const box = await calc.panel.getByTestId('result-main').boundingBox();
        const vh = screen.viewport.height;
        console.log(`layout ${screen.name}: ${id} result at y ${Math.round(box.y)}–${Math.round(box.y + box.height)} of ${vh}`);
        // Its top on screen, and at least its first rows (or all of it, if shorter).
        expect(box.y).toBeGreaterThanOrEqual(0);
        expect(box.y + Math.min(box.height, 60)).toBeLessThanOrEqual(vh);
        if (screen.name === 'phone') {
          const { past, width, vw } = await page.evaluate(() => {
            const vw = document.documentElement.clientWidth;
            const maths = [...document.querySelectorAll('section.panel:not([hidden]) math')];
            const past = maths
              .map((m) => m.getBoundingClientRect())
              .filter((b) => b.width > 0 && (b.right > vw + 0.5 || b.left < -0.5)).length;
            return { past, width: document.documentElement.scrollWidth, vw };
          });
          expect(past, 'formulas past the edge').toBe(0);
          expect(width, 'the page is no wider than the screen').toBeLessThanOrEqual(vw);
        }
        for (const scheme of ['light', 'dark']) {
          await page.emulateMedia({ colorScheme: scheme });
          await page.screenshot({ path: `artifacts/screenshots/${screen.name}-${scheme}-${id}.png` });
        }
      });
    }
  });
}

test('paper: the P1–P2 derivation prints on at most two A4 pages, without controls', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis', { exact: true });
  await expect(calc.panel.getByTestId('print-statement')).toContainText('Given: x1 = 1');
  const pdf = await page.pdf({ format: 'A4' });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
  console.log(`layout paper: the P1–P2 derivation prints on ${pages} A4 pages`);
  expect(pages).toBeGreaterThan(0);
  expect(pages).toBeLessThanOrEqual(2);
  await page.emulateMedia({ media: 'print' });
  for (const hidden of ['nav', '#conventions-bar', 'section.panel:not([hidden]) form.inputs', 'section.panel:not([hidden]) .checker']) {
    await expect(page.locator(hidden).first()).toBeHidden();
  }
  await expect(calc.panel.getByTestId('steps')).toBeVisible();
});
