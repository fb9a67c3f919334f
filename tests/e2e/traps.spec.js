// The homework traps of issue "Homework flow without traps": each types what a student would type
// and reads the answer off the page.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('degree mode: asin(0.5) as an angle is 30°, and the field says how it was read', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.select('axis', 'z');
  await calc.type('angle', 'asin(0.5)');
  await expect(calc.panel.locator('[data-reading-for="angle"]')).toHaveText('= 30°');
  // Rz(30°): cos 30° = 0.866025 in the corner.
  await expect(calc.matrix.locator('tr').first().locator('td').first()).toHaveText('0.866025');
  await calc.type('angle', 'atan2(1, 1)');
  await expect(calc.panel.locator('[data-reading-for="angle"]')).toHaveText('= 45°');
  await calc.type('angle', 'pi/6 rad');
  await expect(calc.panel.locator('[data-reading-for="angle"]')).toHaveText('= 30°');
  await calc.type('angle', '30');
  await expect(calc.panel.locator('[data-reading-for="angle"]')).toHaveCount(0);
  // sin(pi/6) in degree mode would be the sine of 0.52°: refused with both ways out.
  await calc.type('angle', 'asin(sin(pi/6))');
  await expect(calc.errorFor('angle')).toContainText('sin(pi/6 rad)');
});

test('degree mode: cos(30) in a matrix cell is cos 30°', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'matrix');
  await calc.type('rows.0.0', 'cos(30)');
  await calc.type('rows.0.1', '-sin(30)');
  await calc.type('rows.1.0', 'sin(30)');
  await calc.type('rows.1.1', 'cos(30)');
  // Rz(30°) is the quaternion (0, 0, sin 15°, cos 15°).
  await expect(calc.result('q')).toHaveText(['0', '0', '0.258819', '0.965926']);
  await expect(calc.panel.locator('[data-reading-for="rows.0.0"]')).toHaveText('row 1, column 1: cos(30) = 0.866025');
  // In radian mode the same cell is cos(30 rad).
  await page.locator('#opt-unit').selectOption('rad');
  await expect(calc.panel.locator('[data-reading-for="rows.0.0"]')).toHaveText('row 1, column 1: cos(30) = 0.154251');
});

test('degree mode: the answer checker reads sin(45) as sin 45° and calls it correct', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.select('axis', 'z');
  await calc.type('angle', '45');
  await calc.panel.getByTestId('answer').fill('[cos(45) -sin(45) 0 0; sin(45) cos(45) 0 0; 0 0 1 0; 0 0 0 1]');
  await expect(calc.panel.getByTestId('verdict')).toContainText('Correct');
});

test('operands in reading order: p·q with p = (1, 2, 3, 4) typed first is (24, 48, 48, −6)', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('algebra');
  await calc.select('kind', 'product');
  // The first quaternion on the page is the left factor, labelled so.
  const legends = calc.panel.locator('fieldset.quat4 legend');
  await expect(legends).toHaveText(['p (left factor of p·q) (x, y, z, w)', 'q (right factor of p·q) (x, y, z, w)']);
  const first = calc.panel.locator('fieldset.quat4').first().locator('input');
  const second = calc.panel.locator('fieldset.quat4').nth(1).locator('input');
  for (const [i, v] of ['1', '2', '3', '4'].entries()) await first.nth(i).fill(v);
  for (const [i, v] of ['5', '6', '7', '8'].entries()) await second.nth(i).fill(v);
  await expect(calc.result('pq')).toHaveText(['24', '48', '48', '-6']);
  // The bar's switch changes the computation: the lecture's qq′ of the same two typed factors is
  // Hamilton's q′·q = (5, 6, 7, 8)·(1, 2, 3, 4) = (32, 32, 56, −6).
  await page.locator('#opt-product').selectOption('lecture');
  await expect(legends).toHaveText(['q (first factor of qq′) (x, y, z, w)', 'q′ (second factor of qq′) (x, y, z, w)']);
  await expect(calc.result("qq'")).toHaveText(['32', '32', '56', '-6']);
});
