// The page: one panel per operation, one wasm call per edit, errors next to their fields, and the
// last good result kept (dimmed) while the input is bad.
import init, * as core from '../pkg/xform3d.js';
import { el, renderDerivation } from './render.js';
import { OperationEditor, ChoosableEditor, ChainEditor, PointsEditor, setUnitText, setQuatOrder } from './editor.js';
import { OPERATIONS, ROTATION_OPERATIONS, PANELS } from './operations.js';
import { InterpolationEditor, chart, legend } from './interpolation.js';

const options = { angle_unit: 'deg', precision: 6, quat_order: 'xyzw' };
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
}

function clearErrors(panel) {
  for (const input of panel.section.querySelectorAll('[aria-invalid]')) input.removeAttribute('aria-invalid');
  for (const span of panel.section.querySelectorAll('[data-error-for]')) span.textContent = '';
  panel.output.classList.remove('stale');
}

function update(panel) {
  try {
    const operation = panel.editor.operation();
    if (panel.interpolation) {
      const r = core.interpolate({ operation, options });
      clearErrors(panel);
      const t = panel.editor.tValue();
      const charts = el('div', { class: 'charts' });
      charts.append(chart(r.curves, 'angle', 'Angle turned from keyframe 1', '°', t), chart(r.curves, 'speed', 'Angular speed', '°/unit t', t), legend());
      panel.output.replaceChildren(charts, ...renderDerivation(r.derivation));
      return;
    }
    const d = panel.points
      ? core.compute({ operation, options, points: panel.points.points })
      : core.computeRotation({ operation, options });
    clearErrors(panel);
    panel.output.replaceChildren(...renderDerivation(d));
  } catch (err) {
    showError(panel, err);
  }
}

function buildPanel(p) {
  const section = el('section', { class: 'panel', id: `panel-${p.id}`, 'aria-labelledby': `title-${p.id}`, hidden: '' });
  section.append(el('h2', { id: `title-${p.id}` }, panelTitle(p)));
  const form = el('form', { class: 'inputs', autocomplete: 'off', novalidate: '' });
  form.addEventListener('submit', (e) => e.preventDefault());
  const panel = { id: p.id, section };
  const changed = () => update(panel);
  if (p.interpolation) {
    panel.interpolation = true;
    panel.editor = new InterpolationEditor({ base: p.id, onChange: changed });
  } else if (p.composite === 'chain') {
    panel.editor = new ChainEditor({ base: p.id, onChange: changed });
  } else if (p.composite) {
    const inner = new ChoosableEditor({ prefix: 'of', base: p.id, op: p.composite === 'inverse' ? 'pivot' : 'matrix', label: p.composite === 'inverse' ? 'Invert' : 'Decompose', onChange: changed });
    if (p.composite === 'decompose') {
      inner.build('matrix', {
        rows: [['2', '-1', '0', '4'], ['1', '2', '0.5', '-1'], ['0', '0', '3', '2'], ['0', '0', '0', '1']],
      });
    }
    panel.editor = { element: inner.element, operation: () => ({ op: p.composite, of: inner.operation() }) };
  } else {
    panel.editor = new OperationEditor({ op: p.op || p.rotation, base: p.id, onChange: changed });
  }
  if (!p.rotation && !p.interpolation) panel.points = new PointsEditor({ base: p.id, onChange: changed });
  panel.panelError = el('p', { class: 'field-error panel-error', role: 'alert', 'data-error-for': 'result' });
  form.append(panel.editor.element);
  if (panel.points) form.append(panel.points.element);
  panel.output = el('div', { class: 'output', 'aria-live': 'polite', 'data-testid': 'output' });
  section.append(form, panel.panelError, panel.output);
  panel.update = changed;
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
  unit.addEventListener('change', () => {
    options.angle_unit = unit.value;
    setUnitText(unit.value === 'deg' ? '(degrees)' : '(radians)');
    for (const p of panels.values()) p.computed = false;
    show(location.hash.slice(1));
  });
  const order = document.getElementById('opt-order');
  order.addEventListener('change', () => {
    options.quat_order = order.value;
    setQuatOrder(order.value);
    for (const p of panels.values()) {
      if (p.editor.render) p.editor.render();
      p.computed = false;
    }
    show(location.hash.slice(1));
  });
  precision.addEventListener('input', () => {
    const n = Number.parseInt(precision.value, 10);
    if (Number.isInteger(n) && n >= 1 && n <= 15) {
      options.precision = n;
      for (const p of panels.values()) p.computed = false;
      show(location.hash.slice(1));
    }
  });
}

async function start() {
  const status = document.getElementById('status');
  try {
    await init();
  } catch (err) {
    status.textContent = `The calculator could not start: ${err}`;
    return;
  }
  status.remove();
  const nav = document.getElementById('panels-nav');
  const main = document.getElementById('panels');
  for (const p of PANELS) {
    const panel = buildPanel(p);
    const tab = el('a', { href: `#${p.id}`, class: 'tab', 'data-panel': p.id }, panelTitle(p));
    panel.tab = tab;
    nav.append(tab);
    main.append(panel.section);
    panels.set(p.id, panel);
  }
  buildOptions();
  window.addEventListener('hashchange', () => show(location.hash.slice(1)));
  show(location.hash.slice(1));
  document.body.dataset.ready = 'true';
}

start();
