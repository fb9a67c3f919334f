// The page's entry: it only wires the parts. The core (core.js) is loaded while the menu and the
// conventions bar are drawn; the controller (controller.js) answers the panels' edits; the router
// (router.js) shows the panel in the address; the conventions store (conventions.js) tells the
// controller and the bar (conventions-bar.js) of every change.
import { drawPending } from './mathml.js';
import { store } from './conventions.js';
import { PANELS } from './operations.js';
import { loadLocal, readHash, permalink } from './state.js';
import { initialLanguage, setLanguage, language } from './i18n.js';
import * as core from './core.js';
import { loadMathFont } from './math-font.js';
import { notice, offerUndo } from './notice.js';
import { keysRow } from './keys-row.js';
import { keepForOffline } from './offline.js';
import { translateStatic, glossaryBox, languageSwitch } from './page-text.js';
import { fillChoices, setOptions, setUi, summarise, bindBar } from './conventions-bar.js';
import { SPECS, panels, panelFor, remember, followSequence, conventionsChanged, rebuildPanels, useSaved, readPastesWithCore } from './controller.js';
import { currentPanel, shownPanel, show, buildNav, applyHash } from './router.js';

const { options, ui } = store;
/** Whether the page has shown its first panel (the conventions and the language redraw it). */
let started = false;

/** The last state of every panel from localStorage, then the permalink (which wins). */
function restore() {
  const all = loadLocal();
  if (all) {
    setOptions(all.options || {});
    setUi(all.ui || {});
    // Each panel's own inputs, applied when it is built (panelFor).
    useSaved(all);
  }
  applyHash();
  offerUndo();
}

function bindPage() {
  bindBar({
    shown: shownPanel,
    permalink: () => permalink(shownPanel(), { ...panelFor(shownPanel()).getState(), options, ui, lang: language() }),
    save: () => remember(),
    sequence: (value, set) => {
      // The Euler sequence of every panel that has one follows the bar (a restored state keeps
      // each panel's own), before the store's change computes the panel shown; then the panel
      // shown is computed if the store's change has not (the bar's sequence was already this
      // one, but a panel's was not).
      followSequence(value);
      set();
      remember();
      show(currentPanel());
    },
  });
  store.subscribe((part, changed) => {
    conventionsChanged(changed);
    summarise();
    if (started) show(currentPanel());
  });
  const forPaper = () => {
    drawPending();
    for (const p of panels.values()) if (p.shown) p.writeStatement();
  };
  window.addEventListener('beforeprint', forPaper);
  matchMedia('print').addEventListener('change', (e) => { if (e.matches) forPaper(); });
  keysRow();
  document.getElementById('skip').addEventListener('click', (e) => {
    const field = document.querySelector('section.panel:not([hidden]) form.inputs input[data-field], section.panel:not([hidden]) form.inputs select');
    if (!field) return;
    e.preventDefault();
    field.focus();
  });
  window.addEventListener('hashchange', () => { applyHash(); show(currentPanel()); });
}

async function start() {
  const status = document.getElementById('status');
  const opening = SPECS.get(currentPanel()) || PANELS[0];
  core.expectCore(opening);
  // The first result, where the build computed it (first-answer.js): the core is then fetched
  // once that result is on the screen, else at once (the HTML has begun to fetch it).
  const answer = core.fetchFirstAnswer(shownPanel());
  if (!core.answerComing(shownPanel())) core.startCore(opening);
  // The page's math font, fetched while the core loads where the system has none; the first
  // result waits for it (bounded), so that its formulas are not drawn in the fallback font and
  // then redrawn when it arrives.
  const mathFont = loadMathFont();
  // The language: a permalink's, else the one chosen before, else the browser's (Korean's
  // catalogue is fetched beside the core).
  let linked;
  try {
    linked = (readHash(location.hash).state || {}).lang;
  } catch {
    linked = undefined;
  }
  await setLanguage(initialLanguage(linked), { keep: false }).catch(() => setLanguage('en', { keep: false }));
  translateStatic();
  fillChoices();
  setOptions({});
  setUi({});
  buildNav();
  languageSwitch(() => {
    fillChoices();
    summarise();
    buildNav();
    rebuildPanels();
    if (started) show(currentPanel());
  });
  glossaryBox();
  if (!(await answer)) {
    try {
      await core.startCore(opening);
    } catch (err) {
      status.textContent = core.startFailed(err).message;
      return;
    }
  }
  status.remove();
  readPastesWithCore();
  bindPage();
  summarise();
  restore();
  // The math font, where it is being fetched: it comes beside the core and is there by now on
  // most loads; a slow one is not waited for past 2 s (the stack's fallback draws until then).
  await Promise.race([mathFont, new Promise((resolve) => setTimeout(resolve, 2000))]);
  // When the first result was on the page (the first frame after it was drawn; asked for before
  // it is drawn, so that this runs before the formulas of the steps below it are, mathml.js):
  // the core, if the first result came without it; when the page is idle, the schedule of the
  // offline keeping (offline.js); and the second module at the first key or pointer press.
  requestAnimationFrame(() => setTimeout(() => {
    performance.mark('xform3d:first-result');
    core.startCore(opening).then(() => { document.body.dataset.ready = 'true'; }, (err) => notice(core.startFailed(err).message));
    (window.requestIdleCallback || ((f) => setTimeout(f, 300)))(keepForOffline);
    secondModuleOnFirstTouch();
  }, 0));
  show(currentPanel());
  performance.mark('xform3d:shown');
  started = true;
}

/** The second module once the student starts working (a first key or pointer press anywhere on
 * the page), not before: a visit that only looks fetches none of it, and what copying, the
 * checker, practice and pastes need is here by the time they are used (a copy has to write the
 * clipboard within its click's user activation). */
function secondModuleOnFirstTouch() {
  const types = ['pointerdown', 'keydown'];
  const fetchIt = () => {
    for (const type of types) document.removeEventListener(type, fetchIt, true);
    core.loadExtra().catch(() => {});
  };
  for (const type of types) document.addEventListener(type, fetchIt, true);
}

start();
