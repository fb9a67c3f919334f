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
/** Whether the menu listens for the arrow keys (it is built again when the language changes). */
let keysOn = false;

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
  for (const [pid, tab] of tabs) select(tab, pid === target);
  for (const [pid, p] of panels) p.setShown(pid === target);
  // The open panel's tab in view in a menu that scrolls sideways (a phone's).
  const tab = tabs.get(target);
  if (tab && tab.parentElement) {
    const menu = document.getElementById('panel-tabs');
    const [m, b] = [menu.getBoundingClientRect(), tab.getBoundingClientRect()];
    if (b.left < m.left || b.right > m.right) menu.scrollLeft += b.left - m.left - (m.width - b.width) / 2;
  }
  computeIfStale(panel);
}

/** A tab selected or not (the WAI-ARIA tabs pattern: only the selected tab is in the Tab
 * order; the arrow keys move between the tabs). */
function select(tab, on) {
  tab.setAttribute('aria-selected', on ? 'true' : 'false');
  tab.tabIndex = on ? 0 : -1;
}

/** Left and Right (Up and Down too), Home and End move to a tab and open its panel. */
function onTabKey(e) {
  const list = [...tabs.values()];
  const k = list.indexOf(e.target);
  if (k < 0) return;
  if (e.key === 'Enter' || e.key === ' ') {
    e.preventDefault();
    e.target.click();
    return;
  }
  const to = { ArrowRight: k + 1, ArrowDown: k + 1, ArrowLeft: k - 1, ArrowUp: k - 1, Home: 0, End: list.length - 1 }[e.key];
  if (to === undefined) return;
  e.preventDefault();
  const next = list[(to + list.length) % list.length];
  next.focus();
  next.click();
}

/** The menu, grouped as the lecture groups its topics (each group named for screen readers);
 * each link's full name on hover. Drawn again in a new language. */
export function buildNav() {
  const nav = document.getElementById('panel-tabs');
  // Each group's name describes its tabs (the tab list holds only tabs).
  const groups = new Map(GROUPS.map(([id, name]) => {
    const g = el('div', { class: 'group', role: 'none' });
    g.append(el('span', { class: 'group-name', id: `group-${id}`, 'aria-hidden': 'true' }, t(name)));
    return [id, g];
  }));
  const current = shownPanel();
  tabs.clear();
  for (const p of PANELS) {
    // A tab opens its panel through the address (#id), as a link would; it has no href, so that
    // it is a tab and not a link to a place on the page.
    const tab = el('a', {
      class: 'tab', id: `tab-${p.id}`, role: 'tab', 'data-panel': p.id, title: t(panelTitle(p)),
      'aria-controls': `panel-${p.id}`, 'aria-describedby': `group-${p.group}`,
    }, t(p.short));
    tab.addEventListener('click', () => { if (location.hash !== `#${p.id}`) location.hash = p.id; });
    select(tab, p.id === current);
    tabs.set(p.id, tab);
    groups.get(p.group).append(tab);
  }
  nav.replaceChildren(...groups.values());
  if (!keysOn) {
    nav.addEventListener('keydown', onTabKey);
    keysOn = true;
  }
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
