// The notice line under the header: why a link could not be read, and the undo after "Reset".
import { el } from './dom.js';
import { t } from './i18n.js';
import { saveLocal } from './state.js';
import { KEYS, read, remove } from './storage.js';

export function notice(text) {
  const box = document.getElementById('notice');
  box.textContent = text;
  box.hidden = !text;
}

/** After "Reset", once: the inputs from before it, one click away. */
export function offerUndo() {
  const before = read(KEYS.beforeReset);
  remove(KEYS.beforeReset);
  if (!before) return;
  const box = document.getElementById('notice');
  const undo = el('button', { type: 'button', 'data-testid': 'undo-reset' }, t('Undo the reset'));
  undo.addEventListener('click', () => {
    try {
      saveLocal(JSON.parse(before));
    } catch {
      // A damaged copy: the reset stands.
    }
    location.reload();
  });
  box.replaceChildren(`${t("Every panel was reset to the lecture's examples.")} `, undo);
  box.hidden = false;
}
