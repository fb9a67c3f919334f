// The conventions bar: its labels and choices from the schema, its controls writing the
// conventions store (conventions.js), the "Copy as" format, the permalink and reset buttons, and
// its summary line while it is closed.
import { el } from './dom.js';
import { store } from './conventions.js';
import { CONVENTIONS } from './operations.js';
import { shareLink, loadLocal, cleanOptions, cleanUi, conventionOk, limit } from './state.js';
import { t } from './i18n.js';
import { KEYS, read, remove, write, writeJson } from './storage.js';

const { options, ui } = store;

/** The "Copy as" format: the one chosen before, else the schema's default. */
const copy = {
  format: conventionOk(CONVENTIONS.copy, read(KEYS.copyFormat)) ? read(KEYS.copyFormat) : CONVENTIONS.copy.value,
  rounded: read(KEYS.copyRounded) === '1',
};

export function copyFormat() {
  return copy.format;
}

/** How a copy writes its numbers: code (NumPy, MATLAB, Mathematica, CSV, JSON) at full
 * precision, the shortest digits that read back as the same f64, unless the student ticked
 * "rounded"; LaTeX, plain text and Markdown as the page shows them (exact forms where the
 * exact box is ticked, else the Decimals setting). */
export function copyNumbers(format, exact) {
  if (['numpy', 'matlab', 'mathematica', 'csv', 'json'].includes(format)) return copy.rounded ? 'rounded' : 'full';
  return exact ? 'exact' : 'rounded';
}

/** The bar's labels and choices, as the schema states them (the HTML has the controls only). */
export function fillChoices() {
  const ids = { angle_unit: 'opt-unit', quat_order: 'opt-order', exact: 'opt-exact', precision: 'opt-precision', product: 'opt-product', sequence: 'opt-sequence', format: 'opt-copy' };
  for (const f of [...CONVENTIONS.options, ...CONVENTIONS.ui, CONVENTIONS.copy]) {
    const id = ids[f.id];
    const label = f.kind === 'checkbox' ? document.getElementById(`${id}-text`) : document.querySelector(`label[for="${id}"]`);
    label.textContent = t(f.label);
    if (f.hint) document.getElementById(`${id}-hint`).textContent = t(f.hint);
    if (f.kind !== 'select') continue;
    const select = document.getElementById(id);
    const chosen = select.value;
    select.replaceChildren(...f.options.map(([value, text]) => el('option', { value }, t(text))));
    if (chosen) select.value = chosen;
  }
  const precision = document.getElementById('opt-precision');
  precision.max = String(limit('precision_max'));
}

/** The request options, checked, in the store and in the bar's controls. */
export function setOptions(o) {
  store.set('options', cleanOptions(o));
  document.getElementById('opt-unit').value = options.angle_unit;
  document.getElementById('opt-order').value = options.quat_order;
  document.getElementById('opt-precision').value = String(options.precision);
  document.getElementById('opt-exact').checked = options.exact;
}

/** The page's own conventions (the product, the Euler sequence), checked, in the store and in
 * the bar's controls. */
export function setUi(u) {
  store.set('ui', cleanUi(u));
  document.getElementById('opt-product').value = ui.product;
  document.getElementById('opt-sequence').value = ui.sequence;
}

/** The conventions bar, closed, as one line: what every panel currently assumes. */
export function summarise() {
  const parts = [
    options.angle_unit === 'deg' ? t('degrees') : t('radians'),
    options.quat_order === 'xyzw' ? 'x y z w' : 'w x y z',
    ui.product === 'hamilton' ? t('Hamilton') : t("the lecture's qq′"),
    ui.sequence,
    options.exact ? t('exact') : t('decimals only'),
    t('{0} decimals', String(options.precision)),
  ];
  document.getElementById('conventions-summary').textContent = parts.join(' · ');
}

/**
 * The bar's controls, bound: each writes the store (whose subscribers compute the panel shown).
 * `actions.shown()` is the id of the panel shown; `actions.permalink()` its link;
 * `actions.save()` keeps the bar with the inputs; `actions.sequence(value, set)` makes the
 * panels follow a new Euler sequence around `set()`, which puts it in the store.
 */
export function bindBar(actions) {
  const unit = document.getElementById('opt-unit');
  const precision = document.getElementById('opt-precision');
  unit.addEventListener('change', () => store.set('options', { angle_unit: unit.value }));
  const exact = document.getElementById('opt-exact');
  exact.addEventListener('change', () => store.set('options', { exact: exact.checked }));
  const format = document.getElementById('opt-copy');
  format.value = copy.format;
  format.addEventListener('change', () => {
    copy.format = format.value;
    write(KEYS.copyFormat, format.value);
  });
  const rounded = document.getElementById('opt-copy-rounded');
  rounded.checked = copy.rounded;
  rounded.addEventListener('change', () => {
    copy.rounded = rounded.checked;
    write(KEYS.copyRounded, rounded.checked ? '1' : '0');
  });
  const linkButton = document.getElementById('permalink');
  linkButton.addEventListener('click', async () => {
    // The link is copied, not left in the address bar: a link there would win over later edits
    // at the next reload.
    const url = new URL(actions.permalink(), location.href).href;
    await shareLink(url, linkButton, () => t('Permalink'));
  });
  document.getElementById('reset').addEventListener('click', () => {
    // Undoable: the inputs are kept aside until the page has been reloaded once.
    const all = loadLocal();
    if (all) writeJson(KEYS.beforeReset, all);
    remove(KEYS.state);
    history.replaceState(null, '', `#${actions.shown()}`);
    location.reload();
  });
  const product = document.getElementById('opt-product');
  product.addEventListener('change', () => {
    store.set('ui', { product: product.value });
    actions.save();
  });
  const sequence = document.getElementById('opt-sequence');
  sequence.addEventListener('change', () => {
    const value = sequence.value.trim().slice(0, limit('sequence_chars'));
    actions.sequence(value, () => store.set('ui', { sequence: value }));
  });
  const order = document.getElementById('opt-order');
  order.addEventListener('change', () => store.set('options', { quat_order: order.value }));
  precision.addEventListener('input', () => {
    const n = Number.parseInt(precision.value, 10);
    if (conventionOk(CONVENTIONS.options.find((f) => f.id === 'precision'), n)) store.set('options', { precision: n });
  });
}
