// Practice on every panel that has it: a new exercise is stated; the right answer, typed in
// reading order, is judged right; a deliberately wrong one (transposed, degrees read as radians,
// the order reversed, the conjugate) gets that mistake named; the hints reveal the steps one by
// one and the verdict counts them; the exercise's link reopens the same exercise; a damaged link
// gives a new exercise with a notice. The answers are computed here by the core itself (web/pkg,
// loaded into Node), not read from the page.
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { initSync, practice, compute, computeRotation } from '../../web/pkg/xform3d.js';

initSync({ module: readFileSync(new URL('../../web/pkg/xform3d_bg.wasm', import.meta.url)) });

const transpose = (rows) => rows[0].map((_, j) => rows.map((r) => r[j]));
const typed = (rows) => rows.map((r) => r.map((x) => String(x)).join(' ')).join('\n');
const first = (d) => {
  const v = d.results[0].value;
  if (v.kind === 'vector') return v.values.map((x) => [x]);
  return v.kind === 'matrix' ? v.rows : [v.xyzw];
};
const options = { angle_unit: 'deg', exact: true };
const inRadians = (op, editor) => first(compute({ operation: { op, ...editor }, options: { ...options, angle_unit: 'rad' }, points: [] }));

// Per panel: the level whose exercise shows the mistake, how the mistaken answer is made from
// the exercise, and what the verdict must name.
const PANELS = {
  translate: [1, 'transposed', (e) => transpose(e.answer), /transposed/],
  scale: [2, 'transposed', (e) => transpose(e.answer), /transposed/],
  shear: [1, 'transposed', (e) => transpose(e.answer), /transposed/],
  rotate: [1, 'degrees as radians', (e, s) => inRadians('rotate', s.editor), /read as radians/],
  euler: [2, 'order reversed', (e, s) => first(compute({ operation: { op: 'euler', ...s.editor, sequence: s.editor.sequence.toLowerCase() }, options, points: [] })), /order is reversed/],
  pivot: [2, 'degrees as radians', (e, s) => inRadians('pivot', s.editor), /read as radians/],
  arbitrary_axis: [2, 'degrees as radians', (e, s) => inRadians('arbitrary_axis', s.editor), /read as radians/],
  rodrigues: [1, 'degrees as radians', (e, s) => inRadians('rodrigues', s.editor), /read as radians/],
  chain: [2, 'order reversed', (e, s) => first(compute({ operation: { op: 'chain', items: [...s.editor.items].reverse().map((it) => ({ op: it.op, ...it.values })) }, options, points: [] })), /order is reversed/],
  decompose: [2, 'transposed', (e) => transpose(e.answer), /transposed/],
  inverse: [1, 'transposed', (e) => transpose(e.answer), /transposed/],
  convert: [1, 'degrees as radians', (e, s) => first(computeRotation({ operation: { op: 'convert', ...s.editor }, options: { ...options, angle_unit: 'rad' } })), /read as radians/],
  mean: [3, 'conjugate', (e) => [[-e.answer[0][0], -e.answer[0][1], -e.answer[0][2], e.answer[0][3]]], /conjugate/],
  align: [2, 'conjugate', (e) => [[-e.answer[0][0], -e.answer[0][1], -e.answer[0][2], e.answer[0][3]]], /conjugate/],
  interpolate: [1, 'conjugate', (e) => [[-e.answer[0][0], -e.answer[0][1], -e.answer[0][2], e.answer[0][3]]], /conjugate/],
  look_at: [2, 'transposed', (e) => transpose(e.answer), /transposed/],
  projection: [2, 'transposed', (e) => transpose(e.answer), /transposed/],
  algebra: [1, 'order reversed', (e, s) => first(computeRotation({ operation: { op: 'algebra', kind: 'product', p: s.editor.q, q: s.editor.p }, options })), /other order/],
};

/** The English sentence, filled (the core's statement is a template with its arguments). */
const said = (s) => s.id.replace(/\{(\d+)\}/g, (_, k) => s.args[Number(k)]);
const shown = (page) => page.locator('section.panel:not([hidden])');

async function answer(page, rows) {
  const box = shown(page).getByTestId('answer');
  await box.fill(typed(rows));
  return shown(page).getByTestId('verdict');
}

for (const [panel, [level, mistake, wrong, named]] of Object.entries(PANELS)) {
  test(`practice on ${panel}: right, ${mistake}, hints, link`, async ({ page, context }) => {
    await page.goto(`./#${panel}`);
    await page.locator('body[data-ready="true"]').waitFor();
    // A new exercise, stated in words; the panel's inputs and results are hidden.
    await shown(page).getByTestId('practice').click();
    const box = shown(page).getByTestId('practice-box');
    await expect(box).toHaveAttribute('data-seed', /^\d+$/);
    await expect(shown(page).getByTestId('practice-statement')).toContainText(/write/i);
    await expect(shown(page).locator('form.inputs')).toBeHidden();
    await expect(shown(page).getByTestId('result-main')).toBeHidden();
    const seed = Number(await box.getAttribute('data-seed'));
    const e = practice(panel, 1, seed, 'deg', 'xyzw');
    await expect(shown(page).getByTestId('practice-statement')).toHaveText(said(e.statement));
    // Right, typed in reading order: judged right, with no hint used.
    let verdict = await answer(page, e.answer);
    await expect(verdict).toHaveClass(/correct/);
    await expect(verdict).toContainText('hints used: 0');

    // The level that shows the mistake, by its link (the same exercise as the core's).
    const s = 2026 + level;
    await page.goto(`./#${panel}?practice=${level}-${s}`);
    await expect(box).toHaveAttribute('data-seed', String(s));
    await expect(box).toHaveAttribute('data-level', String(level));
    const ex = practice(panel, level, s, 'deg', 'xyzw');
    const state = JSON.parse(ex.state);
    verdict = await answer(page, ex.answer);
    await expect(verdict).toHaveClass(/correct/);
    verdict = await answer(page, wrong(ex, state));
    await expect(verdict).toHaveClass(/mistake/);
    await expect(verdict).toContainText(named);

    // Hints: the steps one at a time, counted in the verdict.
    const visible = shown(page).locator('.steps > .step:not([hidden])');
    await expect(visible).toHaveCount(0);
    await shown(page).getByTestId('practice-hint').click();
    await expect(visible).toHaveCount(1);
    await shown(page).getByTestId('practice-hint').click();
    await expect(visible).toHaveCount(2);
    verdict = await answer(page, ex.answer);
    await expect(verdict).toContainText('hints used: 2');
    await shown(page).getByTestId('practice-solution').click();
    await expect(shown(page).getByTestId('result-main')).toBeVisible();
    await expect(visible).toHaveCount(await shown(page).locator('.steps > .step').count());
    await expect(shown(page).getByTestId('practice-progress')).toContainText('2 right');

    // The exercise's link, opened afresh, is the same exercise.
    await shown(page).getByTestId('practice-link').click();
    const url = await page.getByTestId('copied').textContent();
    expect(url).toContain(`#${panel}?practice=${level}-${s}`);
    const other = await context.newPage();
    await other.goto(url);
    await expect(shown(other).getByTestId('practice-box')).toHaveAttribute('data-seed', String(s));
    await expect(shown(other).getByTestId('practice-statement')).toHaveText(await shown(page).getByTestId('practice-statement').textContent());

    // Back to the calculator: the inputs from before practice.
    await shown(page).getByTestId('practice-exit').click();
    await expect(shown(page).locator('form.inputs')).toBeVisible();
    await expect(shown(page).getByTestId('practice-box')).toBeHidden();
  });
}

test('a damaged practice link gives a new exercise and says so; a wrong shape is named', async ({ page }) => {
  await page.goto('./#rotate?practice=7-x');
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(page.locator('#notice')).toContainText('new exercise');
  const box = shown(page).getByTestId('practice-box');
  await expect(box).toHaveAttribute('data-seed', /^\d+$/);
  const verdict = await answer(page, [[1, 2, 3]]);
  await expect(verdict).toContainText('3 numbers');
  // An empty answer is not judged.
  await shown(page).getByTestId('answer').fill('');
  await expect(verdict).toHaveText('');
});

test('practice in Korean: the exercise is stated in Korean', async ({ browser }) => {
  const context = await browser.newContext({ locale: 'ko-KR' });
  const page = await context.newPage();
  await page.goto('./#rotate?practice=1-5');
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('practice-statement')).toContainText('회전 행렬');
  await context.close();
});

test('a sheet of 10: the exercises from this one on, the answers on a page of their own', async ({ page }) => {
  await page.goto('./#decompose?practice=2-40');
  await page.locator('body[data-ready="true"]').waitFor();
  await expect(shown(page).getByTestId('practice-box')).toHaveAttribute('data-seed', '40');
  // The matrix to decompose is a formula under the statement.
  await expect(shown(page).locator('[data-testid="practice-given"] math')).toHaveCount(1);
  await page.evaluate(() => { window.print = () => {}; });
  await shown(page).getByTestId('practice-sheet').click();
  const sheet = page.getByTestId('sheet');
  await expect(sheet.locator('.sheet-questions > li')).toHaveCount(10);
  await expect(sheet.locator('.sheet-answers > li')).toHaveCount(10);
  for (let k = 0; k < 10; k++) {
    const e = practice('decompose', 2, 40 + k, 'deg', 'xyzw');
    await expect(sheet.locator('.sheet-questions > li').nth(k)).toContainText(`exercise 2-${40 + k}`);
    await expect(sheet.locator('.sheet-answers > li').nth(k).locator('td')).toHaveText(e.shown.flat());
  }
  // On paper: the sheet alone, the answers on the second page.
  await page.emulateMedia({ media: 'print' });
  await expect(page.locator('main#panels')).toBeHidden();
  const pdf = await page.pdf({ format: 'A4' });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
  console.log(`practice: the sheet of 10 prints on ${pages} pages`);
  expect(pages).toBeGreaterThanOrEqual(2);
});
