// The page's state in the URL (a permalink) and in localStorage. Everything read back is
// validated against the forms' own definitions: unknown names, wrong shapes and over-long
// strings are dropped, and a malformed or hostile URL falls back to the defaults with a message.
import { ITEM_OPS, LIMITS, CONVENTIONS, formOf } from './operations.js';
import { t } from './i18n.js';
import { KEYS, readJson, writeJson } from './storage.js';


/** One of the core's limits (the schema's): the page declares none of its own. */
export function limit(name) {
  return LIMITS[name];
}

/** A field's text: an expression, or a pasted matrix (a textarea) up to the paste limit. */
function isText(v, pasted = false) {
  return typeof v === 'string' && v.length <= limit(pasted ? 'paste_bytes' : 'expression_chars');
}

function shapeOk(def, v) {
  const f = def.value;
  if (typeof f === 'string') return isText(v, def.kind === 'textarea');
  if (!Array.isArray(v) || v.length !== f.length) return false;
  return f.every((x, i) => (Array.isArray(x) ? Array.isArray(v[i]) && v[i].length === x.length && v[i].every((t) => isText(t)) : isText(v[i])));
}

/** The values of one form (the schema's), keeping only known fields of the right shape. */
export function cleanValues(form, values) {
  if (!form || typeof values !== 'object' || values === null) throw new Error(t('it names no form of the calculator'));
  const out = {};
  for (const f of form.fields) {
    if (f.id in values) {
      if (!shapeOk(f, values[f.id])) throw new Error(t('the field {0} holds something it cannot hold', f.id));
      if (f.kind === 'select' && !f.options.some(([o]) => o === values[f.id])) throw new Error(t('the choice of {0} is not one the field offers', f.id));
      out[f.id] = structuredClone(values[f.id]);
    }
  }
  return out;
}

export function cleanItems(items) {
  if (!Array.isArray(items) || items.length > limit('chain_items')) throw new Error(t('the chain is malformed or too long'));
  return items.map((it) => {
    if (!it || !ITEM_OPS.includes(it.op)) throw new Error(t('an item of the chain is no operation of the calculator'));
    return { op: it.op, values: cleanValues(formOf(it.op), it.values || {}) };
  });
}

export function cleanPoints(points) {
  if (!Array.isArray(points) || points.length > limit('points') || !points.every((p) => Array.isArray(p) && p.length === 3 && p.every((t) => isText(t)))) {
    throw new Error(t('the points are malformed'));
  }
  return points.map((p) => [...p]);
}

/** Whether `v` is a value the conventions bar's field `f` can hold. */
export function conventionOk(f, v) {
  switch (f.kind) {
    case 'select': return f.options.some(([o]) => o === v);
    case 'checkbox': return typeof v === 'boolean';
    case 'number': return Number.isInteger(v) && v >= 1 && v <= limit('precision_max');
    default: return typeof v === 'string' && v.length <= limit('sequence_chars');
  }
}

/** The known conventions of `fields` in `o`, each of a value it can hold. */
function cleanConventions(fields, o) {
  const out = {};
  if (!o || typeof o !== 'object') return out;
  for (const f of fields) if (f.id in o && conventionOk(f, o[f.id])) out[f.id] = o[f.id];
  return out;
}

/** The conventions bar's options (what the core reads). */
export const cleanOptions = (o) => cleanConventions(CONVENTIONS.options, o);
/** The conventions bar's product and Euler sequence. */
export const cleanUi = (u) => cleanConventions(CONVENTIONS.ui, u);

function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s) {
  if (!/^[A-Za-z0-9_-]{0,20000}$/.test(s)) throw new Error(t('its data is damaged'));
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

/** `#panel`, `#panel?s=…` or `#panel?practice=L-SEED` → { panel, state?, practice? }. */
export function readHash(hash) {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  const [panel, query] = h.split('?', 2);
  if (!query) return { panel };
  const practice = /^practice=(.*)$/.exec(query);
  if (practice) return { panel, practice: practice[1].slice(0, 40) };
  const m = /^s=(.*)$/.exec(query);
  if (!m) throw new Error(t('it has parameters the calculator does not know'));
  return { panel, state: JSON.parse(fromBase64Url(m[1])) };
}

/** Puts a link on the clipboard (and in the "last copied" box, to see it) and says so on the
 * button for two seconds, then `idle()` again. */
export async function shareLink(url, button, idle) {
  document.getElementById('copied').textContent = url;
  let copied = true;
  try {
    await navigator.clipboard.writeText(url);
  } catch {
    copied = false;
  }
  // Said in the page's language when the copy has finished, and back to `idle()` in the language
  // of then: the language may be switched meanwhile.
  button.textContent = copied ? t('Link copied') : t('Link shown below (copying was refused)');
  setTimeout(() => { button.textContent = idle(); }, 2000);
}

export function permalink(panel, state) {
  return `#${panel}?s=${toBase64Url(JSON.stringify(state))}`;
}

/** Keeps every panel's inputs (storage full or disabled: the permalink still works). */
export function saveLocal(all) {
  writeJson(KEYS.state, all);
}

export function loadLocal() {
  const v = readJson(KEYS.state, null);
  return v && typeof v === 'object' ? v : null;
}
