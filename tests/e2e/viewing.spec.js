// Viewing, right after the lecture: the look-at view matrix (gluLookAt), step by step.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('look-at: the camera on +z looking at the origin is T(0, 0, −5); an up along the view is refused by name, and the last result stays', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('look_at');
  await calc.typeVector('eye', ['0', '0', '5']);
  await expect(calc.matrix.locator('td')).toHaveText(['1', '0', '0', '0', '0', '1', '0', '0', '0', '0', '1', '−5', '0', '0', '0', '1']);
  await expect(calc.stepTitles()).toContainText(['Forward: from the eye to the target', 'Right: f × up', 'True up: s × f', 'The view matrix V']);
  // The point (1, 2, 3) in camera coordinates.
  await expect(calc.result('point.1')).toHaveText(['1', '2', '−2', '1']);
  await calc.typeVector('up', ['0', '0', '1']);
  await expect(calc.panel.locator('[data-error-for="up.x"]')).toContainText('parallel to the direction of view');
  await expect(calc.output).toHaveClass(/stale/);
  await expect(calc.matrix.locator('td').nth(11)).toHaveText('−5');
});

test('projection: 90° perspective, near 1, far 10, as OpenGL and with depth in [0, 1]; the point is divided by w; near 0 is refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('projection');
  await expect(calc.matrix.locator('td')).toHaveText(['1', '0', '0', '0', '0', '1', '0', '0', '0', '0', '−1.222222', '−2.222222', '0', '0', '−1', '0']);
  await expect(calc.stepTitles()).toContainText(['The near plane from the field of view', 'The perspective matrix P (glFrustum)', 'Check: the near and far planes, divided by w', 'Divide by w′: the points in space']);
  // The panel's point (1, 2, 3) is behind the camera: w′ = −3, and the step says what that means.
  await expect(calc.output).toContainText('Point 1 has w′ < 0: it is behind the camera');
  await expect(calc.result('divided.1')).toHaveText(['−0.333333', '−0.666667', '1.962963']);
  // (2, 2, −2): w′ = 2, in front of the camera, inside the view volume.
  await calc.setPoint(0, '2', '2', '-2');
  await expect(calc.result('divided.1')).toHaveText(['1', '1', '0.111111']);
  await expect(calc.output).not.toContainText('behind the camera');
  await calc.select('depth', 'zero');
  await expect(calc.matrix.locator('td').nth(10)).toHaveText('−1.111111');
  await expect(calc.matrix.locator('td').nth(11)).toHaveText('−1.111111');
  await expect(calc.panel.locator('.result-conventions')).toContainText('z lies in [0, 1]');
  await calc.type('near', '0');
  await expect(calc.panel.locator('[data-error-for="near"]')).toContainText('near must be positive');
});
