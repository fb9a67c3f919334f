// Numbers in and out: expressions, exact values, pasted matrices, copying, checking answers.
import { test, expect } from '@playwright/test';
import { Calculator, conventionsBar } from './pages/calculator.js';
import schema from '../../web/src/schema.json' with { type: 'json' };

test('exact values are shown by default', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate', { exact: true });
  expect((await calc.matrixShown())[0]).toEqual(['√3/2', '−1/2', '0', '0']);
});

test('an angle typed as an expression, with its own unit', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.paste('angle', 'pi/2 rad');
  expect((await calc.matrixShown())[0]).toEqual(['0', '−1', '0', '0']);
  await calc.paste('angle', '2 * (3 + 4');
  await expect(calc.errorFor('angle')).toContainText('at column 11');
});

test('a pasted MATLAB matrix is read and its format named', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('inverse');
  await calc.panel.locator('[data-op-select="of"]').selectOption('matrix');
  await calc.paste('of.paste', '[2 0 0 1; 0 2 0 2; 0 0 2 3; 0 0 0 1]');
  // The paste fills the grid (so the grid shows what is computed) and says what it read.
  await expect(calc.panel.getByTestId('paste-note')).toHaveText('Read as a MATLAB matrix (4×4) and filled in above.');
  await expect(calc.field('of.rows.0.3')).toHaveValue('1');
  await expect(calc.field('of.paste')).toHaveValue('');
  await expect.poll(async () => (await calc.matrixShown())[0]).toEqual(['0.5', '0', '0', '−0.5']);
  // Later edits of the grid count.
  await calc.type('of.rows.0.0', '4');
  await expect.poll(async () => (await calc.matrixShown())[0]).toEqual(['0.25', '0', '0', '−0.25']);
});

test('copy puts the result on the clipboard in the chosen format, and remembers it', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('rotate', { exact: true });
  await (await conventionsBar(page)).locator('#opt-copy').selectOption('matlab');
  await calc.panel.locator('figure[data-testid="result-main"] button.copy').click();
  // Code gets every digit of the f64 (the Decimals setting rounds only what is shown).
  const full = /\[0\.866025403784438[67] -0\.5 0 0; 0\.5 0\.866025403784438[67] 0 0;/;
  await expect(page.getByTestId('copied')).toContainText(full);
  expect(await page.evaluate(() => navigator.clipboard.readText())).toMatch(full);
  await (await conventionsBar(page)).locator('#opt-copy').selectOption('latex_bmatrix');
  await calc.panel.locator('figure[data-testid="result-main"] button.copy').click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toContain('\\frac{\\sqrt{3}}{2} & -\\frac{1}{2}');
  await page.reload();
  await expect((await conventionsBar(page)).locator('#opt-copy')).toHaveValue('latex_bmatrix');
});

test('the answer checker says correct, rounded, or names the mistake', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  const answer = calc.panel.getByTestId('answer');
  const verdict = calc.panel.getByTestId('verdict');
  await answer.fill('[√3/2 -1/2 0; 1/2 √3/2 0; 0 0 1]');
  await expect(verdict).toHaveText(/^Correct\./);
  await answer.fill('0.866 -0.5 0\n0.5 0.866 0\n0 0 1');
  await expect(verdict).toContainText('Correct up to rounding to 3 decimals');
  await answer.fill('[[0.866, 0.5, 0], [-0.5, 0.866, 0], [0, 0, 1]]');
  await expect(verdict).toContainText('transposed');
  await expect(verdict).toContainText('nested list (JSON, Python)');
});

test('points can be pasted in any format', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('translate');
  await calc.panel.getByTestId('points-paste').fill('[[0, 0, 0], [1, 1, 1]]');
  await expect(calc.result('point.2')).toHaveText(['3', '0', '4', '1']);
  await expect(calc.panel.locator('.points .hint[role="status"]')).toContainText('Read 2 point(s)');
});

test('a 1 MB paste is refused with a message, and the page stays alive', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'matrix');
  await calc.paste('paste', '1 '.repeat(500_000));
  // The core's cap, as the schema states it (200,000 bytes).
  await expect(calc.errorFor('paste')).toContainText(`at most ${schema.limits.paste_bytes} are read`);
  await calc.paste('paste', '');
  await expect(calc.output).not.toHaveClass(/stale/);
});
