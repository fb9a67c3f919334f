// The conventions every panel follows (the bar at the top of the page): one store. The bar and a
// restored state write it through `set`; the panels and the editors read it and subscribe to it,
// so nothing else keeps a copy.
//   options: what the core is asked for (angle unit, decimals, quaternion order, exact forms)
//   ui:      how the page writes requests (the product p·q means, the Euler sequence panels start with)

import { CONVENTIONS, conventionDefaults } from './operations.js';
import { t } from './i18n.js';

const listeners = new Set();

export const store = {
  // The schema's defaults (crate/src/schema.rs).
  options: conventionDefaults(CONVENTIONS.options),
  ui: conventionDefaults(CONVENTIONS.ui),

  /** Changes `part` ("options" or "ui") and tells every subscriber which keys changed. */
  set(part, patch) {
    const target = this[part];
    const changed = Object.keys(patch).filter((k) => target[k] !== patch[k]);
    if (!changed.length) return;
    Object.assign(target, patch);
    for (const f of listeners) f(part, changed);
  },

  /** Calls `f(part, changedKeys)` after every change; returns the unsubscribe function. */
  subscribe(f) {
    listeners.add(f);
    return () => listeners.delete(f);
  },
};

/** The text after an angle field's label. */
export function unitText() {
  return store.options.angle_unit === 'deg' ? t('(degrees)') : t('(radians)');
}
