// Rendering of the core's step model. User text never reaches the DOM as HTML: numbers and labels
// come from the core, text goes through textContent, and formulas arrive as MathML Core that the
// core drew from its own formula tree (crate/src/math.rs: every element closed, every text
// escaped). The page only turns that markup into nodes with an XML parser (no HTML parsing, no
// script, no inline style: the strict CSP holds); the browser lays out MathML itself.

export function el(tag, attrs = {}, text) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}

const xml = new DOMParser();

// Symbolic formulas and labels repeat from one edit to the next: parse each once and clone it.
const cache = new Map();
const CACHE_SIZE = 600;

function mathNode(markup) {
  let node = cache.get(markup);
  if (!node) {
    const doc = xml.parseFromString(markup, 'application/xml');
    const root = doc.documentElement;
    node = root.localName === 'math' && !doc.getElementsByTagName('parsererror').length
      ? document.importNode(root, true)
      : el('span', { class: 'math-error' }, 'This formula could not be drawn.');
    if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value);
    cache.set(markup, node);
  }
  return node.cloneNode(true);
}

/** A formula from the core's MathML (`display`: a block that may scroll sideways). */
export function math(markup, display = true) {
  // Display formulas may scroll sideways on narrow screens: focusable, so the keyboard can too.
  const holder = el('div', display ? { class: 'math display', tabindex: '0' } : { class: 'math' });
  holder.append(mathNode(markup));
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

/** A small Copy button that runs `action(button)`. */
function copyButton(label, action, { text = 'Copy', ...attrs } = {}) {
  const button = el('button', { type: 'button', class: 'copy', 'aria-label': label, ...attrs }, text);
  button.addEventListener('click', () => action(button));
  return button;
}

/** The steps of a derivation as an ordered list (each with a Copy button when `onCopyStep`). */
export function steps(derivation, { onCopyStep } = {}) {
  const list = el('ol', { class: 'steps', 'data-testid': 'steps' });
  derivation.steps.forEach((step, k) => {
    const li = el('li', { class: 'step' });
    const details = el('details', { open: '' });
    details.append(el('summary', {}, step.title));
    if (onCopyStep) details.append(copyButton(`Copy step ${k + 1}`, (b) => onCopyStep(k, b), { class: 'copy step-copy', 'data-testid': 'copy-step' }));
    details.append(el('p', { class: 'explanation' }, step.explanation));
    for (const formula of step.mathml) details.append(math(formula));
    li.append(details);
    list.append(li);
  });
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

export function renderDerivation(d, { onCopy, onCopyStep, onCopyDerivation } = {}) {
  const result = el('div', { class: 'result' });
  d.results.forEach((r, i) => {
    const fig = el('figure', { class: 'result-item', 'data-label': r.label });
    if (i === 0) fig.dataset.testid = 'result-main';
    fig.append(math(r.mathml, false), valueTable(r.value, i === 0 && r.value.kind === 'matrix' ? 'result-matrix' : `result-${i}`));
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
  out.push(conventions(d));
  if (onCopyDerivation) {
    const bar = el('div', { class: 'derivation-copy' });
    bar.append(copyButton('Copy the derivation', onCopyDerivation, { text: 'Copy the derivation', 'data-testid': 'copy-derivation' }));
    out.push(bar);
  }
  out.push(steps(d, { onCopyStep }));
  return out;
}

export function conventions(derivation) {
  const ul = el('ul', { class: 'result-conventions', 'aria-label': 'Conventions used' });
  for (const c of derivation.conventions) ul.append(el('li', {}, c));
  return ul;
}
