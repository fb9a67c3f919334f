// On a touch screen, a row of the keys a phone keyboard hides (π, √, °, ^, …) above it while a
// number field has the focus; a key types into that field as the keyboard would.

export function keysRow() {
  const row = document.getElementById('keys-row');
  if (!matchMedia('(pointer: coarse)').matches) return;
  let field = null;
  document.addEventListener('focusin', (e) => {
    const target = e.target;
    if (target instanceof HTMLInputElement && target.dataset.field && target.type !== 'checkbox' && target.type !== 'radio') {
      field = target;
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
