// Panel: rotate a point about a coordinate axis (the lecture's Rx, Ry, Rz). One wasm call per edit.
import { el, math, valueTable, steps, conventions } from '../render.js';

export function mountRotateAxis(core, root) {
  const form = root.querySelector('#rotate-axis-form');
  const output = root.querySelector('#rotate-axis-output');
  const fields = [...form.querySelectorAll('[data-field]')];

  function request() {
    const v = (id) => form.querySelector(`[data-field="${id}"]`).value;
    return {
      axis: form.querySelector('input[name="axis"]:checked').value,
      angle: v('angle'),
      point: [v('point.x'), v('point.y'), v('point.z')],
    };
  }

  function showError(err) {
    const field = err && typeof err === 'object' && 'field' in err ? err.field : 'request';
    const message = err && typeof err === 'object' && 'message' in err ? err.message : String(err);
    for (const input of fields) input.removeAttribute('aria-invalid');
    for (const span of form.querySelectorAll('[data-error-for]')) {
      span.textContent = span.dataset.errorFor === field ? message : '';
    }
    const input = form.querySelector(`[data-field="${field}"]`);
    if (input) input.setAttribute('aria-invalid', 'true');
    else output.prepend(el('p', { class: 'status error', role: 'alert' }, message));
    output.classList.add('stale');
  }

  function clearErrors() {
    for (const input of fields) input.removeAttribute('aria-invalid');
    for (const span of form.querySelectorAll('[data-error-for]')) span.textContent = '';
    output.classList.remove('stale');
  }

  function render(d) {
    const label = d.results[0].label;
    const matrix = d.results[0].value;
    const point = d.results.find((r) => r.label === "p'").value;
    const result = el('div', { class: 'result' });
    const m = el('figure', { class: 'result-item' });
    m.append(math(label, false), valueTable(matrix, 'matrix'));
    const p = el('figure', { class: 'result-item' });
    p.append(math("p'", false), valueTable(point, 'point-out'));
    result.append(m, p);
    output.replaceChildren(result, conventions(d), steps(d));
  }

  function update() {
    try {
      const d = core.rotateAboutAxis(request());
      clearErrors();
      render(d);
    } catch (err) {
      showError(err);
    }
  }

  form.addEventListener('input', update);
  form.addEventListener('submit', (e) => e.preventDefault());
  update();
}
