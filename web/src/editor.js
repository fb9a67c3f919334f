// Form editors. Every input carries `data-field`, the core's id for it (`d.x`, `angle`,
// `items.2.angle`, `points.0.y`), so an error from the core lands next to the field that caused it.
// Nothing typed is ever inserted as HTML.
import { el } from './dom.js';
import { t, sayError } from './i18n.js';
import { OPERATIONS, ITEM_OPS, CHAIN, EXAMPLES, STARTING_POINTS, EULER_ALIASES, formOf, holds, labelOf, operationOf, startingValues } from './operations.js';
import { cleanValues, cleanItems, cleanPoints } from './state.js';
import { store, unitText } from './conventions.js';

const domId = (s) => s.replace(/[^A-Za-z0-9_-]/g, '-');

/** The core's paste reader ((text, again) → { rows, cells, format }), set once the page has
 * started; where it must first be fetched it throws and calls `again` when it can read. */
let readPaste = null;
export function setPasteReader(read) {
  readPaste = read;
}

/** A pasted entry as the grid shows it: a plain number in its shortest form (NumPy's `0.` and
 * `1.0000` as 0 and 1), an expression (`sqrt(3)/2`) as it was written. */
const PLAIN_NUMBER = /^[-+−]?(\d+\.?\d*|\.\d+)([eE][-+−]?\d+)?$/;
function cellText(text, value) {
  return PLAIN_NUMBER.test(text) ? String(value + 0) : text;
}

/** The grid `kind` (matrix4, matrix3, quat4) filled from a paste's entries, or a reason it cannot
 * be: a 3×3 matrix fills the upper-left block of a 4×4 (the rest as the identity), a 4×4 with no
 * translation or projection fills a 3×3, four numbers in a row or column fill a quaternion (in the
 * order of the conventions bar). */
function fillFromPaste(kind, pasted) {
  const p = { ...pasted, cells: pasted.cells.map((r, i) => r.map((c, j) => cellText(c, pasted.rows[i][j]))) };
  const [n, m] = [p.cells.length, p.cells[0].length];
  const size = kind === 'matrix4' ? 4 : kind === 'matrix3' ? 3 : 0;
  if (kind === 'quat4') {
    // Read in the conventions bar's order; the grid's values are kept x, y, z, w.
    const flat = p.cells.flat();
    const wxyz = store.options.quat_order === 'wxyz';
    if (flat.length === 4 && (n === 1 || m === 1)) return { value: wxyz ? [flat[1], flat[2], flat[3], flat[0]] : flat };
    return { why: wxyz ? t('q needs four numbers w, x, y, z; the {0} has {1}×{2}', t(p.format), String(n), String(m)) : t('q needs four numbers x, y, z, w; the {0} has {1}×{2}', t(p.format), String(n), String(m)) };
  }
  if (n === size && m === size) return { value: p.cells.map((r) => [...r]) };
  if (size === 4 && n === 3 && m === 3) {
    const value = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => (i < 3 && j < 3 ? p.cells[i][j] : i === j ? '1' : '0')));
    return { value };
  }
  if (size === 3 && n === 4 && m === 4) {
    const rest = [p.rows[0][3], p.rows[1][3], p.rows[2][3], p.rows[3][0], p.rows[3][1], p.rows[3][2]];
    if (rest.every((x) => x === 0) && p.rows[3][3] === 1) return { value: [0, 1, 2].map((i) => p.cells[i].slice(0, 3)) };
  }
  return null; // the core reads it (and says what is wrong with it)
}

// The unit shown next to every angle field follows the conventions bar.
store.subscribe((part, changed) => {
  if (part !== 'options' || !changed.includes('angle_unit')) return;
  for (const span of document.querySelectorAll('.unit[data-angle-unit]')) span.textContent = unitText();
});

function errorSpan(field) {
  return el('span', { class: 'field-error', 'data-error-for': field, role: 'alert' });
}

function inputField(field, labelText, value, { angle = false, base, hint } = {}) {
  const id = domId(`${base}-${field}`);
  const wrap = el('div', { class: 'field' });
  const label = el('label', { for: id }, labelText);
  if (angle) {
    label.append(' ');
    label.append(el('span', { class: 'unit', 'data-angle-unit': '' }, unitText()));
  }
  const input = el('input', { id, 'data-field': field, autocomplete: 'off', spellcheck: 'false', autocapitalize: 'off', autocorrect: 'off', enterkeyhint: 'next' });
  input.value = value;
  wrap.append(label, input, errorSpan(field));
  if (hint) wrap.append(el('span', { class: 'hint' }, hint));
  return wrap;
}

// How each kind of field is drawn: kind → (editor, field, its id, the editor's values) → node.
// Every renderer writes the typed text back into the values and tells the editor.

function textField(ed, f, field, v) {
  // An angle, or a number that is one while its `angle_when` holds (no condition: not an angle).
  const angle = f.kind === 'angle' || (Boolean(f.angle_when) && holds(f.angle_when, v));
  const node = inputField(field, t(f.label), v[f.id], { angle, base: ed.base, hint: f.hint && t(f.hint) });
  const input = node.querySelector('input');
  input.addEventListener('input', () => { v[f.id] = input.value; ed.changed(f); });
  return node;
}

/** A paste box: a paste fills the grid it stands for (`fills`), so the grid shows what is
 * computed and later edits of the grid count; the box empties and says what it read. */
function pasteBox(ed, f, field, v) {
  const id = domId(`${ed.base}-${field}`);
  const wrap = el('div', { class: 'field wide' });
  // As tall as its rows (a list of rotations or vectors shows all of them), from 3 to 6 lines.
  const lines = String(v[f.id] || '').split('\n').length;
  const area = el('textarea', { id, 'data-field': field, rows: String(Math.min(Math.max(lines, 3), 6)), spellcheck: 'false' });
  area.value = v[f.id];
  const note = el('span', { class: 'hint', role: 'status', 'data-testid': 'paste-note' }, ed.pasteNotes?.[f.id] || '');
  area.addEventListener('input', () => {
    v[f.id] = area.value;
    const target = f.fills && ed.def.fields.find((g) => g.id === f.fills);
    if (target && readPaste && area.value.trim()) {
      try {
        const p = readPaste(area.value, () => area.dispatchEvent(new Event('input')));
        const filled = fillFromPaste(target.kind, p);
        if (filled && filled.value) {
          v[target.id] = filled.value;
          v[f.id] = '';
          ed.pasteNotes = { ...ed.pasteNotes, [f.id]: t('Read as a {0} ({1}×{2}) and filled in above.', t(p.format), String(p.cells.length), String(p.cells[0].length)) };
          ed.render();
          ed.changed(f);
          return;
        }
        if (filled && filled.why) note.textContent = filled.why;
      } catch (err) {
        // Not readable yet (or at all): the core's error lands next to the box. Where the reader
        // is still being fetched, the note says so until it reads it (again).
        if (err && err.pending) note.textContent = sayError(err);
      }
    }
    ed.changed(f);
  });
  wrap.append(el('label', { for: id }, t(f.label)), area, note, errorSpan(field));
  return wrap;
}

/** Four components in the conventions bar's order (x, y, z, w or w, x, y, z); ids .x .y .z .w. */
function quaternion(ed, f, field, v) {
  const set = el('fieldset', { class: 'vec3 quat4' });
  const wxyz = store.options.quat_order === 'wxyz';
  set.append(el('legend', {}, `${t(f.label)} (${wxyz ? 'w, x, y, z' : 'x, y, z, w'})`));
  for (const i of wxyz ? [3, 0, 1, 2] : [0, 1, 2, 3]) {
    const part = 'xyzw'[i];
    const node = inputField(`${field}.${part}`, `${f.label.split(' ')[0]} ${part}`, v[f.id][i], { base: ed.base });
    const input = node.querySelector('input');
    input.addEventListener('input', () => { v[f.id][i] = input.value; ed.changed(f); });
    set.append(node);
  }
  return set;
}

/** Three inputs: a vector (ids .x .y .z) or three Euler angles (ids .0 .1 .2, named by axis). */
function triple(ed, f, field, v) {
  const set = el('fieldset', { class: 'vec3' });
  set.append(el('legend', {}, t(f.label)));
  const names = f.kind === 'vec3' ? f.names : ed.angleNames();
  ['x', 'y', 'z'].forEach((axis, i) => {
    const sub = f.kind === 'vec3' ? `${field}.${axis}` : `${field}.${i}`;
    const node = inputField(sub, names[i], v[f.id][i], { angle: f.kind === 'angles3' || (f.kind === 'vec3' && f.angle && i === 0), base: ed.base });
    const input = node.querySelector('input');
    input.addEventListener('input', () => { v[f.id][i] = input.value; ed.changed(f); });
    set.append(node);
  });
  // An error about the vector as a whole (P1 = P2) under its three fields.
  set.append(errorSpan(field));
  return set;
}

function choice(ed, f, field, v) {
  const id = domId(`${ed.base}-${field}`);
  const wrap = el('div', { class: 'field' });
  const select = el('select', { id, 'data-field': field });
  for (const [value, text] of f.options) select.append(el('option', { value }, t(text)));
  select.value = v[f.id];
  select.addEventListener('change', () => { v[f.id] = select.value; ed.render(); ed.changed(f); });
  wrap.append(el('label', { for: id }, t(f.label)), select, errorSpan(field));
  return wrap;
}

/** An n×n grid of cells, row by row as on paper (ids .i.j); a 3×3 also has an error line of its
 * own. */
function grid(n) {
  return (ed, f, field, v) => {
    const set = el('fieldset', { class: 'matrix4' });
    set.append(el('legend', {}, t(f.label)));
    const cells = el('div', { class: `grid${n}` });
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const sub = `${field}.${i}.${j}`;
        const input = el('input', {
          id: domId(`${ed.base}-${sub}`), 'data-field': sub, autocomplete: 'off', autocapitalize: 'off', spellcheck: 'false',
          'aria-label': t('row {0}, column {1}', String(i + 1), String(j + 1)),
        });
        input.value = v[f.id][i][j];
        input.addEventListener('input', () => { v[f.id][i][j] = input.value; ed.changed(f); });
        cells.append(input);
      }
    }
    set.append(cells);
    if (n === 3) set.append(errorSpan(field));
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) set.append(errorSpan(`${field}.${i}.${j}`));
    return set;
  };
}

const FIELD_KINDS = {
  number: textField,
  angle: textField,
  text: textField,
  textarea: pasteBox,
  quat4: quaternion,
  vec3: triple,
  angles3: triple,
  select: choice,
  matrix3: grid(3),
  matrix4: grid(4),
};

/** One operation's fields. `prefix` is put before every field id (`items.2`, `of`). */
export class OperationEditor {
  /** `form` the schema's form (or `op` its tag, for the forms of the two halves). */
  constructor({ op, form = formOf(op), prefix = '', base, values = {}, onChange }) {
    this.op = form.tag;
    this.def = form;
    this.prefix = prefix;
    this.base = base;
    this.onChange = onChange;
    this.element = el('div', { class: `editor op-${op}` });
    this.values = { ...startingValues(this.def), ...values };
    this.render();
  }

  fid(id) {
    return this.prefix ? `${this.prefix}.${id}` : id;
  }

  getState() {
    return structuredClone(this.values);
  }

  /** Replaces the values (validated; throws on anything malformed). */
  setState(values) {
    const clean = cleanValues(this.def, values);
    this.values = { ...startingValues(this.def), ...clean };
    this.render();
  }

  render() {
    const v = this.values;
    const parts = [];
    for (const def of this.def.fields) {
      if (!holds(def.when, v)) continue;
      const f = def.labels ? { ...def, label: labelOf(def, v, store.ui) } : def;
      parts.push(FIELD_KINDS[f.kind](this, f, this.fid(f.id), v));
    }
    this.element.replaceChildren(...parts);
  }

  /** Labels of the three Euler angles from the sequence's letters. */
  angleNames() {
    const typed = String(this.values.sequence ?? '').trim();
    const seq = EULER_ALIASES.get(typed.toLowerCase()) ?? typed.replace(/[^xyzXYZ]/g, '');
    if (seq.length !== 3) return [0, 1, 2].map((i) => `θ${'₁₂₃'[i]}`);
    // θz, θy, θx by axis (a letter that comes back is primed: ZXZ gives θz, θx, θz′).
    return [0, 1, 2].map((i) => {
      const l = seq[i].toLowerCase();
      const again = seq.slice(0, i).toLowerCase().includes(l);
      return t('θ{0} ({1}, about {2})', `${l}${again ? '′' : ''}`, [t('1st'), t('2nd'), t('3rd')][i], seq[i]);
    });
  }

  changed(f) {
    if (f.id === 'sequence') {
      const legends = this.element.querySelectorAll('.vec3 label');
      this.angleNames().forEach((name, i) => {
        const label = legends[i];
        if (label && label.firstChild) label.firstChild.textContent = name;
      });
    }
    this.onChange();
  }

  /** The operation as the core reads it: its tag (`op`, or `kind` for a keyframe), then every
   * field shown. */
  operation() {
    return operationOf(this.def, this.values);
  }
}

/** An operation whose kind can be chosen (an item of a chain, or what to invert). */
export class ChoosableEditor {
  constructor({ prefix, base, op = ITEM_OPS[0], label, onChange, extra, chain = false }) {
    this.prefix = prefix;
    this.base = base;
    this.onChange = onChange;
    this.element = el('div', { class: 'choosable', 'data-error-for-box': prefix });
    const id = domId(`${base}-${prefix}-op`);
    this.select = el('select', { id, 'data-op-select': prefix });
    for (const o of ITEM_OPS) this.select.append(el('option', { value: o }, t(OPERATIONS[o].title)));
    // What to invert may be a whole chain (a chain's items cannot be chains themselves).
    if (chain) this.select.append(el('option', { value: CHAIN.tag }, t(CHAIN.title)));
    this.select.value = op;
    this.select.addEventListener('change', () => { this.build(this.select.value); this.onChange(); });
    const head = el('div', { class: 'choosable-head' });
    head.append(el('label', { for: id }, t(label)), this.select);
    if (extra) head.append(...extra);
    this.body = el('div', { class: 'choosable-body' });
    this.element.append(head, errorSpan(prefix), this.body);
    this.build(op);
  }

  build(op, values) {
    if (op === CHAIN.tag) {
      this.editor = new ChainEditor({ base: this.base, prefix: this.prefix, onChange: this.onChange });
      if (values && values[CHAIN.fields[0].id]) this.editor.setState(values);
    } else {
      this.editor = new OperationEditor({ op, prefix: this.prefix, base: this.base, values, onChange: this.onChange });
    }
    this.body.replaceChildren(this.editor.element);
  }

  operation() {
    return this.editor.operation();
  }

  getState() {
    return { op: this.editor.op, values: this.editor.getState() };
  }

  setState(st) {
    const items = CHAIN.fields[0].id;
    if (st && st.op === CHAIN.tag && [...this.select.options].some((o) => o.value === CHAIN.tag)) {
      this.select.value = CHAIN.tag;
      this.build(CHAIN.tag, { [items]: cleanItems(st.values && st.values[items]) });
      return;
    }
    const [item] = cleanItems([st]);
    this.select.value = item.op;
    this.build(item.op, item.values);
  }
}

/** A list of operations, applied in order (the first acts first); it opens with the chain's
 * first lecture example. */
export class ChainEditor {
  constructor({ base, onChange, prefix = '' }) {
    this.op = CHAIN.tag;
    this.field = CHAIN.fields[0];
    this.base = base;
    this.prefix = prefix;
    this.onChange = onChange;
    this.element = el('div', { class: 'chain' });
    this.list = el('ol', { class: 'chain-items' });
    const add = el('button', { type: 'button', class: 'add' }, t('Add a transformation'));
    add.addEventListener('click', () => { this.items.push({ op: ITEM_OPS[0], values: undefined }); this.rebuild(); this.onChange(); });
    this.element.append(
      el('p', { class: 'hint' }, t(this.field.hint)),
      this.list,
      errorSpan(this.fid()),
      add,
    );
    const [first] = EXAMPLES[CHAIN.tag] || [];
    this.items = first ? cleanItems(first[1].editor[this.field.id]) : [];
    this.rebuild();
  }

  rebuild() {
    this.editors = this.items.map((item, k) => {
      const up = el('button', { type: 'button', 'aria-label': t('Move item {0} up', String(k + 1)) }, '↑');
      const down = el('button', { type: 'button', 'aria-label': t('Move item {0} down', String(k + 1)) }, '↓');
      const remove = el('button', { type: 'button', 'aria-label': t('Remove item {0}', String(k + 1)) }, '✕');
      const ed = new ChoosableEditor({ prefix: `${this.fid()}.${k}`, base: this.base, op: item.op, label: `${t(this.field.label)}${k + 1}`, onChange: () => { this.capture(); this.onChange(); }, extra: [up, down, remove] });
      if (item.values) ed.build(item.op, item.values);
      const swap = (a, b) => {
        this.capture();
        if (b < 0 || b >= this.items.length) return;
        [this.items[a], this.items[b]] = [this.items[b], this.items[a]];
        this.rebuild();
        this.onChange();
      };
      up.addEventListener('click', () => swap(k, k - 1));
      down.addEventListener('click', () => swap(k, k + 1));
      remove.addEventListener('click', () => { this.capture(); this.items.splice(k, 1); this.rebuild(); this.onChange(); });
      return ed;
    });
    this.list.replaceChildren(...this.editors.map((e) => { const li = el('li'); li.append(e.element); return li; }));
  }

  capture() {
    this.items = this.editors.map((e) => ({ op: e.editor.op, values: e.editor.values }));
  }

  /** The items' field id (`items`, or under a prefix: `of.items`). */
  fid() {
    return this.prefix ? `${this.prefix}.${this.field.id}` : this.field.id;
  }

  getState() {
    this.capture();
    return { [this.field.id]: structuredClone(this.items) };
  }

  setState(st) {
    this.items = cleanItems(st && st[this.field.id]);
    this.rebuild();
  }

  operation() {
    return { op: this.op, [this.field.id]: this.editors.map((e) => e.operation()) };
  }
}

/** The points to transform with a panel's result. */
export class PointsEditor {
  getState() {
    return structuredClone(this.points);
  }

  setState(points) {
    this.points = cleanPoints(points);
    this.render();
  }

  constructor({ base, onChange, points = STARTING_POINTS }) {
    this.base = base;
    this.onChange = onChange;
    this.points = points.map((p) => [...p]);
    this.element = el('fieldset', { class: 'points' });
    this.render();
  }

  render() {
    const legend = el('legend', {}, t('Points p to transform (p′ = M·p)'));
    const rows = this.points.map((p, i) => {
      const row = el('div', { class: 'point-row' });
      ['x', 'y', 'z'].forEach((axis, j) => {
        const field = `points.${i}.${axis}`;
        const node = inputField(field, `p${i + 1} ${axis}`, p[j], { base: this.base });
        const input = node.querySelector('input');
        input.addEventListener('input', () => { this.points[i][j] = input.value; this.onChange(); });
        row.append(node);
      });
      const remove = el('button', { type: 'button', 'aria-label': t('Remove point {0}', String(i + 1)) }, '✕');
      remove.addEventListener('click', () => { this.points.splice(i, 1); this.render(); this.onChange(); });
      row.append(remove);
      return row;
    });
    const add = el('button', { type: 'button', class: 'add' }, t('Add a point'));
    add.addEventListener('click', () => { this.points.push(['0', '0', '0']); this.render(); this.onChange(); });
    const pasteId = `${this.base}-points-paste`;
    const paste = el('textarea', { id: pasteId, rows: '2', spellcheck: 'false', 'data-testid': 'points-paste', placeholder: t('1 2 3\n4 5 6   or   [[1, 2, 3], [4, 5, 6]]') });
    const note = el('span', { class: 'hint', role: 'status' });
    paste.addEventListener('input', () => {
      if (!paste.value.trim() || !readPaste) return;
      try {
        const p = readPaste(paste.value, () => paste.dispatchEvent(new Event('input')));
        const c = p.cells.map((r, i) => r.map((t, j) => cellText(t, p.rows[i][j])));
        const rows = c[0].length === 3 ? c : c.length === 3 ? c[0].map((_, j) => c.map((r) => r[j])) : null;
        if (!rows) { note.textContent = t('Points need three coordinates each (one point per row).'); return; }
        this.points = rows.map((r) => [...r]);
        note.textContent = t('Read {0} point(s) as a {1}.', String(rows.length), t(p.format));
        this.render();
        this.onChange();
      } catch (err) {
        note.textContent = sayError(err);
      }
    });
    const pasteField = el('div', { class: 'field wide' });
    pasteField.append(el('label', { for: pasteId }, t('or paste points (any format)')), paste, note);
    this.pasteField = this.pasteField || pasteField;
    this.element.replaceChildren(legend, ...rows, errorSpan('points'), add, this.pasteField);
  }
}
