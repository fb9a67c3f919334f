// Copying the derivation: the whole worked solution as a LaTeX document (Copy as: any LaTeX or
// code format) or as Markdown (Copy as: Markdown), and one step alone; formulas drawn by the
// core's MathML with no KaTeX on the page. (crate/tests/document.rs compiles the LaTeX of every
// panel with pdflatex.)
import { test, expect } from '@playwright/test';
import { Calculator, conventionsBar } from './pages/calculator.js';
import { PANELS } from '../../web/src/operations.js';
import { readFileSync } from 'node:fs';

test('the 7-matrix derivation copies as a LaTeX document with every step', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis', { exact: true });
  const steps = await calc.panel.locator('[data-testid="steps"] > li').count();
  await calc.panel.getByTestId('copy-derivation').click();
  await expect(calc.panel.getByTestId('copy-derivation')).toHaveText('Copied');
  const tex = await page.evaluate(() => navigator.clipboard.readText());
  expect(tex.startsWith('\\documentclass[a4paper]{article}')).toBe(true);
  expect(tex.trim().endsWith('\\end{document}')).toBe(true);
  expect(tex).toContain('\\usepackage{amsmath,amssymb}');
  // What was given, each step (title, sentence, formulas), the result and the conventions.
  expect(tex).toContain('\\subsection*{Given}');
  expect(tex).toContain('Angle $\\theta$ (degrees): \\texttt{60}');
  const body = tex.split('\\subsection*{Steps}')[1].split('\\subsection*{Result}')[0];
  expect(body.match(/^\\item \\textbf\{/gm).length).toBe(steps);
  expect(tex).toContain('\\textbf{Multiply the seven matrices, right to left.}');
  expect(tex).toMatch(/\\\[ M=T\(P_0\)R_x\(-\\theta _x\)/);
  expect(tex).toContain('\\subsection*{Conventions}');
  expect(tex).not.toContain('[U+');
});

test('with Copy as Markdown the derivation is Markdown with $$ formulas, and one step copies alone', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('interpolate', { exact: true });
  await (await conventionsBar(page)).locator('#opt-copy').selectOption('markdown');
  await calc.panel.getByTestId('copy-derivation').click();
  const md = await page.evaluate(() => navigator.clipboard.readText());
  expect(md.startsWith('# ')).toBe(true);
  expect(md).toContain('## Steps');
  expect(md).toMatch(/\*\*SQUAD\.\*\* /);
  expect(md).toContain('$$\n');
  // The third step's own Copy button: that step only.
  await calc.panel.getByTestId('copy-step').nth(2).click();
  const one = await page.evaluate(() => navigator.clipboard.readText());
  const title = await calc.panel.locator('[data-testid="steps"] > li').nth(2).locator('summary').textContent();
  expect(one.startsWith(`**${title}.**`)).toBe(true);
  expect(one).not.toContain('## Steps');
});

// In Korean the page hands the core its catalogue as shipped (keyed by web/src/i18n/key.js's
// messageKey, which the core computes the same way): the copied derivation is in Korean, each
// step's sentence as the page shows it.
test.describe('in Korean', () => {
  test.use({ locale: 'ko-KR' });
  test('the copied derivation is in Korean, each step\'s title and sentence as the page shows them', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const calc = new Calculator(page);
    await calc.open('rotate', { exact: true });
    await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
    await (await conventionsBar(page)).locator('#opt-copy').selectOption('markdown');
    await calc.panel.getByTestId('copy-derivation').click();
    const md = await page.evaluate(() => navigator.clipboard.readText());
    const steps = calc.panel.locator('[data-testid="steps"] > li');
    expect(await steps.count()).toBeGreaterThan(1);
    for (let k = 0; k < await steps.count(); k++) {
      const title = (await steps.nth(k).locator('summary').textContent()).trim();
      const sentence = (await steps.nth(k).locator('.explanation').textContent()).trim();
      expect(title).toMatch(/[가-힣]/);
      expect(md).toContain(`**${title}.**`);
      expect(md).toContain(sentence.split(' ').slice(0, 4).join(' '));
    }
  });
});

test('formulas are the core\'s MathML: no KaTeX, no error, brackets around matrices', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate', { exact: true });
  expect(await page.locator('.katex, .katex-error, merror, .math-error').count()).toBe(0);
  const m = calc.panel.locator('[data-testid="steps"] math').first();
  await expect(m).toHaveAttribute('display', 'block');
  expect(await calc.panel.locator('mtable.matrix').count()).toBeGreaterThan(0);
  expect(await calc.panel.locator('mo[fence="true"]').first().textContent()).toBe('[');
  // A tiny angle is one superscript, drawn (it was a KaTeX "Double superscript" error).
  await calc.type('angle', '1e-7');
  await expect(calc.panel.locator('[data-testid="steps"]')).toContainText('10');
  expect(await page.locator('merror, .math-error').count()).toBe(0);
});

// An edit that only changes numbers sets the new texts in the formulas' text nodes (no
// parsing, elements kept); what is shown is still exactly the core's new markup. Chromium draws
// every formula with the HTML sanitizer (mathml.js), and each is the same tree as the XML parser
// makes of its markup: the same elements in the MathML namespace, attributes and texts (the XML
// parser's copy also has the xmlns declaration as an attribute; the sanitizer keeps none).

test('an edit updates the formulas in place, and they are the core\'s new markup exactly', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis', { exact: true });
  const mark = () => calc.panel.locator('.math.display math').evaluateAll((ms) => ms.forEach((m) => { m.kept = true; }));
  await mark();
  const before = await calc.panel.locator('[data-testid="steps"]').textContent();
  await calc.type('angle', '61');
  await expect(calc.panel.locator('[data-testid="steps"]')).not.toHaveText(before);
  await expect(calc.panel.locator('[data-testid="output"]')).not.toHaveClass(/stale/);
  const seen = await calc.panel.locator('.math.display math').evaluateAll((ms) => {
    const sig = (n) => (n.nodeType === 3 ? `"${n.data}"`
      : `<${n.namespaceURI} ${n.localName}${[...n.attributes].filter((a) => a.name !== 'xmlns').map((a) => ` ${a.name}=${a.value}`).sort().join('')}>${[...n.childNodes].map(sig).join('')}</>`);
    const xml = new DOMParser();
    let kept = 0;
    let sanitized = 0;
    const wrong = [];
    for (const m of ms) {
      if (m.kept) kept++;
      if (!m.hasAttribute('xmlns')) sanitized++;
      const fresh = xml.parseFromString(m.markup, 'application/xml').documentElement;
      if (sig(m) !== sig(fresh)) wrong.push(m.markup);
    }
    return { pieces: ms.length, kept, sanitized, wrong };
  });
  expect(seen.wrong).toEqual([]);
  expect(seen.sanitized).toBe(seen.pieces);
  // Most pieces kept their elements (the symbolic lines did not change; the numeric ones only in
  // their numbers).
  expect(seen.kept).toBeGreaterThan(seen.pieces / 2);
  await expect(calc.panel.locator('[data-testid="steps"]')).toContainText('61');
});

// The steps below the first few are drawn just after the first frame that shows the result
// (mathml.js): once the page has settled every step's formulas are there, on the panel first
// shown and on one switched to, and an edit draws them all.
test('every step of a derivation has its formulas once the page settles, the later steps included', async ({ page }) => {
  const calc = new Calculator(page);
  const empty = () => calc.panel.locator('[data-testid="steps"] .math.display').evaluateAll((hs) => hs.filter((h) => !h.querySelector('math')).length);
  const holders = () => calc.panel.locator('[data-testid="steps"] .math.display').count();
  await calc.open('arbitrary_axis');
  expect(await calc.panel.locator('[data-testid="steps"] > li').count()).toBeGreaterThan(6);
  expect(await holders()).toBeGreaterThan(10);
  await expect.poll(empty).toBe(0);
  // The product, the eighth step (drawn after the first frame): its seven matrices and M.
  expect(await calc.panel.locator('[data-testid="steps"] > li').filter({ hasText: 'Multiply the seven matrices' }).locator('math mtable').count()).toBe(7);
  await page.locator('nav .tab[data-panel="euler"]').click();
  calc.panel = page.locator('section.panel:not([hidden])');
  await expect(calc.panel.locator('h2')).toContainText('Euler');
  expect(await holders()).toBeGreaterThan(4);
  await expect.poll(empty).toBe(0);
  // Back to the 7-matrix panel, and an edit: every formula drawn still.
  await page.locator('nav .tab[data-panel="arbitrary_axis"]').click();
  calc.panel = page.locator('section.panel:not([hidden])');
  await calc.type('angle', '45');
  await expect(calc.panel.getByTestId('steps')).toContainText('45');
  await expect.poll(empty).toBe(0);
});

// The sanitizer's lists (mathml.js) hold every element and attribute the core writes: on every
// panel, each formula of its first result is drawn by the sanitizer (none fell back to the XML
// parser, whose copy keeps the xmlns declaration) and is the tree the XML parser makes of it.
test('every panel\'s formulas are drawn by the sanitizer, each the tree its markup parses to', async ({ page }) => {
  test.setTimeout(120_000);
  for (const { id } of PANELS) {
    await page.goto(`./#${id}`);
    await page.locator('body[data-ready="true"]').waitFor();
    const output = page.locator('section.panel:not([hidden]) [data-testid="output"]');
    await output.locator('math').first().waitFor();
    const seen = await output.locator('.math.display math').evaluateAll((ms) => {
      const sig = (n) => (n.nodeType === 3 ? `"${n.data}"`
        : `<${n.namespaceURI} ${n.localName}${[...n.attributes].filter((a) => a.name !== 'xmlns').map((a) => ` ${a.name}=${a.value}`).sort().join('')}>${[...n.childNodes].map(sig).join('')}</>`);
      const xml = new DOMParser();
      const viaXml = ms.filter((m) => m.hasAttribute('xmlns')).map((m) => m.markup);
      const wrong = ms.filter((m) => sig(m) !== sig(xml.parseFromString(m.markup, 'application/xml').documentElement)).map((m) => m.markup);
      return { pieces: ms.length, viaXml, wrong };
    });
    expect(seen.pieces, id).toBeGreaterThan(0);
    expect(seen.viaXml, id).toEqual([]);
    expect(seen.wrong, id).toEqual([]);
  }
});

// Whatever markup reaches the page, a formula is drawn only if its every element and attribute is
// the core's MathML vocabulary (mathml.js: the sanitizer keeps nothing else, and the XML parser's
// tree is checked against the same lists, vocabularyOnly). Here the page is served the build's first
// answer of the 7-matrix panel with an HTML element, a handler, a script and an element outside
// the vocabulary put into four of its formulas: those four are each an inline message, nothing
// that was put in reaches the page, and every other formula is drawn.
test('a formula holding anything but the core\'s MathML vocabulary is not drawn', async ({ page }) => {
  const file = JSON.parse(readFileSync(new URL('../../web/dist/first/arbitrary_axis.json', import.meta.url), 'utf8'));
  const open = "<math xmlns='http://www.w3.org/1998/Math/MathML' display='block'>";
  const planted = [
    `${open}<mi>u</mi><mtext><img src='planted.png' alt='planted'/></mtext></math>`,
    `${open}<mi onclick='document.title=1'>u</mi></math>`,
    `${open}<mi>u</mi><script>document.title = 'planted'</script></math>`,
    `${open}<maction actiontype='toggle'><mi>u</mi><mi>v</mi></maction></math>`,
  ];
  const pieces = file.answer.steps.slice(0, 2).flatMap((s) => s.mathml.flatMap((f) => f.flatMap((l) => l.map((_, k) => [l, k]))));
  expect(pieces.length).toBeGreaterThanOrEqual(planted.length);
  planted.forEach((m, i) => { const [l, k] = pieces[i]; l[k] = m; });
  await page.route('**/first/arbitrary_axis.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(file) }));
  await page.goto('./#arbitrary_axis');
  await page.locator('body[data-ready="true"]').waitFor();
  const output = page.locator('section.panel:not([hidden]) [data-testid="output"]');
  await expect(output.getByTestId('result-main')).toBeVisible();
  expect(await page.evaluate(() => performance.getEntriesByName('xform3d:first-answer').length)).toBe(1);
  await expect(output.locator('.math-error')).toHaveCount(planted.length);
  await expect(output.locator('.math-error').first()).toHaveText('This formula could not be drawn.');
  expect(await page.locator('img[src="planted.png"], [onclick]').count()).toBe(0);
  expect(await output.locator('script, maction, img').count()).toBe(0);
  expect(await page.title()).not.toMatch(/planted|^1$/);
  // The rest of the answer is drawn as before.
  expect(await output.locator('.math.display math').count()).toBeGreaterThan(20);
});

// A result copied as code keeps every digit of the f64 (the shortest decimal that reads back
// as the same number) unless "rounded" is ticked; LaTeX keeps the exact form.
test('a result copied as JSON, NumPy, MATLAB or CSV has full precision unless the student chose rounded', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('rotate', { exact: true });
  const copied = async () => {
    await calc.panel.getByTestId('result-main').getByRole('button', { name: 'Copy this result' }).click();
    return page.evaluate(() => navigator.clipboard.readText());
  };
  const bar = await conventionsBar(page);
  for (const format of ['json', 'numpy', 'matlab', 'csv']) {
    await bar.locator('#opt-copy').selectOption(format);
    expect(await copied(), format).toMatch(/0\.866025403784438[67]/);
  }
  await bar.locator('#opt-copy-rounded').check();
  const rounded = await copied();
  expect(rounded).toContain('0.866025');
  expect(rounded).not.toContain('0.8660254');
  await bar.locator('#opt-copy').selectOption('latex_bmatrix');
  expect(await copied()).toContain('\\frac{\\sqrt{3}}{2}');
});
