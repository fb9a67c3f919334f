// Euler angles, pivot, the 7-matrix method and Rodrigues.
import { test, expect } from '@playwright/test';
import { Calculator } from './pages/calculator.js';

test('the lecture\'s Rz·Ry·Rx by default, and another sequence on request', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('euler');
  // ZYX (θz, θy, θx) = (30°, 45°, 60°): first row cz·cy, cz·sy·sx − sz·cx, cz·sy·cx + sz·sx
  // = 0.612372, 0.530330 − 0.25, 0.306186 + 0.433013.
  expect((await calc.matrixShown())[0]).toEqual(['0.612372', '0.28033', '0.739199', '0']);
  await expect(calc.stepTitles().first()).toHaveText('The convention: ZYX intrinsic');
  await calc.type('sequence', 'xyz');
  await expect(calc.stepTitles().first()).toHaveText('The convention: xyz extrinsic');
  await calc.paste('sequence', 'ZZY');
  await expect(calc.errorFor('sequence')).toContainText('same axis');
});

test('rotation about the pivot (1, 1) by 90°', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('pivot');
  await calc.setPoint(0, '2', '1', '0');
  await expect(calc.result('point.1')).toHaveText(['1', '2', '0', '1']);
  await expect(calc.stepTitles()).toContainText(["The lecture's closed form (z axis)"]);
});

test('the 7-matrix method shows every factor and agrees with Rodrigues', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis');
  await expect(calc.stepTitles()).toHaveText([
    'The axis vector u = P2 − P1',
    'Normalise: v and its direction cosines',
    "d, the length of v's projection on the yz-plane",
    'Rx(θx): turn v about x into the xz-plane',
    'Ry(θy): turn v about y onto the z axis',
    'Rz(θ): the rotation itself, about the aligned axis',
    'Undo the alignment and the translation',
    'Multiply the seven matrices, right to left',
    "Check against Rodrigues' formula",
    'Apply the matrix to the points',
    'Point 1: each row times the column',
  ]);
  // P1 is on the axis, so it does not move.
  await expect(calc.result('point.1')).toHaveText(['1', '2', '3', '1']);
  expect((await calc.matrixShown())[0]).toEqual(['0.555556', '-0.466239', '0.688461', '-0.688461']);
});

test('P1 = P2 is explained next to P2', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis');
  await calc.typeVector('p2', ['1', '2', '3']);
  await expect(calc.errorFor('p2.x')).toHaveText('P1 and P2 are the same point, so they define no axis');
});

test('Rodrigues: 120° about (1, 1, 1) permutes the axes', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rodrigues');
  // The points list (1, 2, 3) by the matrix, and by the vector-component form in the steps.
  await expect(calc.result('point.1')).toHaveText(['3', '1', '2', '1']);
  await expect(calc.stepTitles()).toContainText(['The vector-component form (point 1)']);
  expect(await calc.matrixShown()).toEqual([['0', '0', '1', '0'], ['1', '0', '0', '0'], ['0', '1', '0', '0'], ['0', '0', '0', '1']]);
});

test('the Euler panel reproduces its rotation in scipy, glam and three.js', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('euler');
  const box = calc.panel.getByTestId('snippets');
  await box.locator('summary').click();
  await expect(box.locator('pre').first()).toContainText("Rotation.from_euler('ZYX', [30, 45, 60], degrees=True)");
  await expect(box.locator('pre').nth(2)).toContainText("'ZYX'");
});
