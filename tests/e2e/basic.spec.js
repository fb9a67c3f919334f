// Translation, scale and shear panels, with the lecture's inputs.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('translation T(d) moves the point by d', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('translate');
  expect((await calc.matrixShown()).map((r) => r[3])).toEqual(['2', '−1', '3', '1']);
  await expect(calc.result('point.1')).toHaveText(['3', '1', '6', '1']);
  await calc.type('d.y', '0.5');
  await expect(calc.result('point.1')).toHaveText(['3', '2.5', '6', '1']);
});

test('scale about a fixed point keeps that point', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('scale');
  await calc.select('about', 'fixed');
  await calc.setPoint(0, '1', '1', '0');
  await expect(calc.result('point.1')).toHaveText(['1', '1', '0', '1']);
  expect((await calc.matrixShown())[0]).toEqual(['2', '0', '0', '−1']);
});

test('a zero scale factor is refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('scale');
  await calc.paste('s.y', '0');
  await expect(calc.errorFor('s.y')).toContainText('sy is 0');
});

test('shear Hxy(45°) puts cot 45° = 1 in row x, column y; 0° is refused', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('shear');
  await calc.type('value', '45');
  expect((await calc.matrixShown())[0]).toEqual(['1', '1', '0', '0']);
  await calc.paste('value', '0');
  await expect(calc.errorFor('value')).toContainText('cot θ is undefined');
  await calc.select('plane', 'zy');
  await calc.type('value', '90');
  expect(await calc.matrixShown()).toEqual([['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '1', '0'], ['0', '0', '0', '1']]);
});
