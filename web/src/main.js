// The page: one panel per operation, one wasm call per edit, errors next to their fields, and the
// last good result kept (dimmed) while the input is bad.
// The first load is the lean build (compute, computeRotation, parsePaste); everything else comes
// from the second module, fetched when idle after the first result or on first use (loadExtra).
import init, * as core from '../pkg-lite/xform3d.js';
import { el, showDerivation, exportRows } from './render.js';
import { OperationEditor, ChoosableEditor, ChainEditor, PointsEditor, setPasteReader } from './editor.js';
import { store } from './conventions.js';
import { OPERATIONS, ROTATION_OPERATIONS, PANELS, GROUPS } from './operations.js';
import { InterpolationEditor, chart, legend } from './interpolation.js';
import { readHash, permalink, saveLocal, loadLocal, cleanOptions, cleanUi, setLimits } from './state.js';
import { PRESETS } from './presets.js';

// The conventions bar's store (conventions.js): read here, written only through store.set.
const { options, ui } = store;
const COPY_KEY = 'xform3d.copyFormat';
const UNDO_KEY = 'xform3d.beforeReset';

function setUi(u) {
  store.set('ui', cleanUi(u));
  document.getElementById('opt-product').value = ui.product;
  document.getElementById('opt-sequence').value = ui.sequence;
}
const copy = { format: localStorage.getItem(COPY_KEY) || 'latex_bmatrix' };

// The second module: interpolation, the answer checker, copying and code snippets.
let extra = null;
let extraLoading = null;
function loadExtra() {
  if (!extraLoading) {
    extraLoading = import('../pkg/xform3d.js').then(async (m) => {
      await m.default();
      extra = m;
      document.body.dataset.extra = 'ready';
      return m;
    });
    // A failed fetch is tried again on the next use.
    extraLoading.catch(() => { extraLoading = null; });
  }
  return extraLoading;
}

function extraFailed(err) {
  return { field: 'request', message: `This part of the calculator could not be loaded (${err && err.message ? err.message : err}); check the connection and try again.` };
}

/** Puts `text` on the clipboard (and in the copied box, to see it), and says so on the button. */
async function writeCopy(text, button) {
  const idle = button.textContent;
  const out = document.getElementById('copied');
  out.textContent = text;
  try {
    await navigator.clipboard.writeText(text);
    button.textContent = 'Copied';
  } catch {
    button.textContent = 'Copy failed: the text is shown below';
  }
  setTimeout(() => { button.textContent = idle; }, 1500);
}

async function copyResult(r, button) {
  // Exact forms where the exact-values box is ticked (LaTeX, plain, Markdown); every decimal at
  // the Decimals setting, as shown.
  const numbers = options.exact ? 'exact' : 'rounded';
  let m;
  try {
    m = await loadExtra();
  } catch (err) {
    button.textContent = extraFailed(err).message;
    return;
  }
  const text = m.exportValue({ rows: exportRows(r.value), format: copy.format, numbers, precision: options.precision });
  await writeCopy(text, button);
}

/** The panel's inputs as shown: each field's label and what was typed (for the copied
 * derivation's "Given"; the core escapes them). */
function givens(panel) {
  const out = [];
  for (const input of panel.section.querySelectorAll('form [data-field]')) {
    if (input.closest('[hidden]') || input.type === 'checkbox' || input.type === 'radio') continue;
    const text = String(input.value ?? '');
    if (!text.trim() || input.localName === 'textarea') continue;
    const named = input.labels && input.labels[0] ? input.labels[0].textContent : input.getAttribute('aria-label');
    out.push({ label: (named || input.dataset.field).replace(/\s+/g, ' ').trim(), text, field: input.dataset.field });
  }
  return out;
}

/** The derivation on the page, copied as LaTeX (a document pdflatex compiles) or, where Copy as
 * is Markdown, as Markdown; `step` copies that step alone. One call into the core, on click. */
async function copyDerivation(panel, button, step) {
  if (!panel.lastCopy) return;
  const kind = copy.format === 'markdown' ? 'markdown' : 'latex';
  try {
    const { half, request } = panel.lastCopy;
    const m = await loadExtra().catch((err) => { throw extraFailed(err); });
    const text = m.copyDerivation(half, request, kind, panelTitle(panel.spec), givens(panel), step);
    await writeCopy(text, button);
  } catch (err) {
    showError(panel, err);
  }
}

function copyActions(panel) {
  return {
    onCopy: copyResult,
    onCopyStep: (k, button) => copyDerivation(panel, button, k),
    onCopyDerivation: (button) => copyDerivation(panel, button),
  };
}
const panels = new Map();

function panelTitle(p) {
  return p.title || (p.op ? OPERATIONS[p.op] : ROTATION_OPERATIONS[p.rotation]).title;
}

function showError(panel, err) {
  const field = err && typeof err === 'object' && 'field' in err ? String(err.field) : 'request';
  const message = err && typeof err === 'object' && 'message' in err ? String(err.message) : String(err);
  const root = panel.section;
  for (const input of root.querySelectorAll('[aria-invalid]')) input.removeAttribute('aria-invalid');
  for (const span of root.querySelectorAll('[data-error-for]')) span.textContent = '';
  // The field itself, else the nearest enclosing box (items.2, of), else the panel.
  let target = null;
  for (let f = field; f && !target; f = f.includes('.') ? f.slice(0, f.lastIndexOf('.')) : '') {
    target = root.querySelector(`[data-error-for="${CSS.escape(f)}"]`);
  }
  (target || panel.panelError).textContent = message;
  const input = root.querySelector(`[data-field="${CSS.escape(field)}"]`);
  if (input) input.setAttribute('aria-invalid', 'true');
  panel.output.classList.add('stale');
  showReadings(panel, []);
}

/** Beside each field that holds an expression, the value the core read it as (`asin(0.5)` → = 30°),
 * so that a unit slip shows before it costs an answer. */
function showReadings(panel, readings) {
  const root = panel.section;
  for (const span of root.querySelectorAll('.reading')) span.remove();
  for (const r of readings || []) {
    const input = root.querySelector(`[data-field="${CSS.escape(r.field)}"]`);
    if (!input) continue;
    const span = el('span', { class: 'reading', 'data-reading-for': r.field, 'data-testid': 'reading' });
    const field = input.closest('.field');
    if (field) {
      span.textContent = r.shown;
      field.append(span);
    } else {
      const box = input.closest('fieldset');
      if (!box) continue;
      span.textContent = `${input.getAttribute('aria-label') || r.field}: ${input.value.trim()} ${r.shown}`;
      box.append(span);
    }
  }
}

function clearErrors(panel) {
  for (const input of panel.section.querySelectorAll('[aria-invalid]')) input.removeAttribute('aria-invalid');
  for (const span of panel.section.querySelectorAll('[data-error-for]')) span.textContent = '';
  panel.output.classList.remove('stale');
}

function panelState(panel) {
  const st = { editor: panel.editor.getState() };
  if (panel.points) st.points = panel.points.getState();
  return st;
}

function applyPanelState(panel, st) {
  if (!st || typeof st !== 'object') throw new Error('bad panel state');
  panel.editor.setState(st.editor);
  if (panel.points && st.points !== undefined) panel.points.setState(st.points);
  panel.computed = false;
}

/** Saves a panel's inputs (when given) with the options and the conventions bar. */
function remember(panel) {
  const all = loadLocal() || {};
  if (panel) all[panel.id] = panelState(panel);
  all.options = options;
  all.ui = ui;
  saveLocal(all);
}

/** The conventions bar's product switch applies to the algebra panel's product. */
function withProduct(operation) {
  if (operation.op === 'algebra' && operation.kind === 'product' && ui.product === 'lecture') {
    return { ...operation, kind: 'lecture_product' };
  }
  return operation;
}

function update(panel) {
  try {
    const operation = withProduct(panel.editor.operation());
    if (panel.interpolation) {
      if (!extra) {
        // The interpolation lives in the second module: computed as soon as it is here.
        panel.output.classList.add('stale');
        loadExtra().then(() => update(panel), (err) => showError(panel, extraFailed(err)));
        return;
      }
      const t0 = performance.now();
      const r = extra.interpolate({ operation, options });
      performance.measure('xform3d:compute', { start: t0 });
      clearErrors(panel);
      showReadings(panel, r.derivation.readings);
      remember(panel);
      const t = panel.editor.tValue();
      panel.lastCurves = r.curves;
      if (panel.view) panel.view.updatePaths(r.curves, t);
      const charts = el('div', { class: 'charts' });
      charts.append(chart(r.curves, 'angle', 'Angle turned from keyframe 1', '°', t), chart(r.curves, 'speed', 'Angular speed', '°/unit t', t), legend(r.curves));
      panel.lastCopy = { half: 'interpolation', request: { operation, options } };
      showDerivation(panel.output, r.derivation, copyActions(panel), { before: [charts] });
      return;
    }
    const request = panel.points ? { operation, options, points: panel.points.points } : { operation, options };
    const t0 = performance.now();
    const d = panel.points ? core.compute(request) : core.computeRotation(request);
    // The one call into the core per edit, timed for the speed spec.
    performance.measure('xform3d:compute', { start: t0 });
    clearErrors(panel);
    showReadings(panel, d.readings);
    panel.lastRequest = request;
    panel.lastCopy = { half: panel.points ? 'transform' : 'rotation', request };
    remember(panel);
    panel.lastDerivation = d;
    if (panel.view) panel.view.update(viewData(d));
    showDerivation(panel.output, d, copyActions(panel), { after: extras(panel, d, operation) });
    // The verdict follows the inputs: an answer checked before an edit is checked again.
    if (panel.runCheck) panel.runCheck();
  } catch (err) {
    showError(panel, err);
  }
}

/** The inputs as one line, for paper (the print stylesheet shows it instead of the form): written
 * when the page is about to be printed, not on every edit. */
function statement(panel) {
  const text = `Given: ${givens(panel).map((g) => `${g.label} = ${g.text}`).join(', ')}`;
  if (panel.statement.textContent !== text) panel.statement.textContent = text;
}

/** Under the steps: reproduce-in-code snippets for rotations, made only when opened (so an edit
 * stays one call into the core). */
function extras(panel, d, operation) {
  let request = null;
  if (operation.op === 'euler' && d.steps[0] && d.steps[0].values[0]) {
    const degrees = d.steps[0].values[0].value.values.map((r) => (r * 180) / Math.PI);
    request = { euler: { sequence: operation.sequence, degrees } };
  } else if (operation.op === 'convert' && d.results[0] && d.results[0].value.kind === 'quaternion') {
    request = { quaternion: d.results[0].value.xyzw };
  }
  if (!request) return [];
  const box = el('details', { class: 'snippets', 'data-testid': 'snippets' });
  box.append(el('summary', {}, 'Reproduce in scipy, glam or three.js'));
  box.addEventListener('toggle', () => {
    if (!box.open || box.dataset.filled) return;
    box.dataset.filled = 'true';
    loadExtra().then((m) => {
      const snip = m.snippets(request);
      for (const [name, code] of [['scipy', snip.scipy], ['glam (Rust)', snip.glam], ['three.js', snip.threejs]]) {
        box.append(el('h4', {}, name), el('pre', {}, code));
      }
    }).catch((err) => {
      box.append(el('p', { class: 'field-error' }, err && err.message ? err.message : String(err)));
    });
  });
  return [box];
}

/** What the 3D view shows for a transformation's derivation. */
function viewData(d) {
  // Values found by the core's stable keys, never by their (display-only) labels.
  const value = (key) => {
    for (const s of d.steps) for (const n of s.values) if (n.key === key) return n.value.values;
    return undefined;
  };
  const rows = d.results[0].value.rows;
  const points = d.results.filter((r) => (r.key || '').startsWith('point.')).map((r) => r.value.values.slice(0, 3));
  const p0 = value('p0');
  const u = value('axis');
  const line = p0 && u ? [p0, p0.map((c, i) => c + u[i])] : undefined;
  return { rows, points, line, pivot: value('pivot') };
}

/** The "Show in 3D" control: three.js is fetched only when it is first opened. */
function viewControl(panel) {
  const box = el('div', { class: 'view3d', 'data-testid': 'view3d' });
  const button = el('button', { type: 'button' }, 'Show in 3D');
  const status = el('p', { class: 'hint', role: 'status' });
  const holder = el('div', { class: 'view3d-canvas' });
  button.addEventListener('click', async () => {
    if (panel.view) {
      holder.hidden = !holder.hidden;
      button.textContent = holder.hidden ? 'Show in 3D' : 'Hide the 3D view';
      return;
    }
    button.disabled = true;
    status.textContent = 'Loading the 3D view…';
    try {
      const { View3D } = await import('./view3d.js');
      panel.view = new View3D(holder);
      if (panel.interpolation && panel.lastCurves) panel.view.updatePaths(panel.lastCurves, panel.editor.tValue());
      else if (panel.lastDerivation) panel.view.update(viewData(panel.lastDerivation));
      status.textContent = panel.interpolation
        ? 'The paths of the z axis tip under LERP (red), SLERP (blue) and SQUAD (green); the F turns with SLERP as t moves. Drag to orbit.'
        : 'Grey: before; blue: after. Drag to orbit, scroll to zoom.';
      button.textContent = 'Hide the 3D view';
    } catch (err) {
      status.textContent = `The 3D view could not start here (it needs WebGL): ${err && err.message ? err.message : err}`;
    } finally {
      button.disabled = false;
    }
  });
  box.append(button, status, holder);
  return box;
}

/** The "check my answer" box of a panel. */
function checker(panel, half) {
  const box = el('div', { class: 'checker' });
  const id = `${panel.id}-answer`;
  const area = el('textarea', { id, rows: '3', spellcheck: 'false', 'data-testid': 'answer', placeholder: 'Paste your matrix, quaternion or angles: [a b; c d], [[a, b], [c, d]], \\begin{bmatrix}…, 1 0 0 …' });
  const verdict = el('p', { class: 'verdict', role: 'status', 'data-testid': 'verdict' });
  const run = () => {
    if (!area.value.trim() || !panel.lastRequest) { verdict.textContent = ''; verdict.className = 'verdict'; return; }
    if (!extra) {
      verdict.textContent = 'Loading the answer checker…';
      loadExtra().then(run, (err) => { verdict.textContent = extraFailed(err).message; verdict.className = 'verdict error'; });
      return;
    }
    try {
      const v = extra.checkAnswer({ half, request: panel.lastRequest, answer: area.value });
      verdict.textContent = `${v.message} (read as ${v.format})`;
      verdict.className = `verdict ${v.kind}`;
    } catch (err) {
      verdict.textContent = err && err.message ? err.message : String(err);
      verdict.className = 'verdict error';
    }
  };
  area.addEventListener('input', run);
  box.append(el('label', { for: id }, 'Check my answer (against the first result)'), area, verdict);
  panel.runCheck = run;
  return box;
}

function buildPanel(p) {
  const section = el('section', { class: 'panel', id: `panel-${p.id}`, 'aria-labelledby': `title-${p.id}`, hidden: '' });
  section.append(el('h2', { id: `title-${p.id}` }, panelTitle(p)));
  const presets = PRESETS[p.id] || [];
  // Which lecture example is on the page (named until the inputs are edited).
  const loaded = el('span', { class: 'hint', role: 'status', 'data-testid': 'example-loaded' });
  if (presets.length) {
    const id = `${p.id}-preset`;
    const select = el('select', { id, 'data-testid': 'preset' });
    select.append(el('option', { value: '' }, 'Choose a worked example…'));
    presets.forEach(([name], i) => select.append(el('option', { value: String(i) }, name)));
    // A click or a tap applies the example at once; arrow keys on the closed list only move the
    // choice (Chromium would fire change on each), applied with Enter or on leaving the list.
    let moved = false;
    select.addEventListener('keydown', (e) => {
      if (['ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown'].includes(e.key)) moved = true;
      if (e.key === 'Enter' && moved) {
        moved = false;
        select.dispatchEvent(new Event('change'));
      }
    });
    select.addEventListener('blur', () => {
      if (moved) {
        moved = false;
        select.dispatchEvent(new Event('change'));
      }
    });
    select.addEventListener('change', () => {
      if (moved) return;
      const chosen = presets[Number(select.value)];
      if (!chosen) return;
      applyPanelState(panel, chosen[1]);
      update(panel);
      select.value = '';
      // Which example is on the page, until the inputs are edited.
      loaded.textContent = `Showing the lecture example: ${chosen[0]}`;
    });
    const wrap = el('div', { class: 'presets' });
    wrap.append(el('label', { for: id }, 'Lecture examples'), select, loaded);
    section.append(wrap);
  }
  const form = el('form', { class: 'inputs', autocomplete: 'off', novalidate: '' });
  form.addEventListener('submit', (e) => e.preventDefault());
  const panel = { id: p.id, spec: p, section, exampleLoaded: loaded };
  const changed = () => {
    if (panel.exampleLoaded) panel.exampleLoaded.textContent = '';
    update(panel);
  };
  if (p.interpolation) {
    panel.interpolation = true;
    panel.editor = new InterpolationEditor({ base: p.id, onChange: changed });
  } else if (p.composite === 'chain') {
    panel.editor = new ChainEditor({ base: p.id, onChange: changed });
  } else if (p.composite) {
    const inner = new ChoosableEditor({ prefix: 'of', base: p.id, op: p.composite === 'inverse' ? 'pivot' : 'matrix', label: p.composite === 'inverse' ? 'Invert' : 'Decompose', onChange: changed, chain: true });
    if (p.composite === 'decompose') {
      inner.build('matrix', {
        rows: [['2', '-1', '0', '4'], ['1', '2', '0.5', '-1'], ['0', '0', '3', '2'], ['0', '0', '0', '1']],
      });
    }
    panel.editor = {
      element: inner.element,
      operation: () => ({ op: p.composite, of: inner.operation() }),
      getState: () => inner.getState(),
      setState: (st) => inner.setState(st),
    };
  } else {
    panel.editor = new OperationEditor({ op: p.op || p.rotation, base: p.id, onChange: changed });
  }
  if (!p.rotation && !p.interpolation) panel.points = new PointsEditor({ base: p.id, onChange: changed });
  panel.panelError = el('p', { class: 'field-error panel-error', role: 'alert', 'data-error-for': 'result' });
  form.append(panel.editor.element);
  if (panel.points) form.append(panel.points.element);
  if (!p.interpolation) panel.checkBox = checker(panel, p.rotation ? 'rotation' : 'transform');
  panel.output = el('div', { class: 'output', 'aria-live': 'polite', 'data-testid': 'output' });
  panel.statement = el('p', { class: 'print-statement', 'data-testid': 'print-statement' });
  section.append(form, panel.statement, panel.panelError, panel.output);
  if (panel.points || panel.interpolation) section.append(viewControl(panel));
  if (panel.checkBox) section.append(panel.checkBox);
  panel.update = () => update(panel);
  return panel;
}

function show(id) {
  const target = panels.has(id) ? id : PANELS[0].id;
  for (const [pid, panel] of panels) {
    const active = pid === target;
    panel.section.hidden = !active;
    panel.tab.setAttribute('aria-current', active ? 'page' : 'false');
    if (active && !panel.computed) {
      panel.update();
      panel.computed = true;
    }
  }
}

function buildOptions() {
  const unit = document.getElementById('opt-unit');
  const precision = document.getElementById('opt-precision');
  unit.addEventListener('change', () => store.set('options', { angle_unit: unit.value }));
  const exact = document.getElementById('opt-exact');
  exact.addEventListener('change', () => store.set('options', { exact: exact.checked }));
  const format = document.getElementById('opt-copy');
  format.value = copy.format;
  format.addEventListener('change', () => {
    copy.format = format.value;
    localStorage.setItem(COPY_KEY, format.value);
  });
  const linkButton = document.getElementById('permalink');
  linkButton.addEventListener('click', async () => {
    const id = panels.has(currentPanel()) ? currentPanel() : PANELS[0].id;
    // The link is copied, not left in the address bar: a link there would win over later edits
    // at the next reload.
    const url = new URL(permalink(id, { ...panelState(panels.get(id)), options, ui }), location.href).href;
    document.getElementById('copied').textContent = url;
    let said = 'Link copied';
    try {
      await navigator.clipboard.writeText(url);
    } catch {
      said = 'Link shown below (copying was refused)';
    }
    linkButton.textContent = said;
    setTimeout(() => { linkButton.textContent = 'Permalink'; }, 2000);
  });
  document.getElementById('reset').addEventListener('click', () => {
    // Undoable: the inputs are kept aside until the page has been reloaded once.
    const all = loadLocal();
    if (all) localStorage.setItem(UNDO_KEY, JSON.stringify(all));
    localStorage.removeItem('xform3d.state');
    history.replaceState(null, '', `#${panels.has(currentPanel()) ? currentPanel() : PANELS[0].id}`);
    location.reload();
  });
  const product = document.getElementById('opt-product');
  product.addEventListener('change', () => {
    store.set('ui', { product: product.value });
    remember();
  });
  const sequence = document.getElementById('opt-sequence');
  sequence.addEventListener('change', () => {
    const value = sequence.value.trim().slice(0, 16);
    // The Euler sequence of every panel that has one follows the bar (a restored state keeps
    // each panel's own), before the store's change computes the panel shown.
    followSequence(value);
    store.set('ui', { sequence: value });
    remember();
    // Computes the panel shown if the store's change has not (the bar's sequence was already
    // this one, but a panel's was not).
    show(currentPanel());
  });
  const order = document.getElementById('opt-order');
  order.addEventListener('change', () => store.set('options', { quat_order: order.value }));
  precision.addEventListener('input', () => {
    const n = Number.parseInt(precision.value, 10);
    if (Number.isInteger(n) && n >= 1 && n <= 15) store.set('options', { precision: n });
  });
}

/**
 * The panels follow the conventions store: every change is a new computation of the panel shown
 * (the others when they are next shown); a new quaternion order or product redraws the editors
 * that depend on it; the bar's summary line follows.
 */
function followConventions() {
  store.subscribe((part, changed) => {
    if (changed.includes('quat_order')) {
      for (const p of panels.values()) if (p.editor.render) p.editor.render();
    }
    if (changed.includes('product')) {
      const algebra = panels.get('algebra');
      if (algebra) algebra.editor.render();
    }
    for (const p of panels.values()) p.computed = false;
    summarise();
    if (document.body.dataset.ready) show(currentPanel());
  });
}

function followSequence(sequence) {
  // The Euler sequence of every panel that has one follows the bar (each can still be edited).
  const set = (panel, field, value) => {
    const st = panel.editor.getState();
    const target = st.values ? st.values : st;
    if (field in target) {
      target[field] = value;
      try { panel.editor.setState(st.values ? st : target); } catch { /* keep the panel as it was */ }
      panel.computed = false;
    }
  };
  for (const panel of panels.values()) {
    if (panel.interpolation) {
      const st = panel.editor.getState();
      st.sequence = sequence;
      try { panel.editor.setState(st); } catch { /* keep it */ }
    } else if (panel.editor.getState) {
      set(panel, 'sequence', sequence);
      set(panel, 'to_sequence', sequence);
    }
  }
}

function currentPanel() {
  try {
    return readHash(location.hash).panel;
  } catch {
    return location.hash.slice(1).split('?')[0];
  }
}

/** The conventions bar, closed, as one line: what every panel currently assumes. */
function summarise() {
  const parts = [
    options.angle_unit === 'deg' ? 'degrees' : 'radians',
    options.quat_order === 'xyzw' ? 'x y z w' : 'w x y z',
    ui.product === 'hamilton' ? 'Hamilton' : "the lecture's qq′",
    ui.sequence,
    options.exact ? 'exact' : 'decimals only',
    `${options.precision} decimals`,
  ];
  document.getElementById('conventions-summary').textContent = parts.join(' · ');
}

function setOptions(o) {
  store.set('options', cleanOptions(o));
  document.getElementById('opt-unit').value = options.angle_unit;
  document.getElementById('opt-order').value = options.quat_order;
  document.getElementById('opt-precision').value = String(options.precision);
  document.getElementById('opt-exact').checked = options.exact;
}

function notice(text) {
  const box = document.getElementById('notice');
  box.textContent = text;
  box.hidden = !text;
}

/** A permalink in the address bar, if there is one: validated, else the defaults and a notice. */
function applyHash() {
  let parsed;
  try {
    parsed = readHash(location.hash);
  } catch (err) {
    notice(`This link could not be read (${err.message}), so the defaults are shown.`);
    return;
  }
  if (!parsed.state) return;
  const panel = panels.get(parsed.panel);
  try {
    if (!panel) throw new Error(`there is no panel “${String(parsed.panel).slice(0, 40)}”`);
    setOptions(parsed.state.options || {});
    setUi(parsed.state.ui || {});
    applyPanelState(panel, parsed.state);
    notice('');
    // Applied: the inputs are now the page's own (saved as they are edited), so the link leaves
    // the address bar; a reload after an edit keeps the edit.
    history.replaceState(null, '', `#${parsed.panel}`);
    remember(panel);
  } catch (err) {
    notice(`This link could not be read (${err.message}), so the defaults are shown.`);
  }
}

/** The last state of every panel from localStorage, then the permalink (which wins). */
function restore() {
  const all = loadLocal();
  if (all) {
    setOptions(all.options || {});
    setUi(all.ui || {});
    for (const [id, panel] of panels) {
      if (all[id]) {
        try {
          applyPanelState(panel, all[id]);
        } catch {
          // A stale or damaged entry: that panel keeps its defaults.
        }
      }
    }
  }
  applyHash();
  offerUndo();
}

/** After "Reset", once: the inputs from before it, one click away. */
function offerUndo() {
  let before = null;
  try {
    before = localStorage.getItem(UNDO_KEY);
    localStorage.removeItem(UNDO_KEY);
  } catch {
    return;
  }
  if (!before) return;
  const box = document.getElementById('notice');
  const undo = el('button', { type: 'button', 'data-testid': 'undo-reset' }, 'Undo the reset');
  undo.addEventListener('click', () => {
    try {
      saveLocal(JSON.parse(before));
    } catch {
      // A damaged copy: the reset stands.
    }
    location.reload();
  });
  box.replaceChildren("Every panel was reset to the lecture's examples. ", undo);
  box.hidden = false;
}

/**
 * On a touch screen, a row of the keys a phone keyboard hides (π, √, °, ^, …) above it while
 * a number field has the focus; a key types into that field as the keyboard would.
 */
function keysRow() {
  const row = document.getElementById('keys-row');
  if (!matchMedia('(pointer: coarse)').matches) return;
  let field = null;
  document.addEventListener('focusin', (e) => {
    const t = e.target;
    if (t instanceof HTMLInputElement && t.dataset.field && t.type !== 'checkbox' && t.type !== 'radio') {
      field = t;
      row.hidden = false;
    }
  });
  document.addEventListener('focusout', (e) => {
    if (e.target === field && !row.contains(e.relatedTarget)) setTimeout(() => { if (document.activeElement !== field) row.hidden = true; }, 0);
  });
  // pointerdown, not click: the field keeps the focus (and the phone its keyboard).
  row.addEventListener('pointerdown', (e) => {
    const key = e.target.closest('button');
    if (!key || !field) return;
    e.preventDefault();
    const start = field.selectionStart ?? field.value.length;
    const end = field.selectionEnd ?? start;
    field.setRangeText(key.dataset.insert, start, end, 'end');
    field.dispatchEvent(new Event('input', { bubbles: true }));
  });
}

async function start() {
  const status = document.getElementById('status');
  // The math font (style.css) is fetched while the core loads, not at the first formula: the
  // page then makes no request after it is ready. Failing to load it leaves the font stack.
  document.fonts.load('16px "XForm Latin Modern Math"', '[∑]').catch(() => {});
  try {
    await init();
  } catch (err) {
    status.textContent = `The calculator could not start: ${err}`;
    return;
  }
  status.remove();
  setPasteReader((text) => core.parsePaste(text, options.angle_unit));
  setLimits(core.limits());
  const nav = document.getElementById('panels-nav');
  const main = document.getElementById('panels');
  // The menu, grouped as the lecture groups its topics (each group named for screen readers);
  // each link's full name on hover.
  const groups = new Map(GROUPS.map(([id, name]) => {
    const g = el('div', { class: 'group', role: 'group', 'aria-label': name });
    g.append(el('span', { class: 'group-name', 'aria-hidden': 'true' }, name));
    nav.append(g);
    return [id, g];
  }));
  for (const p of PANELS) {
    const panel = buildPanel(p);
    const tab = el('a', { href: `#${p.id}`, class: 'tab', 'data-panel': p.id, title: panelTitle(p) }, p.short || panelTitle(p));
    panel.tab = tab;
    groups.get(p.group).append(tab);
    main.append(panel.section);
    panels.set(p.id, panel);
  }
  buildOptions();
  followConventions();
  const forPaper = () => { for (const p of panels.values()) if (!p.section.hidden) statement(p); };
  window.addEventListener('beforeprint', forPaper);
  matchMedia('print').addEventListener('change', (e) => { if (e.matches) forPaper(); });
  keysRow();
  document.getElementById('skip').addEventListener('click', (e) => {
    const first = document.querySelector('section.panel:not([hidden]) form.inputs input[data-field], section.panel:not([hidden]) form.inputs select');
    if (!first) return;
    e.preventDefault();
    first.focus();
  });
  summarise();
  restore();
  window.addEventListener('hashchange', () => { applyHash(); show(currentPanel()); });
  show(currentPanel());
  document.body.dataset.ready = 'true';
  // For the speed spec (tests/e2e/speed.spec.js): when the first result was on the page. Then,
  // when the page is idle, the second module.
  requestAnimationFrame(() => setTimeout(() => {
    performance.mark('xform3d:first-result');
    (window.requestIdleCallback || ((f) => setTimeout(f, 300)))(() => {
      // Offline after this visit (dist/sw.js, made at build time; not from disk or the dev server).
      if (import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol.startsWith('http')) {
        navigator.serviceWorker.register('./sw.js').catch(() => {});
      }
      loadExtra().catch(() => {});
    });
  }, 0));
}

start();
