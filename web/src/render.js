// The derivation view: the core's step model drawn (its steps, results, value tables, warnings
// and conventions, each with its Copy button), and drawn again over itself in place when only its
// numbers changed. Numbers and labels come from the core, text goes through textContent, and
// formulas through mathml.js.

import { say, t } from './i18n.js';
import { el } from './dom.js';
import { math, mathNode, formula, formulaHolder, setFormula, eagerSteps, later, fit } from './mathml.js';

export { say };

/** A value of the step model as a table of the core's formatted numbers. */
export function valueTable(value, testid) {
  const table = el('table', { class: `value ${value.kind}`, 'data-testid': testid });
  const body = el('tbody');
  if (value.kind === 'matrix') {
    value.shown.forEach((row, i) => {
      const tr = el('tr');
      row.forEach((cell, j) => tr.append(el('td', { 'data-row': i, 'data-col': j, title: String(value.rows[i][j]) }, cell)));
      body.append(tr);
    });
  } else if (value.kind === 'quaternion') {
    const head = el('tr', { class: 'order' });
    for (const c of value.order) head.append(el('th', { scope: 'col' }, c));
    const tr = el('tr');
    value.shown.forEach((cell, i) => tr.append(el('td', { 'data-col': i, title: String(value.values[i]) }, cell)));
    body.append(head, tr);
  } else if (value.kind === 'vector') {
    value.shown.forEach((cell, i) => {
      const tr = el('tr');
      tr.append(el('td', { 'data-row': i, title: String(value.values[i]) }, cell));
      body.append(tr);
    });
  } else {
    const tr = el('tr');
    tr.append(el('td', { title: String(value.value) }, value.shown));
    body.append(tr);
  }
  table.append(body);
  return table;
}

const SVG = 'http://www.w3.org/2000/svg';

/** One bracket of a value as an inline SVG path (a glyph, not a background: it prints with the
 * browser's default settings and takes the text colour in forced colours). */
function bracket(side) {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('class', `bracket ${side}`);
  svg.setAttribute('viewBox', '0 0 8 100');
  svg.setAttribute('preserveAspectRatio', 'none');
  svg.setAttribute('aria-hidden', 'true');
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', side === 'left' ? 'M8 1H1V99H8' : 'M0 1H7V99H0');
  path.setAttribute('vector-effect', 'non-scaling-stroke');
  svg.append(path);
  return svg;
}

/** `table` between brackets, as the lecture writes matrices and vectors (bare bars would read
 * as a determinant); a scalar is a number and has none. */
export function bracketed(table) {
  const box = el('span', { class: 'bracketed' });
  box.append(bracket('left'), table, bracket('right'));
  return box;
}

/** A small Copy button that runs `action(button)`. */
function copyButton(label, action, { text = t('Copy'), ...attrs } = {}) {
  const button = el('button', { type: 'button', class: 'copy', 'aria-label': label, ...attrs }, text);
  button.addEventListener('click', () => action(button));
  return button;
}

/** The steps of a derivation as an ordered list (each with a Copy button when `onCopyStep`). */
export function steps(derivation, { onCopyStep } = {}) {
  const list = el('ol', { class: 'steps', 'data-testid': 'steps' });
  const eager = eagerSteps();
  derivation.steps.forEach((step, k) => {
    const li = el('li', { class: 'step' });
    const details = el('details', { open: '' });
    details.append(el('summary', {}, say(step.title)));
    if (onCopyStep) details.append(copyButton(t('Copy step {0}', String(k + 1)), (b) => onCopyStep(k, b), { class: 'copy step-copy', 'data-testid': 'copy-step' }));
    details.append(el('p', { class: 'explanation' }, say(step.explanation)));
    for (const f of step.mathml) {
      if (k < eager) {
        details.append(formula(f));
      } else {
        const holder = formulaHolder();
        later(holder, f);
        details.append(holder);
      }
    }
    li.append(details);
    list.append(li);
  });
  return list;
}

/** The rows of a value for export: a matrix as is, a vector as a column, a quaternion as a row. */
export function exportRows(value) {
  if (value.kind === 'matrix') return value.rows;
  if (value.kind === 'vector') return value.values.map((v) => [v]);
  if (value.kind === 'quaternion') return [value.values];
  return [[value.value]];
}

/** The cells of a value in the order valueTable makes them: shown text and full value. */
function cells(value) {
  if (value.kind === 'matrix') return value.shown.flatMap((row, i) => row.map((t, j) => [t, value.rows[i][j]]));
  if (value.kind === 'quaternion' || value.kind === 'vector') return value.shown.map((t, i) => [t, value.values[i]]);
  return [[value.shown, value.value]];
}

function sameShape(a, b) {
  if (a.kind !== b.kind) return false;
  if (a.kind === 'matrix') return a.rows.length === b.rows.length && a.rows[0].length === b.rows[0].length;
  if (a.kind === 'quaternion') return a.order === b.order;
  if (a.kind === 'vector') return a.values.length === b.values.length;
  return true;
}

/** Where a new derivation can be drawn over the old one in place: the same results (kinds and
 * shapes), the same number of steps with as many formulas each. */
function samePlan(a, b) {
  return a.results.length === b.results.length
    && a.results.every((r, i) => sameShape(r.value, b.results[i].value))
    && a.steps.length === b.steps.length
    && a.steps.every((s, i) => s.mathml.length === b.steps[i].mathml.length);
}

/** Sets `node`'s text if it differs: true if it did. */
function setText(node, text) {
  if (node.textContent === text) return false;
  node.textContent = text;
  return true;
}

/** A formula holder shows `markup` (parsed and swapped only when it changed). */
function setMath(holder, markup) {
  if (holder.markup === markup) return;
  holder.replaceChildren(mathNode(markup));
  holder.markup = markup;
}

function warningsBox(d) {
  const box = el('div', { class: 'warnings', role: 'note', 'data-testid': 'warnings' });
  for (const w of d.warnings || []) box.append(el('p', {}, say(w)));
  box.hidden = !(d.warnings && d.warnings.length);
  return box;
}

/** Builds the derivation's nodes once; `view.d` is the derivation shown (buttons read it). */
function build(d, { onCopy, onCopyStep, onCopyDerivation }) {
  const view = { d };
  view.result = el('div', { class: 'result' });
  view.figures = d.results.map((r, i) => {
    const fig = el('figure', { class: 'result-item', 'data-key': r.key });
    if (i === 0) fig.dataset.testid = 'result-main';
    const label = math(r.mathml);
    label.markup = r.mathml;
    const table = valueTable(r.value, i === 0 && r.value.kind === 'matrix' ? 'result-matrix' : `result-${i}`);
    fig.append(label, r.value.kind === 'scalar' ? table : bracketed(table));
    fit(table);
    if (onCopy) fig.append(copyButton(t('Copy this result'), (b) => onCopy(view.d.results[i], b)));
    view.result.append(fig);
    return { fig, label, table };
  });
  view.warnings = warningsBox(d);
  view.conventions = conventions(d);
  view.top = [view.result, view.warnings, view.conventions];
  if (onCopyDerivation) {
    const bar = el('div', { class: 'derivation-copy' });
    bar.append(copyButton(t('Copy the derivation'), onCopyDerivation, { text: t('Copy the derivation'), 'data-testid': 'copy-derivation' }));
    view.top.push(bar);
  }
  view.steps = steps(d, { onCopyStep });
  view.top.push(view.steps);
  return view;
}

/** Draws `next` over the view of the derivation shown before it, changing only what changed. */
function patch(view, next) {
  next.results.forEach((r, i) => {
    const f = view.figures[i];
    f.fig.dataset.key = r.key;
    setMath(f.label, r.mathml);
    const tds = f.table.querySelectorAll('td');
    let changed = false;
    cells(r.value).forEach(([text, full], k) => {
      if (setText(tds[k], text)) changed = true;
      if (tds[k].title !== String(full)) tds[k].title = String(full);
    });
    if (changed) fit(f.table);
  });
  const w = warningsBox(next);
  if (w.textContent !== view.warnings.textContent || w.hidden !== view.warnings.hidden) {
    view.warnings.replaceWith(w);
    view.warnings = w;
  }
  if (JSON.stringify(next.conventions) !== JSON.stringify(view.d.conventions)) {
    const c = conventions(next);
    view.conventions.replaceWith(c);
    view.conventions = c;
  }
  const items = view.steps.children;
  next.steps.forEach((step, k) => {
    const details = items[k].firstElementChild;
    setText(details.querySelector('summary'), say(step.title));
    setText(details.querySelector('.explanation'), say(step.explanation));
    const holders = details.querySelectorAll(':scope > .math');
    step.mathml.forEach((f, j) => setFormula(holders[j], f));
  });
  view.d = next;
}

/**
 * Shows a derivation in `output` (with `before` and `after` nodes around it, rebuilt each time):
 * in place over the one shown before when it has the same plan — an edit changes numbers, so
 * only the changed text and formulas are touched and the browser lays out only those — else
 * built afresh.
 */
export function showDerivation(output, d, actions = {}, { before = [], after = [] } = {}) {
  let view = output.derivationView;
  if (!view || !samePlan(view.d, d)) {
    view = build(d, actions);
    view.before = el('div', { class: 'output-zone' });
    view.after = el('div', { class: 'output-zone' });
    output.derivationView = view;
    output.replaceChildren(view.before, ...view.top, view.after);
  } else {
    patch(view, d);
  }
  view.before.replaceChildren(...before);
  view.after.replaceChildren(...after);
}

export function conventions(derivation) {
  const ul = el('ul', { class: 'result-conventions', 'aria-label': t('Conventions used') });
  for (const c of derivation.conventions) ul.append(el('li', {}, say(c)));
  return ul;
}
