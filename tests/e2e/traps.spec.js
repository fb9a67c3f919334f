// The homework traps of issue "Homework flow without traps": each types what a student would type
// and reads the answer off the page.
import { test, expect } from '@playwright/test';
import { Calculator, conventionsBar } from './pages/calculator.js';
import { EULER_ALIASES } from '../../web/src/operations.js';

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
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.258819', '0.965926']);
  await expect(calc.panel.locator('[data-reading-for="rows.0.0"]')).toHaveText('row 1, column 1: cos(30) = 0.866025');
  // In radian mode the same cell is cos(30 rad).
  await (await conventionsBar(page)).locator('#opt-unit').selectOption('rad');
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
  await expect(calc.result('product')).toHaveText(['24', '48', '48', '−6']);
  // The bar's switch changes the computation: the lecture's qq′ of the same two typed factors is
  // Hamilton's q′·q = (5, 6, 7, 8)·(1, 2, 3, 4) = (32, 32, 56, −6).
  await (await conventionsBar(page)).locator('#opt-product').selectOption('lecture');
  await expect(legends).toHaveText(['q (first factor of qq′) (x, y, z, w)', 'q′ (second factor of qq′) (x, y, z, w)']);
  await expect(calc.result('lecture_product')).toHaveText(['32', '32', '56', '−6']);
});

test('copy that pastes back: an exact plain-text matrix pasted into another panel fills its grid', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('rotate', { exact: true });
  await calc.select('axis', 'z');
  await calc.type('angle', '45');
  await (await conventionsBar(page)).locator('#opt-copy').selectOption('plain');
  await calc.panel.locator('figure[data-testid="result-main"] button.copy').click();
  const text = await page.evaluate(() => navigator.clipboard.readText());
  expect(text.split('\n')[0].trim().split(/\s+/)).toEqual(['√2/2', '-√2/2', '0', '0']);
  await page.locator('nav .tab[data-panel="inverse"]').click();
  const inv = new Calculator(page);
  inv.panel = page.locator('#panel-inverse');
  await inv.panel.locator('[data-op-select="of"]').selectOption('matrix');
  await inv.paste('of.paste', text);
  await expect(inv.field('of.rows.0.1')).toHaveValue('-√2/2');
  // The inverse of Rz(45°) is Rz(−45°).
  await expect.poll(async () => (await inv.matrixShown())[0]).toEqual(['√2/2', '√2/2', '0', '0']);
});

test('paste as people paste: NumPy print, scipy as_quat, sympy Matrix', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'matrix');
  await calc.paste('paste', '[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]');
  await expect(calc.panel.getByTestId('paste-note')).toHaveText('Read as a NumPy array (3×3) and filled in above.');
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.707107', '0.707107']);
  await calc.paste('paste', 'Matrix([\n[sqrt(3)/2, -1/2, 0],\n[1/2, sqrt(3)/2, 0],\n[0, 0, 1]])');
  await expect(calc.field('rows.0.0')).toHaveValue('sqrt(3)/2');
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.258819', '0.965926']);
  await calc.select('from', 'quaternion');
  await calc.paste('q_paste', 'array([0.        , 0.        , 0.38268343, 0.92387953])');
  await expect(calc.field('q.z')).toHaveValue('0.38268343');
  await expect(calc.result('quaternion')).toHaveText(['0', '0', '0.382683', '0.92388']);
  // A paste that cannot be read names the format it tried and the place.
  await calc.select('from', 'matrix');
  await calc.paste('paste', 'tensor([[1, 0, 0], [0, 1, 0], [0, 0, x]])');
  await expect(calc.errorFor('paste')).toContainText('row 3, column 3');
  await expect(calc.errorFor('paste')).toContainText('PyTorch tensor');
});

test('a scalar copies as a scalar, in the Decimals setting', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('algebra', { exact: true });
  await calc.select('kind', 'dot');
  for (const [i, v] of ['0.5', '0', '0', '0'].entries()) await calc.field(`q.${'xyzw'[i]}`).fill(v);
  await (await conventionsBar(page)).locator('#opt-copy').selectOption('latex_bmatrix');
  await calc.panel.locator('figure[data-testid="result-main"] button.copy').click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe('\\frac{1}{4}');
  await (await conventionsBar(page)).locator('#opt-exact').setChecked(false);
  await (await conventionsBar(page)).locator('#opt-precision').fill('3');
  await (await conventionsBar(page)).locator('#opt-precision').dispatchEvent('change');
  await calc.panel.locator('figure[data-testid="result-main"] button.copy').click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe('0.25');
});

test('the Euler sequence says what it means as it is typed; spaces, dashes and ypr are read', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('euler');
  const reading = calc.panel.locator('[data-reading-for="sequence"]');
  await expect(reading).toContainText('ZYX = intrinsic Z, then the new Y, then the newest X');
  await calc.type('sequence', 'z y x');
  await expect(reading).toContainText('zyx = extrinsic z, then y, then x (fixed axes) = intrinsic X, then the new Y, then the newest Z');
  await calc.type('sequence', 'ypr');
  await expect(reading).toContainText('yaw (θz), pitch (θy), roll (θx)');
  await expect(calc.panel.locator('fieldset.vec3 label').first()).toContainText('θz (1st, about Z)');
  await calc.type('sequence', 'Z Y X');
  await expect(calc.errorFor('sequence')).toHaveText('');
});

// The words for a sequence are the core's (rotations/euler.rs ALIASES, through the schema): the
// page names the angles from the same table, for every word the core reads.
test('every word the core reads as an Euler sequence names the angles by their axes', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('euler');
  expect(EULER_ALIASES.size).toBeGreaterThanOrEqual(6);
  for (const [word, letters] of EULER_ALIASES) {
    await calc.type('sequence', word);
    await expect(calc.errorFor('sequence')).toHaveText('');
    await expect(calc.panel.locator('fieldset.vec3 label').first()).toContainText(`θ${letters[0].toLowerCase()} (1st, about ${letters[0]})`);
  }
});

test('state that is kept: permalink leaves the bar once applied, settings saved, reset undoable', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const calc = new Calculator(page);
  await calc.open('algebra');
  await (await conventionsBar(page)).locator('#opt-product').selectOption('lecture');
  await (await conventionsBar(page)).locator('#permalink').click();
  await expect((await conventionsBar(page)).locator('#permalink')).toHaveText('Link copied');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(page.url()).not.toContain('?s=');
  // The product setting is saved across a reload …
  await page.reload();
  await page.locator('body[data-ready="true"]').waitFor();
  await expect((await conventionsBar(page)).locator('#opt-product')).toHaveValue('lecture');
  // … and carried by the link; once applied the link leaves the address bar, so an edit and a
  // reload keep the edit.
  const fresh = await context.newPage();
  await fresh.goto(link);
  await fresh.locator('body[data-ready="true"]').waitFor();
  await expect((await conventionsBar(fresh)).locator('#opt-product')).toHaveValue('lecture');
  await expect.poll(() => fresh.url()).not.toContain('?s=');
  const other = new Calculator(fresh);
  other.panel = fresh.locator('section.panel:not([hidden])');
  await other.type('q.x', '0.25');
  await fresh.reload();
  await fresh.locator('body[data-ready="true"]').waitFor();
  await expect(other.field('q.x')).toHaveValue('0.25');
  // Reset, then undo it.
  await (await conventionsBar(fresh)).locator('#reset').click();
  await fresh.locator('body[data-ready="true"]').waitFor();
  await expect(other.field('q.x')).toHaveValue('0');
  await fresh.getByTestId('undo-reset').click();
  await fresh.locator('body[data-ready="true"]').waitFor();
  await expect(other.field('q.x')).toHaveValue('0.25');
});

test('the loaded lecture example is named, and the checker verdict follows every edit', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('rotate');
  await calc.panel.getByTestId('preset').selectOption({ index: 1 });
  await expect(calc.panel.getByTestId('example-loaded')).toContainText('Showing the lecture example:');
  await calc.select('axis', 'z');
  await expect(calc.panel.getByTestId('example-loaded')).toHaveText('');
  await calc.type('angle', '30');
  await calc.panel.getByTestId('answer').fill('[√3/2 -1/2 0; 1/2 √3/2 0; 0 0 1]');
  await expect(calc.panel.getByTestId('verdict')).toHaveText(/^Correct\./);
  await calc.type('angle', '60');
  await expect(calc.panel.getByTestId('verdict')).not.toHaveText(/^Correct\./);
});

test('invert takes a chain directly, with errors next to the chain item that caused them', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('inverse');
  await calc.panel.locator('[data-op-select="of"]').selectOption('chain');
  // Item 1 a translation by (1, 0, 0), item 2 a 90° turn about z: (Rz·T)⁻¹ = T⁻¹·Rz⁻¹.
  await calc.panel.locator('[data-op-select="of.items.0"]').selectOption('translate');
  await calc.typeVector('of.items.0.d', ['1', '0', '0']);
  await calc.panel.locator('[data-op-select="of.items.1"]').selectOption('rotate');
  await calc.select('of.items.1.axis', 'z');
  await calc.type('of.items.1.angle', '90');
  await calc.panel.locator('[data-op-select="of.items.2"]').selectOption('scale');
  await calc.typeVector('of.items.2.s', ['1', '1', '1']);
  await expect.poll(async () => (await calc.matrixShown())[0]).toEqual(['0', '1', '0', '−1']);
  await expect.poll(async () => (await calc.matrixShown())[1]).toEqual(['−1', '0', '0', '0']);
  await calc.type('of.items.1.angle', 'x');
  await expect(calc.errorFor('of.items.1.angle')).toContainText('Transformation 2');
});

test('steps a student can follow: Euler angles read off R first, and the checker compares every result', async ({ page }) => {
  const calc = new Calculator(page);
  await calc.open('convert');
  await calc.select('from', 'axis_angle');
  await calc.typeVector('axis', ['0', '0', '1']);
  await calc.type('angle', '90');
  await expect(calc.stepTitles()).toContainText(['Read the angles off R (ZYX)', 'Quaternion → Euler angles (ZYX)']);
  await expect(calc.result('euler')).toHaveText(['90', '0', '0']);
  const answer = calc.panel.getByTestId('answer');
  const verdict = calc.panel.getByTestId('verdict');
  await answer.fill('90 0 0');
  await expect(verdict).toContainText('compared with the Euler angles');
  await answer.fill('0 0 1 0');
  await expect(verdict).toContainText('half angle');
});

test('the unit (degrees) stands beside angle fields only, never beside a sequence or an exponent', async ({ page }) => {
  const calc = new Calculator(page);
  const unitOf = (field) => calc.panel.locator(`label[for$="-${field}"] [data-angle-unit]`);
  await calc.open('convert');
  await expect(unitOf('to_sequence')).toHaveCount(0);
  await calc.select('from', 'axis_angle');
  await expect(unitOf('angle')).toHaveText('(degrees)');
  await calc.open('algebra');
  await calc.select('kind', 'power');
  await expect(unitOf('t')).toHaveCount(0);
  await calc.open('shear');
  await expect(unitOf('value')).toHaveText('(degrees)');
  await calc.select('by', 'factor');
  await expect(unitOf('value')).toHaveCount(0);
});
