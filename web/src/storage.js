// Every key the page keeps in localStorage, and the one way to read and write them. Storage may
// be disabled or full: a read then finds nothing and a write is dropped, and the page works on
// (for this visit only). Nothing kept here is ever sent anywhere.

export const KEYS = {
  /** Every panel's inputs with the conventions bar (state.js saveLocal / loadLocal). */
  state: 'xform3d.state',
  /** The inputs from before "Reset", offered once for an undo. */
  beforeReset: 'xform3d.beforeReset',
  /** The "Copy as" format. */
  copyFormat: 'xform3d.copyFormat',
  copyRounded: 'xform3d.copyRounded',
  /** The language chosen (i18n.js). */
  language: 'xform3d.lang',
  /** Practice progress per panel: { tried, right, hints } (practice.js). */
  practice: 'xform3d.practice',
  /** Whether a system math font was found, with when and in which browser (math-font.js). */
  mathFont: 'xform3d.mathFont',
};

/** The text kept under `key`, or null (none, or storage disabled). */
export function read(key) {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

/** The JSON kept under `key`, or `fallback` (none, damaged, or storage disabled). */
export function readJson(key, fallback) {
  try {
    const v = JSON.parse(read(key) || 'null');
    return v === null ? fallback : v;
  } catch {
    return fallback;
  }
}

/** Keeps `text` under `key`; false where storage is full or disabled. */
export function write(key, text) {
  try {
    localStorage.setItem(key, text);
    return true;
  } catch {
    return false;
  }
}

export function writeJson(key, value) {
  return write(key, JSON.stringify(value));
}

export function remove(key) {
  try {
    localStorage.removeItem(key);
  } catch {
    // Storage disabled: nothing was kept.
  }
}
