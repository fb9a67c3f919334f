// One panel of the page, as a view: its section with the lecture examples, the form (the
// editors of its schema form), the output, the answer checker and the 3D view. It does not call
// the core: the controller (controller.js) binds to its events (`bind`) and gives it what to draw
// (`render`, `renderError`, `renderVerdict`). Nothing typed is ever inserted as HTML.
import { el } from './dom.js';
import { showDerivation } from './render.js';
import { viewData, snippetRequest } from './derivation-data.js';
import { t, say, sayError, withTerms } from './i18n.js';
import { OperationEditor, ChoosableEditor, ChainEditor, PointsEditor } from './editor.js';
import { InterpolationEditor, chart, legend } from './interpolation.js';
import { EXAMPLES, PRACTICE, PRACTICE_LEVELS, formOf, panelTitle } from './operations.js';

/** The editor of a panel's form, by the kind of its field: a list of operations (the chain),
 * one chosen operation (what to invert or decompose), the interpolation's keyframes, or the
 * form's own fields. A composite opens with its first lecture example. */
function editorFor(spec, onChange) {
  if (spec.half === 'interpolation') return new InterpolationEditor({ base: spec.id, onChange });
  const form = formOf(spec.op);
  const [field] = form.fields;
  const [first] = EXAMPLES[spec.id] || [];
  if (field && field.kind === 'items') return new ChainEditor({ base: spec.id, onChange });
  if (field && field.kind === 'item') {
    const inner = new ChoosableEditor({ prefix: field.id, base: spec.id, label: field.label, onChange, chain: Boolean(field.chain) });
    if (first) inner.setState(first[1].editor);
    return {
      element: inner.element,
      operation: () => ({ op: form.tag, [field.id]: inner.operation() }),
      getState: () => inner.getState(),
      setState: (st) => inner.setState(st),
    };
  }
  return new OperationEditor({ form, base: spec.id, onChange });
}

const NO_HANDLERS = {
  edit() {}, example() {}, check() {}, copyResult() {}, copyStep() {}, copyDerivation() {}, snippets: () => Promise.reject(new Error('not bound')),
  practise: () => Promise.reject(new Error('not bound')), exercise: () => Promise.reject(new Error('not bound')), practiceLink: () => '', practiceMode() {},
};

export class Panel {
  /** `spec` is the schema's panel: its id, the tag of its operation, its half and group. */
  constructor(spec) {
    // The course's terms glossed by the panel's form (the derivation glosses the rest, once).
    this.terms = new Set();
    withTerms(this.terms, () => this.build(spec));
  }

  build(spec) {
    this.spec = spec;
    this.id = spec.id;
    this.half = spec.half;
    this.title = t(panelTitle(spec));
    this.handlers = NO_HANDLERS;
    this.section = el('section', { class: 'panel', id: `panel-${spec.id}`, role: 'tabpanel', 'aria-labelledby': `title-${spec.id}`, hidden: '' });
    this.section.append(el('h2', { id: `title-${spec.id}` }, this.title));
    // Practice (practice.js): built on first use, so that it is not in the first load.
    this.practice = null;
    // Which lecture example is on the page (named until the inputs are edited).
    this.exampleLoaded = el('span', { class: 'hint', role: 'status', 'data-testid': 'example-loaded' });
    const examples = EXAMPLES[spec.id] || [];
    if (examples.length) this.section.append(this.examplesMenu(examples));
    const form = el('form', { class: 'inputs', autocomplete: 'off', novalidate: '' });
    form.addEventListener('submit', (e) => e.preventDefault());
    const changed = () => {
      this.exampleLoaded.textContent = '';
      this.handlers.edit(this);
    };
    this.editor = editorFor(spec, changed);
    form.append(this.editor.element);
    if (spec.points) {
      this.points = new PointsEditor({ base: spec.id, onChange: changed });
      form.append(this.points.element);
    }
    this.panelError = el('p', { class: 'field-error panel-error', role: 'alert', 'data-error-for': 'result' });
    this.output = el('div', { class: 'output', 'aria-live': 'polite', 'data-testid': 'output' });
    this.statement = el('p', { class: 'print-statement', 'data-testid': 'print-statement' });
    this.section.append(form, this.statement, this.panelError, this.output);
    if (spec.points || this.half === 'interpolation') this.section.append(this.viewControl());
    this.section.append(this.checker());
  }

  /** The practice box (an exercise of the core's, the inputs hidden, hints step by step), made
   * and put under the title on first use. */
  async practiceView() {
    if (!this.practice) {
      const { PracticeView } = await import('./practice.js');
      this.practice = new PracticeView(this, PRACTICE_LEVELS, {
        generate: (level, seed) => this.handlers.practise(this, level, seed),
        exercise: (level, seed) => this.handlers.exercise(this, level, seed),
        link: (level, seed) => this.handlers.practiceLink(this, level, seed),
        exit: () => this.handlers.practiceMode(this, false),
      });
      this.section.querySelector(':scope > h2').after(this.practice.box);
    }
    return this.practice;
  }

  /** Whether the panel is the one shown. */
  get shown() {
    return !this.section.hidden;
  }

  /** Shows the panel, or hides it. */
  setShown(on) {
    this.section.hidden = !on;
  }

  /** Practice begins: the inputs are kept aside until it ends (a second exercise keeps the
   * first one's). */
  enterPractice() {
    if (!this.practising) {
      this.beforePractice = this.getState();
      this.practising = true;
    }
  }

  /** Practice ends: the box closes, the inputs from before it come back, the answer is
   * cleared. */
  leavePractice() {
    this.practising = false;
    this.practice.close();
    if (this.beforePractice) {
      try {
        this.setState(this.beforePractice);
      } catch {
        // Cannot happen (the state is the panel's own).
      }
    }
    this.beforePractice = null;
    this.setAnswer('');
  }

  /** The key of the result the exercise asks for (`matrix`, SLERP's `q.slerp`, …) while
   * practising, else undefined. */
  exerciseKey() {
    return this.practising && this.practice.exercise ? this.practice.exercise.key : undefined;
  }

  /** The exercise on the panel again (its angles and quaternion rows in the bar's new unit and
   * order), if one is. */
  restartExercise() {
    if (this.practising && this.practice.exercise) this.practice.start(this.practice.exercise.level, this.practice.exercise.seed);
  }

  /** The inputs to keep as the panel's own: none while practising (an exercise's are not). */
  ownState() {
    return this.practising ? null : this.getState();
  }

  /** The answer typed into the checker. */
  answerText() {
    return this.answer ? this.answer.value : '';
  }

  setAnswer(text) {
    if (this.answer) this.answer.value = text;
  }

  /** The editors drawn again (a new quaternion order or product changes their fields). */
  redrawEditor() {
    if (this.editor.render) this.editor.render();
  }

  /** The Euler sequence of the panel's fields (`sequence`, `to_sequence`, the keyframes') set to
   * the bar's; true where the panel has one. */
  followSequence(sequence) {
    if (this.half === 'interpolation') {
      const st = this.editor.getState();
      st.sequence = sequence;
      try { this.editor.setState(st); } catch { /* keep it */ }
      return true;
    }
    if (!this.editor.getState) return false;
    let followed = false;
    for (const field of ['sequence', 'to_sequence']) {
      const st = this.editor.getState();
      const target = st.values ? st.values : st;
      if (field in target) {
        target[field] = sequence;
        try { this.editor.setState(st.values ? st : target); } catch { /* keep the panel as it was */ }
        followed = true;
      }
    }
    return followed;
  }

  /** The controller's handlers: edit(panel), example(panel, state), check(panel, answer) →
   * verdict, copyResult(result, button), copyStep(panel, k, button), copyDerivation(panel,
   * button), snippets(request) → Promise of { scipy, glam, threejs }. */
  bind(handlers) {
    this.handlers = { ...NO_HANDLERS, ...handlers };
  }

  /** The operation as the core reads it. */
  operation() {
    return this.editor.operation();
  }

  /** The inputs, as saved and in a permalink: { editor, points? }. */
  getState() {
    const st = { editor: this.editor.getState() };
    if (this.points) st.points = this.points.getState();
    return st;
  }

  /** Applies a saved state (validated; throws on anything malformed). */
  setState(st) {
    if (!st || typeof st !== 'object') throw new Error(t('the panel state is malformed'));
    this.editor.setState(st.editor);
    if (this.points && st.points !== undefined) this.points.setState(st.points);
  }

  /** The t of the interpolation panel's slider. */
  tValue() {
    return this.editor.tValue ? this.editor.tValue() : 0;
  }

  examplesMenu(examples) {
    const id = `${this.id}-preset`;
    const select = el('select', { id, 'data-testid': 'preset' });
    select.append(el('option', { value: '' }, t('Choose a worked example…')));
    examples.forEach(([name], i) => select.append(el('option', { value: String(i) }, t(name))));
    // A click or a tap applies the example at once; arrow keys on the closed list only move the
    // choice (Chromium would fire change on each), applied with Enter or on leaving the list.
    let moved = false;
    const apply = () => { moved = false; select.dispatchEvent(new Event('change')); };
    select.addEventListener('keydown', (e) => {
      if (['ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown'].includes(e.key)) moved = true;
      if (e.key === 'Enter' && moved) apply();
    });
    select.addEventListener('blur', () => { if (moved) apply(); });
    select.addEventListener('change', () => {
      if (moved) return;
      const chosen = examples[Number(select.value)];
      if (!chosen) return;
      select.value = '';
      this.handlers.example(this, chosen[1]);
      // Which example is on the page, until the inputs are edited.
      this.exampleLoaded.textContent = t('Showing the lecture example: {0}', t(chosen[0]));
    });
    const wrap = el('div', { class: 'presets' });
    wrap.append(el('label', { for: id }, t('Lecture examples')), select, this.exampleLoaded);
    if (PRACTICE.has(this.id)) {
      const practise = el('button', { type: 'button', 'data-testid': 'practice' }, t('Practice'));
      practise.addEventListener('click', () => this.handlers.practiceMode(this, true));
      wrap.append(practise);
    }
    return wrap;
  }

  copyActions() {
    return {
      onCopy: (r, button) => this.handlers.copyResult(r, button),
      onCopyStep: (k, button) => this.handlers.copyStep(this, k, button),
      onCopyDerivation: (button) => this.handlers.copyDerivation(this, button),
    };
  }

  /** A computed derivation (and, for the interpolation, its curves), drawn in place. */
  render(d, extras = {}) {
    withTerms(new Set(this.terms), () => this.draw(d, extras));
  }

  draw(d, { operation, curves } = {}) {
    this.clearErrors();
    this.showReadings(d.readings);
    if (this.editor.followReadings) this.editor.followReadings(d.readings);
    this.lastDerivation = d;
    if (curves) {
      const now = this.tValue();
      this.lastCurves = curves;
      if (this.view) this.view.updatePaths(curves, now);
      const charts = el('div', { class: 'charts' });
      charts.append(chart(curves, 'angle', t('Angle turned from keyframe 1'), '°', now), chart(curves, 'speed', t('Angular speed'), t('°/unit t'), now), legend(curves));
      showDerivation(this.output, d, this.copyActions(), { before: [charts] });
      // Practising: only the steps revealed so far (nothing to do on a plain edit).
      if (this.practising) this.practice.apply();
      this.runCheck();
      return;
    }
    if (this.view) this.view.update(viewData(d));
    showDerivation(this.output, d, this.copyActions(), { after: this.snippets(d, operation) });
    // Practising: only the steps revealed so far (nothing to do on a plain edit).
    if (this.practising) this.practice.apply();
    // The verdict follows the inputs: an answer checked before an edit is checked again.
    this.runCheck();
  }

  /** A field's error next to it (else next to the nearest enclosing box, else the panel's); the
   * last good result stays, dimmed. */
  renderError(err) {
    const field = err && typeof err === 'object' && 'field' in err ? String(err.field) : 'request';
    const message = sayError(err);
    const root = this.section;
    this.clearErrors();
    // The message at the field it names (or the nearest box holding it), and at the other field
    // it is about (`beside`: P1 for P1 = P2).
    const fields = [field, ...(err && err.beside ? [String(err.beside)] : [])];
    fields.forEach((name, k) => {
      let target = null;
      for (let f = name; f && !target; f = f.includes('.') ? f.slice(0, f.lastIndexOf('.')) : '') {
        target = root.querySelector(`[data-error-for="${CSS.escape(f)}"]`);
      }
      if (target) target.textContent = message;
      else if (k === 0) this.panelError.textContent = message;
      const inputs = root.querySelectorAll(`[data-field="${CSS.escape(name)}"], [data-field^="${CSS.escape(name)}."]`);
      for (const input of inputs) input.setAttribute('aria-invalid', 'true');
    });
    this.output.classList.add('stale');
    this.showReadings([]);
  }

  /** Waiting for the core, or for the second module (this panel's part of it, or what its first
   * load leaves out): a line that says so (`message`, English, said in the page's language),
   * above the last result, which stays, dimmed, until the next one is drawn (clearErrors). */
  renderPending(message = 'Loading the calculator…') {
    this.output.classList.add('stale');
    let note = this.output.querySelector(':scope > [data-testid="pending"]');
    if (!note) {
      note = el('p', { class: 'status pending-note', role: 'status', 'data-testid': 'pending' });
      this.output.prepend(note);
    }
    note.textContent = t(message);
  }

  clearErrors() {
    for (const input of this.section.querySelectorAll('[aria-invalid]')) input.removeAttribute('aria-invalid');
    for (const span of this.section.querySelectorAll('[data-error-for]')) span.textContent = '';
    this.output.querySelector(':scope > [data-testid="pending"]')?.remove();
    this.output.classList.remove('stale');
  }

  /** Beside each field that holds an expression, the value the core read it as (`asin(0.5)` →
   * = 30°), so that a unit slip shows before it costs an answer. */
  showReadings(readings) {
    const root = this.section;
    for (const span of root.querySelectorAll('.reading')) span.remove();
    for (const r of readings || []) {
      const input = root.querySelector(`[data-field="${CSS.escape(r.field)}"]`);
      if (!input) continue;
      const span = el('span', { class: 'reading', 'data-reading-for': r.field, 'data-testid': 'reading' });
      const field = input.closest('.field');
      if (field) {
        span.textContent = r.say ? say(r.say) : r.shown;
        field.append(span);
      } else {
        const box = input.closest('fieldset');
        if (!box) continue;
        span.textContent = `${input.getAttribute('aria-label') || r.field}: ${input.value.trim()} ${r.shown}`;
        box.append(span);
      }
    }
  }

  /** The inputs as shown: each field's label and what was typed (for the copied derivation's
   * "Given" and the printed statement; the core escapes them). */
  givens() {
    const out = [];
    for (const input of this.section.querySelectorAll('form [data-field]')) {
      if (input.closest('[hidden]') || input.type === 'checkbox' || input.type === 'radio') continue;
      const text = String(input.value ?? '');
      if (!text.trim() || input.localName === 'textarea') continue;
      const named = input.labels && input.labels[0] ? input.labels[0].textContent : input.getAttribute('aria-label');
      out.push({ label: (named || input.dataset.field).replace(/\s+/g, ' ').trim(), text, field: input.dataset.field });
    }
    return out;
  }

  /** The inputs as one line, for paper (the print stylesheet shows it instead of the form). */
  writeStatement() {
    const text = t('Given: {0}', this.givens().map((g) => `${g.label} = ${g.text}`).join(', '));
    if (this.statement.textContent !== text) this.statement.textContent = text;
  }

  /** Under the steps: reproduce-in-code snippets for rotations, asked for only when opened (so
   * an edit stays one call into the core). */
  snippets(d, operation) {
    const request = operation ? snippetRequest(d, operation, this.spec.snippets) : null;
    if (!request) return [];
    const box = el('details', { class: 'snippets', 'data-testid': 'snippets' });
    box.append(el('summary', {}, t('Reproduce in scipy, glam or three.js')));
    box.addEventListener('toggle', () => {
      if (!box.open || box.dataset.filled) return;
      box.dataset.filled = 'true';
      this.handlers.snippets(request).then((snip) => {
        for (const [name, code] of [['scipy', snip.scipy], ['glam (Rust)', snip.glam], ['three.js', snip.threejs]]) {
          box.append(el('h4', {}, name), el('pre', {}, code));
        }
      }).catch((err) => {
        box.append(el('p', { class: 'field-error' }, sayError(err)));
      });
    });
    return [box];
  }

  /** The "check my answer" box (against the first result). */
  checker() {
    const box = el('div', { class: 'checker' });
    const id = `${this.id}-answer`;
    this.answer = el('textarea', { id, rows: '3', spellcheck: 'false', 'data-testid': 'answer', placeholder: t('Paste your matrix, quaternion or angles: [a b; c d], [[a, b], [c, d]], \\begin{bmatrix}…, 1 0 0 …') });
    this.verdict = el('p', { class: 'verdict', role: 'status', 'data-testid': 'verdict' });
    this.answer.addEventListener('input', () => this.runCheck());
    box.append(el('label', { for: id }, t('Check my answer (against the first result)')), this.answer, this.verdict);
    return box;
  }

  runCheck() {
    if (!this.answer) return;
    if (!this.answer.value.trim() || !this.lastDerivation) {
      this.renderVerdict(null);
      return;
    }
    this.handlers.check(this, this.answer.value);
  }

  /** A verdict { kind, message, format }, `{ pending: text }` or an error; null clears it. */
  renderVerdict(v) {
    if (!v) {
      this.verdict.textContent = '';
      this.verdict.className = 'verdict';
    } else if (v.pending) {
      this.verdict.textContent = v.pending;
    } else if (v.kind) {
      this.verdict.textContent = t('{0} (read as {1})', sayError(v), t(v.format));
      this.verdict.className = `verdict ${v.kind}`;
      // Practising: how many hints the answer came after.
      const used = this.practising ? this.practice.verdict(v) : '';
      if (used) this.verdict.textContent += ` · ${used}`;
    } else {
      this.verdict.textContent = sayError(v);
      this.verdict.className = 'verdict error';
    }
  }

  /** The "Show in 3D" control: three.js is fetched only when it is first opened. */
  viewControl() {
    const box = el('div', { class: 'view3d', 'data-testid': 'view3d' });
    const button = el('button', { type: 'button' }, t('Show in 3D'));
    const status = el('p', { class: 'hint', role: 'status' });
    const holder = el('div', { class: 'view3d-canvas' });
    const paths = this.half === 'interpolation';
    // Focus goes to the view when it opens (a disabled button would drop it to the page).
    const focusView = () => { const c = holder.querySelector('canvas'); if (c) c.focus(); };
    let loading = false;
    button.addEventListener('click', async () => {
      if (loading) return;
      if (this.view) {
        holder.hidden = !holder.hidden;
        button.textContent = holder.hidden ? t('Show in 3D') : t('Hide the 3D view');
        if (!holder.hidden) focusView();
        return;
      }
      loading = true;
      button.setAttribute('aria-disabled', 'true');
      status.textContent = t('Loading the 3D view…');
      try {
        const { View3D } = await import('./view3d.js');
        this.view = new View3D(holder);
        if (paths && this.lastCurves) this.view.updatePaths(this.lastCurves, this.tValue());
        else if (!paths && this.lastDerivation) this.view.update(viewData(this.lastDerivation));
        status.textContent = paths
          ? t('The paths of the z axis tip under LERP (red), SLERP (blue) and SQUAD (green); the F turns with SLERP as t moves. Drag to orbit.')
          : t('Grey: before; blue: after. Drag to orbit, scroll to zoom.');
        button.textContent = t('Hide the 3D view');
        focusView();
      } catch (err) {
        status.textContent = t('The 3D view could not start here (it needs WebGL): {0}', err && err.message ? err.message : String(err));
      } finally {
        loading = false;
        button.removeAttribute('aria-disabled');
      }
    });
    box.append(button, status, holder);
    return box;
  }
}
