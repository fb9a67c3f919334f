// Offline use: the service worker (dist/sw.js, made at build time by scripts/make-sw.mjs; not
// from disk or the dev server) keeps every file the page needs offline as it installs (the second
// module, the 3D view, the Korean catalogue, practice, the math font: about 600 KB gzip), and
// every file a visit fetches from then on. So it is registered only once the page has been open
// for half a minute on a connection not marked as metered (Save-Data) or slow, or at once from the
// footer's button; a visit that ends sooner fetches only what it used. Once registered, it serves
// every later visit.
import { t } from './i18n.js';

/** How long the page is open before it keeps itself for offline use. */
const KEEP_AFTER_MS = 30_000;

/** Whether the browser says the connection is metered or slow (Network Information API, where
 * there is one). */
function metered() {
  const c = navigator.connection;
  return !!c && (c.saveData === true || /2g$/.test(c.effectiveType || ''));
}

let keeping = null;

/** Registers the worker (once) and says so in the footer when it has installed. */
function keep() {
  if (!keeping) {
    keeping = navigator.serviceWorker.register('./sw.js')
      .then(() => navigator.serviceWorker.ready)
      .then(() => {
        document.body.dataset.offline = 'kept';
        const status = document.getElementById('offline-status');
        if (status) status.textContent = t('Kept: the calculator now opens offline too.');
        const button = document.getElementById('keep-offline');
        if (button) button.hidden = true;
      }, () => { keeping = null; });
  }
  return keeping;
}

/** Called when the page is idle after its first result: a page the worker serves already is
 * kept; else the footer's button, and the keeping in half a minute. */
export function keepForOffline() {
  if (!(import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol.startsWith('http'))) return;
  if (navigator.serviceWorker.controller) {
    keep();
    return;
  }
  const button = document.getElementById('keep-offline');
  if (button) {
    button.hidden = false;
    button.addEventListener('click', () => keep());
  }
  setTimeout(() => { if (!metered()) keep(); }, KEEP_AFTER_MS);
}
