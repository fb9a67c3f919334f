// The quaternion half: conversions and algebra, with the lecture's formulas and its slips.
import { test, expect } from '@playwright/test';
import { Calculator, conventionsBar } from './pages/calculator.js';

test('axis (0, 0, 1) and 90° give q = [0, 0, sin 45°, cos 45°] and Rz(90°)', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'axis_angle');
  await calc.typeVector('axis', ['0', '0', '1']);
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.707107', '0.707107']);
  await expect(calc.result('rotation')).toHaveText(['0', '−1', '0', '1', '0', '0', '0', '0', '1']);
  await expect(calc.result('euler')).toHaveText(['90', '0', '0']);
});

test('a non-unit quaternion is normalised, and the step says so', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.typeVector('q', ['0', '0', '2', '2']);
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.707107', '0.707107']);
  await expect(calc.stepTitles().nth(1)).toHaveText('What the two matrix forms do with a non-unit q');
});

test('w-first display order on request', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await (await conventionsBar(page)).locator('#opt-order').selectOption('wxyz');
  await expect(calc.panel.locator('figure[data-key="quaternion"] th')).toHaveText(['w', 'x', 'y', 'z']);
  await expect(calc.result('quaternion')).toHaveText(['0.923381', '0.102598', '0.205196', '0.307794']);
});

test('w first on input too: a paste and an answer are read in the order of the switch', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await (await conventionsBar(page)).locator('#opt-order').selectOption('wxyz');
  // scipy's as_quat(scalar_first=True) for 45° about z: w first.
  await calc.paste('q_paste', 'array([0.92387953, 0.        , 0.        , 0.38268343])');
  await expect(calc.field('q.w')).toHaveValue('0.92387953');
  await expect(calc.field('q.z')).toHaveValue('0.38268343');
  await expect(calc.result('quaternion')).toHaveText(['0.92388', '0', '0', '0.382683']);
  const answer = calc.panel.getByTestId('answer');
  const verdict = calc.panel.getByTestId('verdict');
  await answer.fill('0.92388 0 0 0.382683');
  await expect(verdict).toContainText('Correct up to rounding');
  await answer.fill('0 0 0.382683 0.92388');
  await expect(verdict).toContainText('written w last');
  await answer.fill('0.92388 0 0 -0.382683');
  await expect(verdict).toContainText('conjugate');
  await calc.paste('q_paste', '1 2 3');
  await expect(calc.panel.getByTestId('paste-note')).toContainText('four numbers w, x, y, z');
});

test('gimbal lock is flagged and explained', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'euler');
  await calc.type('angles.0', '40');
  await calc.type('angles.1', '90');
  await calc.type('angles.2', '25');
  await expect(calc.panel.getByTestId('warnings')).toContainText('Gimbal lock: θ₂ is +90°');
  await expect(calc.result('euler')).toHaveText(['15', '90', '0']);
});

test('a mirror matrix is refused; a rounded one is accepted with a warning', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'matrix');
  await calc.paste('rows.0.1', '1');
  await calc.paste('rows.1.0', '1');
  await expect(calc.errorFor('rows')).toContainText('mirrors space');
  await calc.paste('rows.0.0', '0.866025');
  await calc.paste('rows.0.1', '-0.5');
  await calc.paste('rows.1.0', '0.5');
  await calc.paste('rows.1.1', '0.866025');
  await expect(calc.panel.getByTestId('warnings')).toContainText('nearest rotation was used');
  await expect(calc.errorFor('rows')).toBeEmpty();
});

test('the inverse divides by |q|², and says the slide is wrong for non-unit q', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('algebra');
  await calc.select('kind', 'inverse');
  await calc.typeVector('q', ['1', '2', '0', '2']);
  await expect(calc.result('inverse')).toHaveText(['−0.111111', '−0.222222', '0', '0.222222']);
  await expect(calc.stepTitles()).toContainText(["What the slide's formula would give"]);
  await calc.type('q.x', '0');
  await calc.type('q.y', '0');
  await calc.type('q.w', '0');
  await expect(calc.errorFor('q.w')).toContainText('no inverse');
});

test('the lecture product qq′ equals Hamilton q′·q', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('algebra');
  await calc.select('kind', 'lecture_product');
  await expect(calc.stepTitles()).toHaveText(["The lecture's product qq′", "It is Hamilton's q′·q"]);
  // Typed in the slide's order: q = (½, ½, ½, ½) first, q′ = 45° about z = (0, 0, s, c) second;
  // qq′ = Hamilton's q′·q = ½(c − s, c + s, c + s, c − s).
  await expect(calc.result('lecture_product')).toHaveText(['0.270599', '0.653282', '0.653282', '0.270599']);
});

test('vector onto vector: x onto (1, 1, 0) is 45° about z; opposite vectors are a half turn, said so; a zero vector is refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'vectors');
  await calc.typeVector('u', ['1', '0', '0']);
  await calc.typeVector('v', ['1', '1', '0']);
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.382683', '0.92388']);
  await expect(calc.result('rotation')).toHaveText(['0.707107', '−0.707107', '0', '0.707107', '0.707107', '0', '0', '0', '1']);
  await expect(calc.stepTitles()).toContainText(['Normalise u and v', 'The axis and the angle between u and v', 'Axis–angle → quaternion', 'Check: R·û = v̂']);
  await calc.typeVector('v', ['-3', '0', '0']);
  await expect(calc.output).toContainText('point in opposite directions');
  await expect(calc.result('quaternion')).toHaveText(['0', '1', '0', '0']);
  await calc.typeVector('u', ['0', '0', '0']);
  await expect(calc.panel.locator('[data-error-for="u"], [data-error-for="u.x"]').first()).toContainText('The vector u is the zero vector');
});

test('the mean of rotations: the sign each is typed with does not matter; bad rows and weights are refused by name and the last result stays', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('mean');
  // 0° and 90° about z, the second typed as −q: the mean is 45° about z, as SLERP's half-way point.
  await calc.paste('quats', '0 0 0 1\n0 0 -0.7071068 -0.7071068');
  await expect(calc.result('mean')).toHaveText(['0', '0', '0.382683', '0.92388']);
  await expect(calc.stepTitles()).toContainText(['The rotations as unit quaternions', 'Why the quaternions are not simply averaged', 'The matrix K = Σ wᵢ qᵢ qᵢᵀ', "The mean: K's eigenvector of the largest eigenvalue", 'Check: how far each rotation is from the mean']);
  await expect(calc.output).toContainText('point away from the first one');
  // Weighted 3 : 1 the mean leans to the first.
  await calc.type('weights', '3 1');
  await expect(calc.result('mean')).not.toHaveText(['0', '0', '0.382683', '0.92388']);
  await calc.type('weights', '3');
  await expect(calc.errorFor('weights')).toContainText('1 weights for 2 rows');
  await expect(calc.output).toHaveClass(/stale/);
  await calc.type('weights', '');
  await calc.paste('quats', '0 0 0 1\n0 0 1');
  await expect(calc.errorFor('quats')).toContainText('Row 2 has 3 entries but row 1 has 4');
  await calc.paste('quats', '0 0 1\n0 1 0');
  await expect(calc.errorFor('quats')).toContainText('Row 1 has 3 numbers; a quaternion has four (x, y, z, w)');
  await calc.paste('quats', '0 0 0 1\n1 0 0 0');
  await expect(calc.panel.getByTestId('warnings')).toContainText('no single mean');
});

test('align two sets of vectors: Rz(90°) recovered exactly, a mirror image gets the best rotation, one pair the shortest; mismatched rows are refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('align');
  await calc.paste('a', '0 1 0\n-1 0 0\n0 0 1\n-1 1 1');
  await calc.paste('b', '1 0 0\n0 1 0\n0 0 1\n1 1 1');
  await expect(calc.result('align')).toHaveText(['0', '0', '0.707107', '0.707107']);
  await expect(calc.result('rssd')).toHaveText('0');
  await expect(calc.stepTitles()).toContainText(['The pairs: aᵢ ≈ R bᵢ', 'The matrix B = Σ wᵢ aᵢ bᵢᵀ', "Davenport's matrix K", "The best rotation: K's eigenvector of the largest eigenvalue", 'How well it fits: the singular values and the RSSD', 'The sensitivity matrix']);
  // z mirrored: det B < 0, and the step says the reflection is not what is given.
  await calc.paste('a', '1 0 0\n0 1 0\n0 0 -1\n1 1 -1');
  await expect(calc.output).toContainText('det B < 0');
  await calc.paste('a', '0 0 2');
  await expect(calc.errorFor('b')).toContainText('1 vectors a but 4 vectors b');
  await expect(calc.output).toHaveClass(/stale/);
  await calc.paste('b', '1 0 0');
  await expect(calc.stepTitles()).toContainText(['One pair: the shortest rotation']);
  await expect(calc.result('align')).toHaveText(['0', '−0.707107', '0', '0.707107']);
});

test('a random rotation from a seed: the same seed gives the same rotation, a bad seed is refused by name', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'random');
  await calc.type('seed', '2026');
  await expect(calc.stepTitles()).toContainText(['Three uniform numbers from the seed', "Shoemake's uniform quaternion"]);
  await expect(calc.result('quaternion')).toHaveText(['−0.066856', '0.371047', '0.804083', '0.459679']);
  await calc.type('seed', '1.5');
  await expect(calc.errorFor('seed')).toContainText('whole number from 0 to 2⁵³');
  await expect(calc.output).toHaveClass(/stale/);
  await calc.type('seed', '2026');
  await expect(calc.result('quaternion')).toHaveText(['−0.066856', '0.371047', '0.804083', '0.459679']);
});
