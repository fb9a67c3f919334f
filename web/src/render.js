// Rendering of the core's step model. User text never reaches the DOM as HTML: numbers and labels
// come from the core, text goes through textContent, and LaTeX (built by the core from its own
// numbers) is typeset by KaTeX with trust: false into MathML (no inline styles, so the strict CSP
// holds).
import katex from 'katex';

const KATEX_OPTIONS = { trust: false, throwOnError: false, output: 'mathml', maxExpand: 1000, maxSize: 20 };

export function el(tag, attrs = {}, text) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}

// Typesetting is the slow part of a repaint, so display formulas are typeset in small batches
// after the results are on screen (a keystroke repaints at once and the steps fill in within a
// few frames). A newer derivation cancels the batches of an older one.
let generation = 0;
let queue = [];
let scheduled = false;
const BUDGET_MS = 6;

// Symbolic formulas and labels repeat from one edit to the next: typeset each once and clone it.
const cache = new Map();
const CACHE_SIZE = 600;

function typeset(latex, holder, display) {
  const key = `${display ? 'D' : 'I'}${latex}`;
  let typeset = cache.get(key);
  if (!typeset) {
    typeset = document.createElement('div');
    katex.render(latex, typeset, { ...KATEX_OPTIONS, displayMode: display });
    if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value);
    cache.set(key, typeset);
  }
  holder.replaceChildren(...[...typeset.childNodes].map((n) => n.cloneNode(true)));
}

function drain() {
  scheduled = false;
  const t0 = performance.now();
  while (queue.length && performance.now() - t0 < BUDGET_MS) {
    const job = queue.shift();
    if (job.generation === generation) typeset(job.latex, job.holder, true);
  }
  if (queue.length) schedule();
}

function schedule() {
  if (!scheduled) {
    scheduled = true;
    // After the next frame, so that the results are painted before any typesetting starts.
    requestAnimationFrame(() => setTimeout(drain, 0));
  }
}

/** Starts a new derivation: formulas still queued for an older one are dropped. */
export function newDerivation() {
  generation += 1;
  queue = [];
}

export function math(latex, display = true) {
  // Display formulas may scroll sideways on narrow screens: focusable, so the keyboard can too.
  const holder = el('div', display ? { class: 'math display', tabindex: '0' } : { class: 'math' });
  if (display) {
    queue.push({ latex, holder, generation });
    schedule();
  } else {
    typeset(latex, holder, display);
  }
  return holder;
}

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

/** The steps of a derivation as an ordered list. */
export function steps(derivation) {
  const list = el('ol', { class: 'steps', 'data-testid': 'steps' });
  for (const step of derivation.steps) {
    const li = el('li', { class: 'step' });
    const details = el('details', { open: '' });
    details.append(el('summary', {}, step.title));
    details.append(el('p', { class: 'explanation' }, step.explanation));
    details.append(math(step.symbolic));
    if (step.numeric) details.append(math(step.numeric));
    li.append(details);
    list.append(li);
  }
  return list;
}

/** A whole derivation: the results (prominent), the conventions, then the steps. */
/** The rows of a value for export: a matrix as is, a vector as a column, a quaternion as a row. */
export function exportRows(value) {
  if (value.kind === 'matrix') return value.rows;
  if (value.kind === 'vector') return value.values.map((v) => [v]);
  if (value.kind === 'quaternion') return [value.values];
  return [[value.value]];
}

export function renderDerivation(d, { onCopy } = {}) {
  newDerivation();
  const result = el('div', { class: 'result' });
  d.results.forEach((r, i) => {
    const fig = el('figure', { class: 'result-item', 'data-label': r.label });
    if (i === 0) fig.dataset.testid = 'result-main';
    fig.append(math(`${r.label} =`, false), valueTable(r.value, i === 0 && r.value.kind === 'matrix' ? 'result-matrix' : `result-${i}`));
    if (onCopy) {
      const button = el('button', { type: 'button', class: 'copy', 'aria-label': 'Copy this result' }, 'Copy');
      button.addEventListener('click', () => onCopy(r, button));
      fig.append(button);
    }
    result.append(fig);
  });
  const out = [result];
  if (d.warnings && d.warnings.length) {
    const box = el('div', { class: 'warnings', role: 'note', 'data-testid': 'warnings' });
    for (const w of d.warnings) box.append(el('p', {}, w));
    out.push(box);
  }
  out.push(conventions(d), steps(d));
  return out;
}

export function conventions(derivation) {
  const ul = el('ul', { class: 'result-conventions', 'aria-label': 'Conventions used' });
  for (const c of derivation.conventions) ul.append(el('li', {}, c));
  return ul;
}
