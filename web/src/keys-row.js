// On a touch screen, a row of the keys a phone keyboard hides (π, √, °, ^, …) above it while a
// number field has the focus; a key types into that field as the keyboard would.

/** The field being typed in and its panel's result both above the row of keys (and the
 * keyboard under it, which shrinks the visual viewport): scrolled up by what the row covers,
 * as long as the field stays on screen. */
function keepInView(field, row) {
  const result = field.closest('section.panel')?.querySelector('[data-testid="result-main"]');
  const bottom = window.visualViewport ? window.visualViewport.height : innerHeight;
  const keys = Math.min(row.getBoundingClientRect().top, bottom);
  const f = field.getBoundingClientRect();
  const r = result ? result.getBoundingClientRect() : f;
  // The result below the field (interpolation's t on a phone), or the field itself, covered.
  const lowest = Math.max(f.bottom, r.top > f.top ? Math.min(r.bottom, r.top + 80) : f.bottom);
  const by = Math.min(lowest - keys + 8, f.top - 8);
  if (by > 0) window.scrollBy(0, by);
}

export function keysRow() {
  const row = document.getElementById('keys-row');
  if (!matchMedia('(pointer: coarse)').matches) return;
  let field = null;
  document.addEventListener('focusin', (e) => {
    const target = e.target;
    if (target instanceof HTMLInputElement && target.dataset.field && target.type !== 'checkbox' && target.type !== 'radio') {
      field = target;
      row.hidden = false;
      requestAnimationFrame(() => keepInView(target, row));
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
