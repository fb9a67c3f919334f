// The interpolation panel: keyframes (quaternion, axis–angle or Euler), t scrubbed by a slider,
// the steps at t, and the LERP / SLERP / SQUAD curves (angle turned and angular speed against t)
// drawn as SVG from the core's numbers. One wasm call per edit.
import { el } from './dom.js';
import { t } from './i18n.js';
import { OperationEditor } from './editor.js';
import { cleanValues, limit } from './state.js';
import { INTERPOLATION, KEYFRAMES } from './operations.js';

const SVG = 'http://www.w3.org/2000/svg';
const COLORS = { lerp: '#c0392b', slerp: '#1f5fbf', squad: '#2e8b57' };

/** A tick's number with the minus sign (U+2212) the core's values carry. */
const minus = (text) => text.replace('-', '\u2212');

function svg(tag, attrs = {}, text) {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (text !== undefined) node.textContent = text;
  return node;
}

/** A line chart of one quantity of the three curves, with a marker at t. */
export function chart(curves, key, title, unit, now) {
  const W = 320, H = 180, L = 44, R = 8, T = 22, B = 26;
  const all = curves.flatMap((c) => c[key]);
  let lo = Math.min(0, ...all), hi = Math.max(...all);
  if (!(hi > lo)) hi = lo + 1;
  const pad = 0.05 * (hi - lo);
  lo -= pad; hi += pad;
  // t runs over [0, 1], or over the key times; `now` is where t is in that range, from 0 to 1.
  const [t0, t1] = [curves[0].t[0], curves[0].t[curves[0].t.length - 1]];
  const x = (v) => L + ((v - t0) / (t1 - t0)) * (W - L - R);
  const y = (v) => T + (1 - (v - lo) / (hi - lo)) * (H - T - B);
  const root = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'chart', role: 'img', 'aria-label': t('{0} against t for LERP, SLERP and SQUAD', title), 'data-testid': `chart-${key}` });
  root.append(svg('text', { x: L, y: 14, class: 'chart-title' }, `${title} (${unit})`));
  root.append(svg('line', { x1: L, y1: y(lo), x2: W - R, y2: y(lo), class: 'axis' }));
  root.append(svg('line', { x1: L, y1: T, x2: L, y2: H - B, class: 'axis' }));
  for (const v of [lo + pad, hi - pad]) root.append(svg('text', { x: L - 4, y: y(v) + 4, class: 'tick', 'text-anchor': 'end' }, minus(v.toFixed(0))));
  for (const v of [t0, (t0 + t1) / 2, t1]) root.append(svg('text', { x: x(v), y: H - 8, class: 'tick', 'text-anchor': 'middle' }, minus(String(Number(v.toPrecision(3))))));
  for (const c of curves) {
    const d = c.t.map((tv, i) => `${i ? 'L' : 'M'}${x(tv).toFixed(2)},${y(c[key][i]).toFixed(2)}`).join('');
    root.append(svg('path', { d, class: `curve ${c.method}`, stroke: COLORS[c.method], fill: 'none', 'data-method': c.method }));
  }
  const at = x(t0 + now * (t1 - t0));
  root.append(svg('line', { x1: at, y1: T, x2: at, y2: H - B, class: 'marker' }));
  return root;
}

/** The legend of the curves drawn; a method the core left out (LERP of opposite keyframes) says so. */
export function legend(curves) {
  const ul = el('ul', { class: 'legend' });
  const drawn = new Set(curves.map((c) => c.method));
  for (const [m, label] of [['lerp', t('LERP (normalised)')], ['slerp', t('SLERP')], ['squad', t('SQUAD')]]) {
    const li = el('li', { class: `legend-${m}` }, drawn.has(m) ? label : t('{0}: not drawn (see the warning)', label));
    ul.append(li);
  }
  return ul;
}

// The keyframes the panel opens with (the schema's: Euler angles).
const KEY_DEFAULTS = INTERPOLATION.keys.map(([kind, angles]) => ({ kind, values: { angles: [...angles] } }));

/** The keyframe list, the slider and the switches; `operation()` is the core's request body. */
export class InterpolationEditor {
  constructor({ base, onChange }) {
    this.base = base;
    this.onChange = onChange;
    this.element = el('div', { class: 'interpolation' });
    this.keys = KEY_DEFAULTS.map((k) => ({ ...k }));
    this.list = el('ol', { class: 'keys' });
    const add = el('button', { type: 'button', class: 'add' }, t('Add a keyframe'));
    add.addEventListener('click', () => { this.capture(); this.keys.push({ kind: Object.keys(KEYFRAMES)[0] }); this.rebuild(); onChange(); });
    const tId = `${base}-t`;
    this.t = el('input', { id: tId, 'data-field': 't', autocomplete: 'off', autocapitalize: 'off', spellcheck: 'false', value: INTERPOLATION.t });
    this.slider = el('input', { type: 'range', min: '0', max: '1', step: '0.01', value: INTERPOLATION.t, 'aria-label': t('t slider') });
    this.slider.addEventListener('input', () => { this.t.value = this.slider.value; onChange(); });
    // Arrow keys move t by a hundredth of its range (the step); Page Up and Page Down by a tenth.
    this.slider.addEventListener('keydown', (e) => {
      const by = { PageUp: 0.1, PageDown: -0.1 }[e.key];
      if (by === undefined) return;
      e.preventDefault();
      const [a, b] = this.range();
      const v = Math.min(b, Math.max(a, Number(this.slider.value) + by * (b - a)));
      this.slider.value = String(Math.round(v * 1e9) / 1e9);
      this.slider.dispatchEvent(new Event('input', { bubbles: true }));
    });
    this.t.addEventListener('input', () => { const [a, b] = this.range(); const v = Number(this.t.value); if (v >= a && v <= b) this.slider.value = String(v); onChange(); });
    this.tLabel = el('label', { for: tId }, t(INTERPOLATION.t_label));
    const tField = el('div', { class: 'field' });
    tField.append(this.tLabel, this.t, this.slider, el('span', { class: 'field-error', 'data-error-for': 't', role: 'alert' }));
    // Key times (scipy's Slerp(times, rotations)): given, t is a time and the slider spans them.
    const timesId = `${base}-times`;
    this.times = el('input', { id: timesId, 'data-field': 'times', autocomplete: 'off', autocapitalize: 'off', spellcheck: 'false', value: '' });
    this.times.addEventListener('input', () => { this.followTimes(); onChange(); });
    const timesField = el('div', { class: 'field' });
    timesField.append(el('label', { for: timesId }, t(INTERPOLATION.times_label)), this.times, el('span', { class: 'hint' }, t(INTERPOLATION.times_hint)), el('span', { class: 'field-error', 'data-error-for': 'times', role: 'alert' }));
    const seqId = `${base}-sequence`;
    this.sequence = el('input', { id: seqId, 'data-field': 'sequence', value: INTERPOLATION.sequence });
    this.sequence.addEventListener('input', onChange);
    const seqField = el('div', { class: 'field' });
    seqField.append(el('label', { for: seqId }, t(INTERPOLATION.sequence_label)), this.sequence, el('span', { class: 'field-error', 'data-error-for': 'sequence', role: 'alert' }));
    const shortId = `${base}-shortest`;
    this.shortest = el('input', { id: shortId, type: 'checkbox' });
    this.shortest.checked = INTERPOLATION.shortest;
    this.shortest.addEventListener('change', onChange);
    const shortField = el('div', { class: 'field checkbox' });
    shortField.append(this.shortest, el('label', { for: shortId }, t(INTERPOLATION.shortest_label)));
    const controls = el('div', { class: 'editor' });
    controls.append(tField, seqField, shortField);
    // The key times stand with the keyframes they time (on a phone, below the results).
    timesField.classList.add('times');
    this.element.append(this.list, el('span', { class: 'field-error', 'data-error-for': 'keys', role: 'alert' }), add, timesField, controls);
    this.rebuild();
  }

  rebuild() {
    this.editors = this.keys.map((k, i) => {
      const wrap = el('li', { class: 'key' });
      const id = `${this.base}-keys-${i}-kind`;
      const select = el('select', { id });
      for (const f of Object.values(KEYFRAMES)) select.append(el('option', { value: f.tag }, t(f.title)));
      select.value = k.kind;
      select.addEventListener('change', () => { this.capture(); this.keys[i] = { kind: select.value }; this.rebuild(); this.onChange(); });
      const remove = el('button', { type: 'button', 'aria-label': t('Remove keyframe {0}', String(i + 1)) }, '✕');
      remove.addEventListener('click', () => { this.capture(); this.keys.splice(i, 1); this.rebuild(); this.onChange(); });
      const head = el('div', { class: 'choosable-head' });
      head.append(el('label', { for: id }, t('Keyframe {0}', String(i + 1))), select, remove);
      const ed = new OperationEditor({ form: KEYFRAMES[k.kind], prefix: `keys.${i}`, base: this.base, values: k.values, onChange: this.onChange });
      wrap.append(head, el('span', { class: 'field-error', 'data-error-for': `keys.${i}`, role: 'alert' }), ed.element);
      return { wrap, ed, kind: () => this.keys[i].kind };
    });
    this.list.replaceChildren(...this.editors.map((e) => e.wrap));
  }

  capture() {
    this.editors.forEach((e, i) => { this.keys[i] = { kind: this.keys[i].kind, values: e.ed.values }; });
  }

  operation() {
    return {
      keys: this.editors.map((e) => e.ed.operation()),
      t: this.t.value,
      times: this.times.value,
      shortest: this.shortest.checked,
      sequence: this.sequence.value,
      samples: INTERPOLATION.samples,
    };
  }

  getState() {
    this.capture();
    return { keys: structuredClone(this.keys), t: this.t.value, times: this.times.value, sequence: this.sequence.value, shortest: this.shortest.checked };
  }

  /** The range of t: [0, 1], or from the first key time to the last when they read as increasing
   * numbers (the core checks them and says what is wrong otherwise). */
  range() {
    const ts = this.times.value.trim().split(/[\s,;]+/).filter(Boolean).map(Number);
    const ok = ts.length >= 2 && ts.every(Number.isFinite) && ts.every((v, i) => i === 0 || v > ts[i - 1]);
    return ok ? [ts[0], ts[ts.length - 1]] : [0, 1];
  }

  /** The slider and t's label follow the key times. */
  followTimes() {
    const [a, b] = this.range();
    const timed = this.times.value.trim() !== '';
    this.slider.min = String(a);
    this.slider.max = String(b);
    this.slider.step = String((b - a) / 100);
    this.tLabel.textContent = t(timed ? INTERPOLATION.time_label : INTERPOLATION.t_label);
    const v = Number(this.t.value);
    if (v >= a && v <= b) this.slider.value = String(v);
  }

  setState(st) {
    if (!st || !Array.isArray(st.keys) || st.keys.length > limit('keyframes')) throw new Error(t('the keyframes are malformed or too many'));
    const keys = st.keys.map((k) => {
      if (!k || !Object.hasOwn(KEYFRAMES, k.kind)) throw new Error(t('a keyframe is of no kind the calculator knows'));
      return { kind: k.kind, values: cleanValues(KEYFRAMES[k.kind], k.values || {}) };
    });
    const text = (v) => typeof v === 'string' && v.length <= limit('expression_chars');
    if (!text(st.t) || !text(st.sequence) || typeof st.shortest !== 'boolean' || (st.times !== undefined && !text(st.times))) throw new Error(t('the interpolation settings are malformed'));
    this.keys = keys;
    this.t.value = st.t;
    this.times.value = st.times || '';
    this.followTimes();
    this.sequence.value = st.sequence;
    this.shortest.checked = st.shortest;
    this.rebuild();
  }

  /** t as the core read it (`1/3`, `sqrt(2)/2`: the reading beside the field; a plain number
   * as typed): the slider follows it. */
  followReadings(readings) {
    const r = (readings || []).find((x) => x.field === 't');
    const v = r ? Number(r.shown.replace(/^=\s*/, '').replace(/\u2212/g, '-')) : Number(this.t.value);
    this.read = Number.isFinite(v) ? v : undefined;
    const [a, b] = this.range();
    if (this.read !== undefined && this.read >= a && this.read <= b) this.slider.value = String(this.read);
  }

  /** Where t is in its range, from 0 to 1 (the charts' marker and the 3D view's dots). */
  tValue() {
    const [a, b] = this.range();
    const typed = Number(this.t.value);
    const v = Number.isFinite(typed) ? typed : this.read;
    return v >= a && v <= b ? (v - a) / (b - a) : 0;
  }
}
