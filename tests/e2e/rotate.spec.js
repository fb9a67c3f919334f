import { test, expect } from '@playwright/test';
import { Calculator, conventionsBar } from './pages/calculator.js';

test('shows Rz(30°) and the rotated point on load', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  expect(await calc.matrixShown()).toEqual([
    ['0.866025', '−0.5', '0', '0'],
    ['0.5', '0.866025', '0', '0'],
    ['0', '0', '1', '0'],
    ['0', '0', '0', '1'],
  ]);
  // (1, 2, 3): x' = cos30 − 2 sin30 = −0.133975, y' = sin30 + 2 cos30 = 2.232051
  await expect(calc.result('point.1')).toHaveText(['−0.133975', '2.232051', '3', '1']);
});

test('updates as the user types an angle and a point', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.type('angle', '90');
  await calc.setPoint(0, '1', '0', '0');
  await expect(calc.result('point.1')).toHaveText(['0', '1', '0', '1']);
  expect((await calc.matrixShown())[0]).toEqual(['0', '−1', '0', '0']);
  await calc.type('angle', '-45');
  await expect(calc.result('point.1')).toHaveText(['0.707107', '−0.707107', '0', '1']);
});

test('rotates about x and y as the lecture writes them', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.type('angle', '90');
  await calc.setPoint(0, '0', '1', '0');
  await calc.select('axis', 'x'); // y' = y cos θ − z sin θ, z' = y sin θ + z cos θ
  await expect(calc.result('point.1')).toHaveText(['0', '0', '1', '1']);
  await calc.type('points.0.y', '0');
  await calc.type('points.0.z', '1');
  await calc.select('axis', 'y'); // x' = x cos θ + z sin θ
  await expect(calc.result('point.1')).toHaveText(['1', '0', '0', '1']);
});

for (const [bad, cause] of [
  ['', 'empty'],
  ['abc', 'not a number'],
  ['1e999', 'too large'],
]) {
  test(`a pasted bad angle “${bad}” shows a message by the field and keeps the last result`, async ({ page }) => {
    const calc = new Calculator(page);
    await calc.open('rotate');
    const before = await calc.matrixShown();
    await calc.paste('angle', bad); // one edit: the last good result is the 30° one
    await expect(calc.errorFor('angle')).toContainText(cause);
    await expect(calc.field('angle')).toHaveAttribute('aria-invalid', 'true');
    await expect(calc.output).toHaveClass(/stale/);
    expect(await calc.matrixShown()).toEqual(before);
    await calc.type('angle', '30');
    await expect(calc.errorFor('angle')).toBeEmpty();
    await expect(calc.output).not.toHaveClass(/stale/);
  });
}

test('a bad point coordinate is reported next to that coordinate', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.type('points.0.y', 'two');
  await expect(calc.errorFor('points.0.y')).toContainText('not a number');
  await expect(calc.errorFor('angle')).toBeEmpty();
  await expect(calc.result('point.1')).toHaveText(['−0.133975', '2.232051', '3', '1']);
});

test('shows the derivation steps with typeset mathematics', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await expect(calc.stepTitles()).toHaveText([
    'The angle', 'The rotation matrix Rz(θ)', 'Check: R⁻¹(θ) = R(−θ) = Rᵀ(θ)', 'Apply the matrix to the points',
    'Point 1: each row times the column',
  ]);
  await expect(calc.panel.locator('.steps math').first()).toBeVisible();
});

test('radians when the conventions bar says so', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await (await conventionsBar(page)).locator('#opt-unit').selectOption('rad');
  await calc.type('angle', '3.141592653589793');
  await expect(calc.result('point.1')).toHaveText(['−1', '−2', '3', '1']);
  await expect(calc.panel.locator('.unit').first()).toHaveText('(radians)');
});

test('loads every panel with no console error and no CSP violation', async ({ page }) => {
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  const calc = new Calculator(page);
  await calc.open('rotate');
  for (const tab of await page.locator('nav .tab').all()) {
    await tab.click();
    await expect(page.locator('section.panel:not([hidden])').getByTestId('result-main')).toBeVisible();
  }
  expect(problems).toEqual([]);
});
