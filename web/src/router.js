// The address and the menu: which panel is shown (#id), the menu's links grouped as the lecture
// groups its topics, and a permalink or practice link in the address, read once.
import { el } from './dom.js';
import { PANELS, GROUPS, PRACTICE, PRACTICE_LEVELS, panelTitle } from './operations.js';
import { readHash } from './state.js';
import { t } from './i18n.js';
import { notice } from './notice.js';
import { setOptions, setUi } from './conventions-bar.js';
import { SPECS, panels, panelFor, computeIfStale, stale, remember, openPractice } from './controller.js';

/** The menu's links, by panel id. */
const tabs = new Map();

/** The id in the address (a panel's, or not: show() falls back to the first panel). */
export function currentPanel() {
  try {
    return readHash(location.hash).panel;
  } catch {
    return location.hash.slice(1).split('?')[0];
  }
}

/** The id of the panel shown: the address's, else the first panel's. */
export function shownPanel() {
  return SPECS.has(currentPanel()) ? currentPanel() : PANELS[0].id;
}

/** The panel `id` shown (the first panel for an unknown id), computed if it is stale. */
export function show(id) {
  const target = SPECS.has(id) ? id : PANELS[0].id;
  const panel = panelFor(target);
  for (const [pid, tab] of tabs) tab.setAttribute('aria-current', pid === target ? 'page' : 'false');
  for (const [pid, p] of panels) p.setShown(pid === target);
  computeIfStale(panel);
}

/** The menu, grouped as the lecture groups its topics (each group named for screen readers);
 * each link's full name on hover. Drawn again in a new language. */
export function buildNav() {
  const nav = document.getElementById('panels-nav');
  const groups = new Map(GROUPS.map(([id, name]) => {
    const g = el('div', { class: 'group', role: 'group', 'aria-label': t(name) });
    g.append(el('span', { class: 'group-name', 'aria-hidden': 'true' }, t(name)));
    return [id, g];
  }));
  const current = tabs.size ? currentPanel() : null;
  tabs.clear();
  for (const p of PANELS) {
    const tab = el('a', { href: `#${p.id}`, class: 'tab', 'data-panel': p.id, title: t(panelTitle(p)) }, t(p.short));
    if (current !== null) tab.setAttribute('aria-current', p.id === current ? 'page' : 'false');
    tabs.set(p.id, tab);
    groups.get(p.group).append(tab);
  }
  nav.replaceChildren(...groups.values());
}

/** A permalink in the address bar, if there is one: validated, else the defaults and a notice. */
export function applyHash() {
  let parsed;
  try {
    parsed = readHash(location.hash);
  } catch (err) {
    notice(t('This link could not be read ({0}), so the defaults are shown.', err.message));
    return;
  }
  if (parsed.practice !== undefined) {
    const panel = panelFor(parsed.panel);
    if (!panel || !PRACTICE.has(panel.id)) {
      notice(t('This link could not be read ({0}), so the defaults are shown.', t('there is no practice on “{0}”', String(parsed.panel).slice(0, 40))));
      return;
    }
    history.replaceState(null, '', `#${parsed.panel}`);
    openPractice(panel, parsed.practice, PRACTICE_LEVELS).catch((err) => notice(String(err)));
    return;
  }
  if (!parsed.state) return;
  const panel = panelFor(parsed.panel);
  try {
    if (!panel) throw new Error(t('there is no panel “{0}”', String(parsed.panel).slice(0, 40)));
    setOptions(parsed.state.options || {});
    setUi(parsed.state.ui || {});
    panel.setState(parsed.state);
    stale(panel);
    notice('');
    // Applied: the inputs are now the page's own (saved as they are edited), so the link leaves
    // the address bar; a reload after an edit keeps the edit.
    history.replaceState(null, '', `#${parsed.panel}`);
    remember(panel);
  } catch (err) {
    notice(t('This link could not be read ({0}), so the defaults are shown.', err.message));
  }
}
