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
  expect((await calc.matrixShown())[0]).toEqual(['0.555556', '−0.466239', '0.688461', '−0.688461']);
});

test('P1 = P2 is explained under both points, moving no field', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('arbitrary_axis');
  await calc.typeVector('p2', ['1', '2', '3']);
  // Under both points (the message is about the two of them), and every coordinate marked.
  for (const p of ['p1', 'p2']) {
    await expect(calc.errorFor(p)).toHaveText('P1 and P2 are the same point, so they define no axis');
    await expect(calc.field(`${p}.y`)).toHaveAttribute('aria-invalid', 'true');
  }
  // The fields stay where they were: the message widens none of them.
  const row = async () => Promise.all(['p2.x', 'p2.y', 'p2.z'].map(async (f) => calc.field(f).boundingBox()));
  const one = (boxes) => Math.max(...boxes.map((b) => Math.abs(b.y - boxes[0].y))) < 1;
  const before = await row();
  expect(one(before), 'the three fields in one row').toBe(true);
  // A long error under one field leaves its neighbours in their row, where they were.
  await calc.type('p2.x', '2*/');
  await expect(calc.errorFor('p2.x')).not.toBeEmpty();
  const after = await row();
  expect(one(after), 'still one row').toBe(true);
  expect(after.map((b) => b.x)).toEqual(before.map((b) => b.x));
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
