// Practice mode of a panel: a fresh exercise from the core (crate/src/practice.rs) stated in words,
// the panel's own inputs loaded but hidden, the answer checked by the answer checker, the
// derivation revealed a step at a time, a permalink for the same exercise, a printable sheet of
// ten with the answers on a separate page, and progress kept in this browser only.
import { el } from './dom.js';
import { formula } from './mathml.js';
import { bracketed } from './render.js';
import { t, say, sayError } from './i18n.js';
import { shareLink } from './state.js';
import { KEYS, readJson, writeJson } from './storage.js';

const SEED_MAX = 2 ** 32;

/** A new seed (a 32-bit whole number). */
export function newSeed() {
  const a = new Uint32Array(1);
  crypto.getRandomValues(a);
  return a[0];
}

/** `L-SEED` of a practice permalink → { level, seed }; throws on anything else. */
export function readPracticeParam(text, levels) {
  const m = /^([1-9])-(\d{1,10})$/.exec(String(text));
  if (!m) throw new Error(t('the exercise is not of the form level-seed'));
  const level = Number(m[1]);
  const seed = Number(m[2]);
  if (level > levels || seed >= SEED_MAX) throw new Error(t('the exercise is not of the form level-seed'));
  return { level, seed };
}

/** Per panel: { tried, right, hints }, in localStorage only (never sent anywhere). */
export function loadProgress() {
  const v = readJson(KEYS.practice, {});
  return v && typeof v === 'object' ? v : {};
}

/** Storage full or disabled: progress is not kept, practice still works. */
function saveProgress(all) {
  writeJson(KEYS.practice, all);
}

/** A level's name in the language in use. */
function levelName(k) {
  return [t('Level 1: the slide’s own case'), t('Level 2: the general case'), t('Level 3: the case the slide warns about')][k - 1] || t('Level {0}', String(k));
}

/**
 * The practice box of one panel. `actions`: generate(level, seed) → Promise of an exercise
 * (loaded into the panel and computed by the controller), link(level, seed) → URL, sheet(level,
 * seeds) → prints, exit() → back to the calculator.
 */
export class PracticeView {
  constructor(panel, levels, actions) {
    this.panel = panel;
    this.levels = levels;
    this.actions = actions;
    this.exercise = null;
    this.revealed = 0;
    this.solved = false;
    this.judged = false;
    this.box = el('section', { class: 'practice', 'data-testid': 'practice-box', 'aria-label': t('Practice') });
    this.box.hidden = true;
    const id = `${panel.id}-practice-level`;
    this.level = el('select', { id, 'data-testid': 'practice-level' });
    for (let k = 1; k <= levels; k++) this.level.append(el('option', { value: String(k) }, levelName(k)));
    this.level.addEventListener('change', () => this.start(Number(this.level.value), newSeed()));
    const head = el('div', { class: 'practice-head' });
    this.label = el('span', { class: 'hint', 'data-testid': 'practice-id' });
    head.append(el('label', { for: id }, t('Practice')), this.level, this.label);
    this.statement = el('p', { class: 'practice-statement', 'data-testid': 'practice-statement', role: 'status' });
    // The givens as a formula, where the words alone would not do (a matrix to decompose).
    this.given = el('div', { class: 'practice-given', 'data-testid': 'practice-given' });
    const buttons = el('div', { class: 'practice-buttons' });
    const button = (text, testid, onClick) => {
      const b = el('button', { type: 'button', 'data-testid': testid }, text);
      b.addEventListener('click', onClick);
      buttons.append(b);
      return b;
    };
    this.hintButton = button(t('Show the next step'), 'practice-hint', () => this.hint());
    button(t('Show the solution'), 'practice-solution', () => this.solve());
    button(t('New exercise'), 'practice-new', () => this.start(Number(this.level.value), newSeed()));
    this.linkButton = button(t('Copy the link to this exercise'), 'practice-link', () => this.copyLink());
    button(t('Print a sheet of 10'), 'practice-sheet', () => this.printSheet());
    button(t('Back to the calculator'), 'practice-exit', () => this.actions.exit());
    this.progress = el('p', { class: 'hint', 'data-testid': 'practice-progress' });
    this.box.append(head, this.statement, this.given, buttons, this.progress);
    this.showProgress();
  }

  /** Opens the exercise of `level` and `seed` (a permalink's, or a new one). */
  async start(level, seed) {
    this.level.value = String(level);
    this.statement.textContent = t('Making an exercise…');
    try {
      const e = await this.actions.generate(level, seed);
      this.exercise = e;
      this.revealed = 0;
      this.solved = false;
      this.judged = false;
      this.label.textContent = t('exercise {0}', `${e.level}-${e.seed}`);
      this.box.dataset.level = String(e.level);
      this.box.dataset.seed = String(e.seed);
      this.statement.textContent = say(e.statement);
      this.given.replaceChildren(...(e.formula && e.formula.length ? [formula(e.formula)] : []));
      this.apply();
    } catch (err) {
      this.statement.textContent = sayError(err);
    }
  }

  /** What the derivation shows while practising: the steps revealed so far, the results only
   * once the solution is asked for. */
  apply() {
    const section = this.panel.section;
    section.classList.toggle('practising', !this.box.hidden);
    section.classList.toggle('solved', this.solved);
    const steps = section.querySelectorAll('.output .steps > .step');
    steps.forEach((li, k) => { li.hidden = !this.box.hidden && !this.solved && k >= this.revealed; });
    const total = steps.length;
    this.hintButton.disabled = this.solved || this.revealed >= total;
    this.hintButton.textContent = this.revealed >= total || this.solved
      ? t('Every step is shown')
      : t('Show the next step ({0} of {1})', String(this.revealed + 1), String(total));
  }

  hint() {
    this.revealed += 1;
    this.bump('hints');
    this.apply();
    const steps = this.panel.section.querySelectorAll('.output .steps > .step');
    const shown = steps[this.revealed - 1];
    if (shown) shown.scrollIntoView({ block: 'nearest' });
  }

  solve() {
    if (!this.solved) {
      const total = this.panel.section.querySelectorAll('.output .steps > .step').length;
      this.bump('hints', Math.max(0, total - this.revealed));
      this.revealed = total;
    }
    this.solved = true;
    this.apply();
  }

  /** The checker's verdict, with the hints used; the first verdict of an exercise counts as a
   * try, a right one as right. */
  verdict(v) {
    if (!this.exercise || !v || !v.kind) return '';
    const right = ['correct', 'rounded', 'equivalent'].includes(v.kind);
    if (!this.judged) {
      this.judged = true;
      this.bump('tried');
    }
    if (right && !this.exercise.counted) {
      this.exercise.counted = true;
      this.bump('right');
    }
    return this.solved
      ? t('after the solution was shown')
      : t('hints used: {0}', String(this.revealed));
  }

  bump(what, by = 1) {
    const all = loadProgress();
    const mine = all[this.panel.id] && typeof all[this.panel.id] === 'object' ? all[this.panel.id] : {};
    mine[what] = (Number(mine[what]) || 0) + by;
    all[this.panel.id] = mine;
    saveProgress(all);
    this.showProgress();
  }

  showProgress() {
    const mine = loadProgress()[this.panel.id] || {};
    this.progress.textContent = t('On this panel, in this browser: {0} tried, {1} right, {2} hints used.', String(mine.tried || 0), String(mine.right || 0), String(mine.hints || 0));
  }

  async copyLink() {
    if (!this.exercise) return;
    await shareLink(this.actions.link(this.exercise.level, this.exercise.seed), this.linkButton, () => t('Copy the link to this exercise'));
  }

  /** Ten exercises of this level from this exercise's seed on, then the answers on their own
   * page; printed with the print layout. */
  async printSheet() {
    if (!this.exercise) return;
    const level = this.exercise.level;
    const seeds = Array.from({ length: 10 }, (_, k) => (this.exercise.seed + k) % SEED_MAX);
    const list = [];
    for (const seed of seeds) list.push(await this.actions.exercise(level, seed));
    const sheet = document.getElementById('sheet');
    const title = `${this.panel.title} · ${levelName(level)}`;
    const questions = el('ol', { class: 'sheet-questions' });
    const answers = el('ol', { class: 'sheet-answers' });
    for (const e of list) {
      const q = el('li', {});
      q.append(el('p', {}, say(e.statement)));
      if (e.formula && e.formula.length) q.append(formula(e.formula));
      q.append(el('p', { class: 'hint' }, t('exercise {0}', `${e.level}-${e.seed}`)));
      questions.append(q);
      const a = el('li', {});
      const table = el('table', { class: 'value' });
      for (const row of e.shown) {
        const tr = el('tr', {});
        for (const x of row) tr.append(el('td', {}, x));
        table.append(tr);
      }
      a.append(bracketed(table));
      answers.append(a);
    }
    const answerPage = el('section', { class: 'sheet-answer-page' });
    answerPage.append(el('h2', {}, t('Answers')), answers);
    sheet.replaceChildren(el('h2', {}, title), questions, answerPage);
    sheet.hidden = false;
    document.body.classList.add('printing-sheet');
    const done = () => {
      document.body.classList.remove('printing-sheet');
      window.removeEventListener('afterprint', done);
    };
    window.addEventListener('afterprint', done);
    window.print();
  }

  open() {
    this.box.hidden = false;
    this.apply();
  }

  close() {
    this.box.hidden = true;
    this.exercise = null;
    this.apply();
  }
}
