// Matrix brackets stretch to their matrix on a machine with no math font of its own: Chromium is
// started with a fontconfig that hides every system math font (tests/e2e/fixtures), so only the
// page's own Latin Modern Math subset can draw them. Judged by their pixels: a fence's layout box
// is as tall as the matrix even when its glyph is one row tall, so the ink is measured.
import { test, expect } from '@playwright/test';
import config from '../playwright.config.js';

const FONTCONFIG = new URL('./fixtures/no-math-fonts.conf', import.meta.url).pathname;
// The system's math fonts hidden and one put in their place (the page's subset as OpenType).
const ONE_MATH_FONT = new URL('./fixtures/one-math-font.conf', import.meta.url).pathname;

/** The system math fonts of style.css's stack that this browser finds (a font that is missing
 * falls back to monospace, so its text is as wide as monospace's). */
const systemMathFonts = (page) => page.evaluate(() => {
  const g = document.createElement('canvas').getContext('2d');
  const width = (font) => { g.font = font; return g.measureText('mmmmmmiiiiiiWW∑∫').width; };
  const mono = width('40px monospace');
  return ['Latin Modern Math', 'STIX Two Math', 'Cambria Math', 'Libertinus Math', 'TeX Gyre Termes Math', 'DejaVu Math TeX Gyre']
    .filter((f) => width(`40px "${f}", monospace`) !== mono);
});

for (const panel of ['rotate', 'arbitrary_axis', 'convert']) {
  test(`${panel}: every matrix fence spans ≥ 85 % of its matrix with no system math font`, async ({ playwright, baseURL }) => {
    // Every fence is scrolled to and photographed: about 50 on the 7-matrix panel.
    test.setTimeout(150_000);
    const browser = await playwright.chromium.launch({ ...config.use.launchOptions, env: { ...process.env, FONTCONFIG_FILE: FONTCONFIG } });
    try {
      const context = await browser.newContext({ baseURL, viewport: { width: 1280, height: 800 } });
      const page = await context.newPage();
      await page.goto(`./#${panel}`);
      await page.locator('body[data-ready="true"]').waitFor();
      const p = page.locator('section.panel:not([hidden])');
      await p.getByTestId('result-main').waitFor();
      // The system math fonts are hidden indeed: none of them is found.
      expect(await systemMathFonts(page)).toEqual([]);
      await p.locator('details').evaluateAll((ds) => ds.forEach((d) => { d.open = true; }));
      // Typesetting runs in batches after the first paint: wait until the formulas stop coming.
      await expect.poll(async () => {
        const a = await p.locator('math').count();
        await page.waitForTimeout(300);
        return a > 0 && a === (await p.locator('math').count());
      }).toBe(true);
      await page.evaluate(() => document.fonts.ready);
      const ids = await p.locator('math mo').evaluateAll((mos) => mos.flatMap((mo, i) => {
        const t = mo.textContent.trim();
        const opening = '[(|‖'.includes(t);
        const table = opening ? mo.nextElementSibling : mo.previousElementSibling;
        if (!'[]()|‖'.includes(t) || !table || table.localName !== 'mtable') return [];
        mo.setAttribute('data-fence', String(i));
        return [i];
      }));
      expect(ids.length).toBeGreaterThan(3);
      const decoder = await context.newPage();
      const short = [];
      for (const i of ids) {
        const mo = p.locator(`[data-fence="${i}"]`);
        await mo.scrollIntoViewIfNeeded();
        const box = await mo.boundingBox();
        const table = await mo.evaluate((m) => {
          const t = m.nextElementSibling?.localName === 'mtable' ? m.nextElementSibling : m.previousElementSibling;
          const r = t.getBoundingClientRect();
          return { y: r.y, h: r.height };
        });
        const png = await page.screenshot({ clip: { x: box.x, y: table.y - 4, width: Math.max(2, box.width), height: table.h + 8 } });
        // The rows with ink (darker than mid grey) in the fence's column, decoded in a blank page.
        const ink = await decoder.evaluate(async (b64) => {
          const img = new Image();
          img.src = `data:image/png;base64,${b64}`;
          await img.decode();
          const c = document.createElement('canvas');
          c.width = img.width; c.height = img.height;
          const g = c.getContext('2d');
          g.drawImage(img, 0, 0);
          const d = g.getImageData(0, 0, c.width, c.height).data;
          let first = -1, last = -1;
          for (let y = 0; y < c.height; y++) {
            for (let x = 0; x < c.width; x++) {
              const k = 4 * (y * c.width + x);
              if (d[k] + d[k + 1] + d[k + 2] < 3 * 140) { if (first < 0) first = y; last = y; break; }
            }
          }
          return first < 0 ? 0 : last - first + 1;
        }, png.toString('base64'));
        // Device pixels = CSS pixels here (scale 1).
        if (ink < 0.85 * table.h) short.push(`fence ${i}: ink ${ink} px of a ${Math.round(table.h)} px matrix`);
      }
      expect(short).toEqual([]);
    } finally {
      await browser.close();
    }
  });
}

// The page's math font (36 KB) is for machines without one: fetched beside the core, before the
// first result, where the system has no math font, and never where it has one (the font stack
// then draws every formula with the system's).
for (const hidden of [true, false]) {
  test(`the page's math font is fetched ${hidden ? 'before the first result with no system math font' : 'never where the system has one'}`, async ({ playwright, baseURL }) => {
    // Whatever this machine has: no math font, or one (fixtures/one-math-font.conf).
    const env = { ...process.env, FONTCONFIG_FILE: hidden ? FONTCONFIG : ONE_MATH_FONT };
    const browser = await playwright.chromium.launch({ ...config.use.launchOptions, env });
    try {
      const page = await browser.newPage({ baseURL });
      await page.goto('./#arbitrary_axis');
      await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
      // Long enough for any late fetch a formula would cause (the derivation is drawn by then).
      await page.waitForTimeout(1500);
      const system = await systemMathFonts(page);
      const seen = await page.evaluate(() => {
        const first = performance.getEntriesByName('xform3d:first-result')[0].startTime;
        const font = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.woff2'));
        return { fetched: font.length, beforeFirst: font.every((e) => e.responseEnd <= first) };
      });
      expect(system).toEqual(hidden ? [] : ['Latin Modern Math']);
      expect(seen.fetched).toBe(hidden ? 1 : 0);
      expect(seen.beforeFirst).toBe(true);
      console.log(`math font: system math fonts ${JSON.stringify(system)}, the page's fetched ${seen.fetched}×`);
    } finally {
      await browser.close();
    }
  });
}

// The check for a system math font is on the way to the first result (6–65 ms here), so its
// answer is kept for a week (math-font.js hasSystemMathFont): a later visit reads it, a week-old one
// is checked again. Run twice, whatever this machine has: with every system math font hidden, and
// with them hidden and one put in their place (fixtures/one-math-font.conf: the page's own subset,
// as if installed). Planted answers that contradict the truth show which one the page used; with
// a math font there, the planted "none" makes the page fetch its own font (where there is none,
// the browser fetches it anyway when it draws the formulas).
for (const system of [false, true]) {
  test(`the system math font check is kept for a week (${system ? 'a math font installed' : 'none installed'}): a later visit reads it, an older answer is checked again`, async ({ playwright, baseURL }) => {
    const browser = await playwright.chromium.launch({ ...config.use.launchOptions, env: { ...process.env, FONTCONFIG_FILE: system ? ONE_MATH_FONT : FONTCONFIG } });
    try {
      const page = await browser.newPage({ baseURL });
      await page.goto('./#arbitrary_axis');
      await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
      expect(await systemMathFonts(page)).toEqual(system ? ['Latin Modern Math'] : []);
      const kept = () => page.evaluate(() => JSON.parse(localStorage.getItem('xform3d.mathFont')));
      const first = await kept();
      expect(first.found).toBe(system);
      expect(first.ua).toBe(await page.evaluate(() => navigator.userAgent));
      const fetched = () => page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.woff2')).length);
      for (const [age, used] of [[3600e3, true], [8 * 24 * 3600e3, false]]) {
        const planted = { found: !system, at: Date.now() - age, ua: first.ua };
        await page.evaluate((p) => localStorage.setItem('xform3d.mathFont', JSON.stringify(p)), planted);
        await page.reload();
        await page.waitForFunction(() => performance.getEntriesByName('xform3d:first-result').length > 0);
        // An hour old: read as it is (not rewritten). Eight days old: checked again, the truth kept.
        expect(await kept()).toEqual(used ? planted : { ...planted, found: system, at: expect.any(Number) });
        if (!used) expect((await kept()).at).toBeGreaterThan(planted.at);
        if (system) expect(await fetched()).toBe(used ? 1 : 0);
        else expect(await fetched()).toBe(1);
      }
    } finally {
      await browser.close();
    }
  });
}
