// The interpolation panel: keyframes, the t slider, the steps at t and the three curves.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('opens on four Euler keyframes with the three curves drawn', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  for (const key of ['angle', 'speed']) {
    await expect(calc.panel.getByTestId(`chart-${key}`).locator('path.curve')).toHaveCount(3);
  }
  await expect(calc.stepTitles()).toHaveText(['Keyframes → quaternions', 'The shortest path', 'LERP', 'SLERP', 'SQUAD', 'Back to Euler angles']);
});

test('half way between yaw 0° and 90° is yaw 45° by SLERP', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  for (let i = 0; i < 2; i++) await calc.panel.getByRole('button', { name: 'Remove keyframe 3' }).click();
  await calc.type('t', '0.5');
  await expect(calc.result('euler.slerp')).toHaveText(['45', '0', '0']);
  await expect(calc.result('euler.squad')).toHaveText(['45', '0', '0']);
});

test('the slider scrubs t and moves the marker', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  const marker = calc.panel.getByTestId('chart-angle').locator('line.marker');
  const before = await marker.getAttribute('x1');
  await calc.panel.getByLabel('t slider').fill('0.9');
  await expect(calc.field('t')).toHaveValue('0.9');
  await expect(marker).not.toHaveAttribute('x1', before);
});

test('the slider follows a typed t, a fraction as much as a decimal', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  const slider = calc.panel.getByLabel('t slider');
  const marker = calc.panel.getByTestId('chart-angle').locator('line.marker');
  for (const [typed, at] of [['1/3', 1 / 3], ['2/3', 2 / 3], ['0.25', 0.25]]) {
    await calc.type('t', typed);
    await expect.poll(async () => Math.abs(Number(await slider.inputValue()) - at), typed).toBeLessThan(0.006);
  }
  // The charts' marker is where t is, not at 0.
  const x = Number(await marker.getAttribute('x1'));
  await calc.type('t', '2/3');
  await expect.poll(async () => Number(await marker.getAttribute('x1'))).toBeGreaterThan(x);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 375, height: 812 }, isMobile: true, hasTouch: true });
  test('while t is typed, the row of keys covers neither the field nor the result', async ({ page }) => {
    const calc = new Calculator(page);
    await calc.open('interpolate');
    await calc.field('t').focus();
    const keys = page.locator('#keys-row');
    await expect(keys).toBeVisible();
    await calc.type('t', '1/3');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const top = (await keys.boundingBox()).y;
    const field = await calc.field('t').boundingBox();
    const result = await calc.panel.getByTestId('result-main').boundingBox();
    expect(field.y + field.height).toBeLessThanOrEqual(top);
    expect(result.y).toBeGreaterThanOrEqual(0);
    expect(result.y + Math.min(result.height, 40), 'the result\'s first rows above the keys').toBeLessThanOrEqual(top);
  });
});

test('t outside [0, 1] is refused with the rule, and the last result stays', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  await calc.paste('t', '1.5');
  await expect(calc.errorFor('t')).toContainText('outside [0, 1]');
  await expect(calc.output).toHaveClass(/stale/);
});

test('the 3D view shows the paths on the sphere and follows the t slider', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  const view = calc.panel.getByTestId('view3d');
  await view.getByRole('button', { name: 'Show in 3D' }).click();
  // Debian's headless Chromium gives WebGL 2 (also with --disable-gpu): a view that cannot
  // start is a failure, not a skipped check.
  await expect(view.locator('.hint')).toHaveText(/paths of the z axis tip/);
  await expect(view.locator('canvas')).toBeVisible();
  const box = await view.locator('canvas').boundingBox();
  expect(box.width).toBeGreaterThan(100);
  await calc.panel.getByLabel('t slider').fill('0.8');
  await expect(calc.field('t')).toHaveValue('0.8');
  await expect(calc.panel.getByTestId('output')).not.toHaveClass(/stale/);
});

test('the long way from z 0° to z 360° turns about z: 90° at t = ¼, LERP refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  // The lecture example: two axis–angle keyframes about z, 0° and 360°, shortest path off, t = ¼.
  await calc.panel.getByTestId('preset').selectOption('3');
  await expect(calc.output).not.toHaveClass(/stale/);
  // q_slerp = (0, 0, sin 45°, cos 45°): 90° about z, a unit quaternion.
  await expect(calc.result('q.slerp')).toHaveText(['0', '0', '0.707107', '0.707107']);
  await expect(calc.panel.getByTestId('warnings')).toContainText('opposite quaternions');
  await expect(calc.panel).not.toContainText('NaN');
});

test('key times (scipy Slerp): t is a time, the slider spans the key times, the speed jumps where the spacing changes; bad times are refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('interpolate');
  await calc.panel.getByTestId('preset').selectOption({ label: 'Key times 0, 1, 4 s (scipy Slerp): z 0° → 90° in 1 s, → 180° in 3 s' });
  await expect(calc.field('times')).toHaveValue('0, 1, 4');
  // t = 2.5 s: 90° + 90°·1.5/3 = 135° about z.
  await expect(calc.result('euler.slerp')).toHaveText(['135', '0', '0']);
  await expect(calc.stepTitles()).toContainText(['Key times: which segment, and how far into it']);
  const slider = calc.panel.getByLabel('t slider');
  await expect(slider).toHaveAttribute('max', '4');
  await slider.fill('1');
  await expect(calc.field('t')).toHaveValue('1');
  await expect(calc.result('euler.slerp')).toHaveText(['90', '0', '0']);
  // The chart's time axis ends at 4 s.
  await expect(calc.panel.getByTestId('chart-speed').locator('text.tick').last()).toHaveText('4');
  await calc.type('times', '0, 2, 1');
  await expect(calc.errorFor('times')).toContainText('Key time 3 is not after key time 2');
  await expect(calc.output).toHaveClass(/stale/);
  await calc.type('times', '0, 1, 4');
  await calc.type('t', '5');
  await expect(calc.errorFor('t')).toContainText('outside the key times [0, 4]');
});
