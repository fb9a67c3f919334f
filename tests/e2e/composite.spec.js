// Chains, inverses and decompositions.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('a chain multiplies right to left and shows each partial product', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('chain');
  // T(2, −1, 3), then Rz(30°), then S(2, 0.5, 1).
  expect((await calc.matrixShown())[0]).toEqual(['1.732051', '−1', '0', '4.464102']);
  await expect(calc.panel.locator('.steps summary').nth(1)).toHaveText('Multiply, one transformation at a time');
  await calc.panel.getByRole('button', { name: 'Remove item 3' }).click();
  expect((await calc.matrixShown())[0]).toEqual(['0.866025', '−0.5', '0', '2.232051']);
  await calc.panel.getByRole('button', { name: 'Move item 2 up' }).click();
  // Now Rz first, then T: the translation is no longer turned.
  expect((await calc.matrixShown())[0]).toEqual(['0.866025', '−0.5', '0', '2']);
});

test('an error inside a chain is shown at that item\'s field', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('chain');
  await calc.paste('items.1.angle', 'x');
  await expect(calc.errorFor('items.1.angle')).toContainText('Transformation 2');
});

test('the inverse of a rigid motion uses the transpose; a singular matrix is refused', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('inverse');
  await expect(calc.stepTitles()).toContainText(['A rigid motion: invert in closed form']);
  await calc.panel.locator('[data-op-select="of"]').selectOption('matrix');
  await calc.paste('of.rows.1.1', '0');
  await expect(calc.errorFor('of')).toContainText('singular');
});

test('decomposition recovers scale and shear and recomposes', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('decompose');
  await expect(calc.stepTitles()).toContainText(['Check: T·R·H·S = M']);
  await calc.paste('of.rows.3.2', '0.5');
  await expect(calc.errorFor('of')).toContainText('projective, not affine');
});
