// 한국어: with the browser's locale set to Korean the page opens in Korean; on every panel, with
// each of its lecture examples, at least 90 % of the text outside formulas, inputs and code
// contains Hangul; switching the language changes every text in place and keeps the inputs; a
// permalink made in Korean opens in Korean. Screenshots of three panels in Korean go to
// tests/artifacts/korean/.
import { test, expect } from '@playwright/test';
import { artifact } from './pages/artifacts.js';
import schema from '../../web/src/schema.json' with { type: 'json' };
import { readFileSync } from 'node:fs';
import { particles } from '../../web/src/i18n.js';

const examples = Object.fromEntries(schema.examples);

/** The panel's words as the student reads them: the text of each element (its own text nodes,
 * together) outside formulas, form controls and code; a piece of pure notation (numbers,
 * symbols and names of one or two letters, such as x1, P1, θ, pq) is not a sentence in any
 * language and is left out. Returns { units, hangul, english } (the last: those without Hangul). */
async function words(panel) {
  return panel.evaluate((root) => {
    const skip = 'math, input, textarea, select, option, pre, code, script, style, [hidden], [aria-hidden="true"]';
    const own = new Map();
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const parent = n.parentElement;
      if (!parent || parent.closest(skip)) continue;
      const style = getComputedStyle(parent);
      if (style.display === 'none' || style.visibility === 'hidden') continue;
      own.set(parent, `${own.get(parent) || ''}${n.data}`);
    }
    const units = [];
    for (const text of own.values()) {
      const t = text.replace(/\s+/g, ' ').trim();
      if (!t) continue;
      const hangul = /[\uac00-\ud7a3]/.test(t);
      const word = /[A-Za-z]{3,}/.test(t);
      if (hangul || word) units.push({ t, hangul });
    }
    const hangul = units.filter((u) => u.hangul).length;
    return { units: units.length, hangul, english: units.filter((u) => !u.hangul).map((u) => u.t) };
  });
}

test.describe('in Korean', () => {
  test.use({ locale: 'ko-KR' });

  for (const p of schema.panels) {
    test(`the ${p.id} panel and its lecture examples are in Korean`, async ({ page }) => {
      await page.goto(`./#${p.id}`);
      await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
      await page.locator('body[data-ready="true"]').waitFor();
      const panel = page.locator('section.panel:not([hidden])');
      await panel.getByTestId('result-main').waitFor();
      const list = examples[p.id] || [];
      // The panel as it opens, then each lecture example chosen from its menu.
      for (let k = -1; k < list.length; k++) {
        if (k >= 0) {
          await panel.getByTestId('preset').selectOption(String(k));
          await expect(panel.getByTestId('example-loaded')).toContainText('강의 예제');
        }
        await panel.getByTestId('result-main').waitFor();
        await expect(panel.getByTestId('steps').locator('li').first()).toBeVisible();
        const w = await words(panel);
        const share = w.hangul / w.units;
        const name = k < 0 ? 'as it opens' : list[k][0];
        console.log(`${p.id} (${name}): ${w.hangul} of ${w.units} texts in Hangul (${(100 * share).toFixed(1)} %)${w.english.length ? `; without: ${w.english.slice(0, 4).map((t) => JSON.stringify(t.slice(0, 60))).join(', ')}` : ''}`);
        expect(w.units).toBeGreaterThan(5);
        expect(share, `${p.id} (${name}): ${JSON.stringify(w.english)}`).toBeGreaterThanOrEqual(0.9);
      }
    });
  }

  test('three panels in Korean, as screenshots (tests/artifacts/korean/)', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    for (const id of ['arbitrary_axis', 'algebra', 'interpolate']) {
      await page.goto(`./#${id}`);
      const panel = page.locator(`#panel-${id}:not([hidden])`);
      await panel.getByTestId('result-main').waitFor();
      await expect(panel.getByTestId('steps').locator('li').first()).toBeVisible();
      await page.screenshot({ path: artifact(`korean/${id}.png`), fullPage: true });
    }
  });

  test('errors are in Korean, their particles chosen by the word before them', async ({ page }) => {
    await page.goto('./#interpolate');
    const panel = page.locator('#panel-interpolate:not([hidden])');
    await panel.getByTestId('result-main').waitFor();
    // θ₁ is read 세타 일: a final consonant, so 이 (not 가).
    await panel.locator('[data-field="keys.0.angles.0"]').fill('');
    await expect(panel.locator('[data-error-for="keys.0.angles.0"]')).toHaveText('키프레임 1의 θ₁이 비어 있습니다. 수를 입력하세요');
    await page.goto('./#euler');
    const euler = page.locator('#panel-euler:not([hidden])');
    await euler.getByTestId('result-main').waitFor();
    // ZYX ends in X, read 엑스: a vowel, so 는 (not 은).
    await expect(euler.getByTestId('output')).toContainText('ZYX는 움직이는 축에 대한 내재적(intrinsic) 회전입니다');
    await euler.locator('[data-field="angles.1"]').fill('2*/');
    await expect(euler.locator('[data-error-for="angles.1"]')).toContainText('수가 아닙니다');
    await expect(euler.locator('[data-error-for="angles.1"]')).not.toContainText('(는)');
  });

  test("the answer checker's verdicts are in Korean: right, rounded, the other quaternion order, a named mistake", async ({ page }) => {
    await page.goto('./#rotate');
    const panel = page.locator('#panel-rotate:not([hidden])');
    await panel.getByTestId('result-main').waitFor();
    const answer = panel.getByTestId('answer');
    const verdict = panel.getByTestId('verdict');
    await answer.fill('[√3/2 -1/2 0; 1/2 √3/2 0; 0 0 1]');
    await expect(verdict).toContainText('맞습니다.');
    await answer.fill('0.866 -0.5 0\n0.5 0.866 0\n0 0 1');
    await expect(verdict).toContainText('소수 3자리까지 반올림하면 맞습니다');
    await answer.fill('[[0.866, 0.5, 0], [-0.5, 0.866, 0], [0, 0, 1]]');
    await expect(verdict).toContainText('전치');
    await page.goto('./#convert');
    const convert = page.locator('#panel-convert:not([hidden])');
    await convert.getByTestId('result-main').waitFor();
    // q of the panel as it opens, written w first while the bar says x, y, z, w.
    const q = await convert.getByTestId('result-main').locator('td').allTextContents();
    await convert.getByTestId('answer').fill([q[3], q[0], q[1], q[2]].join(' '));
    await expect(convert.getByTestId('verdict')).toContainText('w를 먼저');
    for (const text of [await convert.getByTestId('verdict').textContent()]) expect(text).toMatch(/[\uac00-\ud7a3]/);
  });

  test('a term is glossed in English on its first use in a panel, and the glossary lists the terms', async ({ page }) => {
    await page.goto('./#algebra');
    const panel = page.locator('#panel-algebra:not([hidden])');
    await panel.getByTestId('result-main').waitFor();
    await panel.locator('[data-field="kind"]').selectOption('conjugate');
    await expect(panel.getByTestId('steps')).toContainText('켤레 사원수(conjugate)');
    // Once per panel: the second use is Korean only. (textContent, not innerText: innerText
    // leaves out a step that content-visibility skips while it is off screen, which made this
    // count 0 once, when the step was out of view.)
    const text = await panel.getByTestId('output').textContent();
    expect(text.split('(conjugate)').length - 1).toBe(1);
    await page.getByRole('button', { name: '용어집' }).click();
    const table = page.getByTestId('glossary-table');
    await expect(table).toBeVisible();
    await expect(table.locator('tr', { hasText: 'gimbal lock' })).toContainText('짐벌 락');
    await expect(table.locator('tr', { hasText: 'conjugate' })).toContainText('켤레 사원수');
  });
});

test('switching the language changes every text in place and keeps the inputs; a Korean permalink opens in Korean', async ({ page, browser, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('./#rotate');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  const panel = page.locator('section.panel:not([hidden])');
  await panel.getByTestId('result-main').waitFor();
  await panel.locator('[data-field="angle"]').fill('37');
  await expect(panel.getByTestId('result-main')).toContainText('0.798636');
  await page.evaluate(() => { window.notReloaded = true; });

  await page.locator('#lang').selectOption('ko');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  const korean = page.locator('section.panel:not([hidden])');
  await expect(korean.locator('h2')).toHaveText('회전(rotation) Rx, Ry, Rz');
  await expect(korean.locator('[data-field="angle"]')).toHaveValue('37');
  await expect(korean.getByTestId('result-main')).toContainText('0.798636');
  await expect(korean.getByTestId('steps')).toContainText('축');
  await expect(page.locator('#permalink')).toHaveText('고유 링크');
  await expect(page.locator('#conventions-summary')).toContainText('도');
  expect(await page.evaluate(() => window.notReloaded)).toBe(true);

  // A permalink made in Korean opens in Korean, even in a browser whose language is English.
  await page.locator('#conventions-bar > summary').click();
  await page.locator('#permalink').click();
  const url = await page.getByTestId('copied').textContent();
  expect(url).toContain('#rotate?s=');

  await page.locator('#lang').selectOption('en');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  const english = page.locator('section.panel:not([hidden])');
  await expect(english.locator('h2')).toHaveText('Rotation Rx, Ry, Rz');
  await expect(english.locator('[data-field="angle"]')).toHaveValue('37');
  await expect(english.getByTestId('steps')).not.toContainText('축');
  // Every text of the page changed: no Hangul is left anywhere (the menu, the bar, the panel,
  // the footer).
  const inEnglish = await words(page.locator('body'));
  expect(inEnglish.hangul, JSON.stringify(inEnglish)).toBe(0);
  expect(await page.evaluate(() => window.notReloaded)).toBe(true);
  // …and back: the whole page in Korean again, the input still there.
  await page.locator('#lang').selectOption('ko');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  await expect(page.locator('section.panel:not([hidden]) [data-field="angle"]')).toHaveValue('37');
  await expect(page.locator('section.panel:not([hidden]) h2')).toHaveText('회전(rotation) Rx, Ry, Rz');
  const inKorean = await words(page.locator('body'));
  expect(inKorean.hangul / inKorean.units, JSON.stringify(inKorean.english)).toBeGreaterThanOrEqual(0.9);
  expect(await page.evaluate(() => window.notReloaded)).toBe(true);

  const other = await browser.newContext({ locale: 'en-US' });
  const fresh = await other.newPage();
  await fresh.goto(url);
  await expect(fresh.locator('html')).toHaveAttribute('lang', 'ko');
  const linked = fresh.locator('section.panel:not([hidden])');
  await expect(linked.locator('[data-field="angle"]')).toHaveValue('37');
  await expect(linked.locator('h2')).toHaveText('회전(rotation) Rx, Ry, Rz');
  await other.close();
});

test('the choice of language is kept for the next visit', async ({ page }) => {
  await page.goto('./#translate');
  await page.locator('body[data-ready="true"]').waitFor();
  await page.locator('#lang').selectOption('ko');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  await page.reload();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  await expect(page.locator('section.panel:not([hidden]) h2')).toHaveText('이동 변환(translation) T(d)');
});

// The page chooses Korean particles as the core does: the same cases, in Node, through the
// page's own function (crate/tests/catalogue.rs holds the core to them).
test('the page chooses Korean particles as the core does (tests/reference/particles.json)', () => {
  const { cases } = JSON.parse(readFileSync(new URL('../reference/particles.json', import.meta.url), 'utf8'));
  expect(cases.length).toBeGreaterThanOrEqual(25);
  const wrong = cases.filter(([written, said]) => particles(written) !== said).map(([w, s]) => `${w} → ${particles(w)}, not ${s}`);
  expect(wrong).toEqual([]);
});
