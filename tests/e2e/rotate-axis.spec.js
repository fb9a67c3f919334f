import { test, expect } from '@playwright/test';
import { RotateAxisPanel } from './pages/rotate-axis.js';

test('shows Rz(30°) and the rotated point on load', async ({ page }) => {
  const panel = new RotateAxisPanel(page);
  await panel.open();
  expect(await panel.matrixShown()).toEqual([
    ['0.866025', '-0.5', '0', '0'],
    ['0.5', '0.866025', '0', '0'],
    ['0', '0', '1', '0'],
    ['0', '0', '0', '1'],
  ]);
  // (1, 2, 3): x' = cos30 − 2 sin30 = −0.133975, y' = sin30 + 2 cos30 = 2.232051
  expect(await panel.pointShown()).toEqual(['-0.133975', '2.232051', '3', '1']);
});

test('updates as the user types an angle and a point', async ({ page }) => {
  const panel = new RotateAxisPanel(page);
  await panel.open();
  await panel.setAngle('90');
  await panel.setPoint('1', '0', '0');
  await expect(panel.pointOut.locator('td')).toHaveText(['0', '1', '0', '1']);
  expect((await panel.matrixShown())[0]).toEqual(['0', '-1', '0', '0']);
  await panel.setAngle('-45');
  await expect(panel.pointOut.locator('td')).toHaveText(['0.707107', '-0.707107', '0', '1']);
});

test('rotates about x and y as the lecture writes them', async ({ page }) => {
  const panel = new RotateAxisPanel(page);
  await panel.open();
  await panel.setAngle('90');
  await panel.setPoint('0', '1', '0');
  await panel.chooseAxis('x'); // y' = y cos θ − z sin θ, z' = y sin θ + z cos θ
  await expect(panel.pointOut.locator('td')).toHaveText(['0', '0', '1', '1']);
  await panel.setPoint('0', '0', '1');
  await panel.chooseAxis('y'); // x' = x cos θ + z sin θ
  await expect(panel.pointOut.locator('td')).toHaveText(['1', '0', '0', '1']);
});

for (const [bad, cause] of [
  ['', 'empty'],
  ['abc', 'not a number'],
  ['1e999', 'too large'],
]) {
  test(`a pasted bad angle “${bad}” shows a message by the field and keeps the last result`, async ({ page }) => {
    const panel = new RotateAxisPanel(page);
    await panel.open();
    const before = await panel.matrixShown();
    await panel.angle.fill(bad); // one edit, as a paste: the last good result is the 30° one
    await expect(panel.errorFor('angle')).toContainText(cause);
    await expect(panel.angle).toHaveAttribute('aria-invalid', 'true');
    await expect(panel.output).toHaveClass(/stale/);
    expect(await panel.matrixShown()).toEqual(before);
    await panel.setAngle('30');
    await expect(panel.errorFor('angle')).toBeEmpty();
    await expect(panel.output).not.toHaveClass(/stale/);
  });
}

test('a bad point coordinate is reported next to that coordinate', async ({ page }) => {
  const panel = new RotateAxisPanel(page);
  await panel.open();
  await panel.type(panel.point[1], 'two');
  await expect(panel.errorFor('point.y')).toContainText('not a number');
  await expect(panel.errorFor('angle')).toBeEmpty();
  await expect(panel.pointOut.locator('td')).toHaveText(['-0.133975', '2.232051', '3', '1']);
});

test('shows the derivation steps with typeset mathematics', async ({ page }) => {
  const panel = new RotateAxisPanel(page);
  await panel.open();
  const steps = page.getByTestId('steps').locator('summary');
  await expect(steps).toHaveText(['Angle in radians', 'The rotation matrix Rz(θ)', 'Rotate the point']);
  await expect(page.locator('.steps math').first()).toBeVisible();
});

test('loads with no console error and no CSP violation', async ({ page }) => {
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  const panel = new RotateAxisPanel(page);
  await panel.open();
  await panel.setAngle('45');
  await expect(panel.pointOut.locator('td').first()).toHaveText('-0.707107');
  expect(problems).toEqual([]);
});
