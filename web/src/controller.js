// The controller: the panels, built on first use, and what they ask for — one call into the core
// per edit (update), the answer checker, practice, copying — answered by calling the panels'
// methods (render, renderError, renderVerdict, …), never by writing their fields.
import { exportRows } from './render.js';
import { setPasteReader } from './editor.js';
import { store } from './conventions.js';
import { PANELS, asTheBarWrites } from './operations.js';
import { Panel } from './panel.js';
import { firstLoad } from './first-load.js';
import { loadLocal, saveLocal } from './state.js';
import { t, language, loadCatalogue } from './i18n.js';
import { notice } from './notice.js';
import { copyFormat, copyNumbers } from './conventions-bar.js';
import * as core from './core.js';

const { options, ui } = store;

/** The panels' specs by id (the schema's). */
export const SPECS = new Map(PANELS.map((p) => [p.id, p]));
/** The panels built so far, by id, each when it is first shown (the first result waits for one
 * panel, not fourteen). */
export const panels = new Map();
/** What each panel last computed: its half and request (for copying and the answer checker). */
const computed = new WeakMap();
/** Whether a panel has been computed since its inputs or the conventions last changed. */
const fresh = new WeakSet();
/** The saved inputs of every panel (localStorage), applied to each as it is built. */
let saved = null;
/** The bar's Euler sequence, once it has been pushed into the panels this visit. */
let followed = null;

/** Every panel's saved inputs, applied to each as it is built. */
export function useSaved(all) {
  saved = all;
}

/** The panel `id`, built (with its saved inputs) on first use; undefined for no such panel. */
export function panelFor(id) {
  let panel = panels.get(id);
  if (panel || !SPECS.has(id)) return panel;
  panel = new Panel(SPECS.get(id));
  panel.bind(HANDLERS);
  document.getElementById('panels').append(panel.section);
  panels.set(id, panel);
  if (saved && saved[id]) {
    try {
      panel.setState(saved[id]);
    } catch {
      // A stale or damaged entry: that panel keeps its defaults.
    }
  }
  if (followed !== null) followSequenceIn(panel, followed);
  return panel;
}

/** Saves a panel's inputs (when given) with the options and the conventions bar. */
export function remember(panel) {
  const all = loadLocal() || {};
  // An exercise's inputs are not the panel's own: what was there before comes back after it.
  const own = panel ? panel.ownState() : null;
  if (own) all[panel.id] = own;
  all.options = options;
  all.ui = ui;
  saveLocal(all);
}

/** The panel computed, unless it has been since its inputs or the conventions last changed. */
export function computeIfStale(panel) {
  if (!fresh.has(panel)) {
    update(panel);
    fresh.add(panel);
  }
}

/** The panel is to be computed again when it is next shown. */
export function stale(panel) {
  fresh.delete(panel);
}

/** One edit, one call into the core: the panel's operation computed and drawn, or its error
 * shown next to the field that caused it (the last good result kept, dimmed). */
export function update(panel) {
  try {
    // An exercise says which product it asks for; the bar's switch does not change it.
    const operation = panel.practising ? panel.operation() : asTheBarWrites(panel.operation(), ui);
    const request = panel.points ? { operation, options, points: panel.points.points } : { operation, options };
    const m = core.coreFor(SPECS.get(panel.id));
    const answer = core.takeFirstAnswer(panel.id, request);
    if (answer) {
      // The core's own answer to this request, computed when the page was built: shown even
      // where the core is here already, whose first call is its slowest (V8 compiles each of
      // its functions on first use).
      performance.mark('xform3d:first-answer');
      computed.set(panel, { half: panel.half, request });
      remember(panel);
      if (panel.half === 'interpolation') panel.render(answer.derivation, { curves: answer.curves });
      else panel.render(answer, { operation });
      layoutNow(panel);
      return;
    }
    const starting = core.stillStarting();
    if (!m && starting) {
      // The core is still starting (the first result came with the page): computed when it is.
      panel.renderPending();
      starting.then(() => update(panel), (err) => panel.renderError(core.startFailed(err)));
      return;
    }
    if (!m) {
      // A panel of another menu group than the first load's: computed once the second module is
      // here, or where it cannot be loaded, the lean build of the panel's group.
      const lean = firstLoad(SPECS.get(panel.id) || PANELS[0]);
      whenSecondModule(panel, (err) => core.loadLean(lean).then(() => update(panel), () => panel.renderError(core.extraFailed(err))));
      return;
    }
    const t0 = performance.now();
    const d = core.call(m, panel.half, request);
    // The one call into the core per edit, timed for `make bench` (tests/bench/page.spec.js).
    performance.measure('xform3d:compute', { start: t0 });
    computed.set(panel, { half: panel.half, request });
    remember(panel);
    if (panel.half === 'interpolation') panel.render(d.derivation, { curves: d.curves });
    else panel.render(d, { operation });
    layoutNow(panel);
  } catch (err) {
    if (!core.secondModule() && core.inSecondModule(err)) {
      // What a lean build leaves out (another operation, a conversion's other input, a chain's
      // other item, a paste): the request is computed again by the second module.
      whenSecondModule(panel);
      return;
    }
    panel.renderError(err);
  }
}

/** Computes `panel` again once the second module is here (fetched now if it is not on its way),
 * saying so meanwhile above its last result; `failed(err)` if it cannot be loaded (by default,
 * the panel says so inline). */
function whenSecondModule(panel, failed) {
  panel.renderPending(core.NOT_HERE);
  core.loadExtra().then(() => update(panel), failed || ((err) => panel.renderError(core.extraFailed(err))));
}

/** Lays the page out at once, in the time left before the next frame, so that the frame which
 * shows the new result only paints it. The work is the same, done sooner; steps off screen are
 * still not laid out (content-visibility, style.css). */
function layoutNow(panel) {
  panel.section.getBoundingClientRect();
}

/** The answer checker (second module) against the panel's last computed request. */
function check(panel, answer) {
  const last = computed.get(panel);
  if (!last) return;
  const m = core.secondModule();
  if (!m) {
    panel.renderVerdict({ pending: t('Loading the answer checker…') });
    core.loadExtra().then(() => panel.runCheck(), (err) => panel.renderVerdict(core.extraFailed(err)));
    return;
  }
  try {
    // An exercise may ask for another result than the first (a decomposition's factor).
    const key = panel.exerciseKey();
    panel.renderVerdict(m.checkAnswer({ half: last.half, request: last.request, answer, ...(key ? { key } : {}) }));
  } catch (err) {
    panel.renderVerdict(err && err.message ? err : { message: String(err) });
  }
}

/** An exercise of the core's for `panel` (the second module), in the bar's angle unit and
 * quaternion order. */
async function exerciseFor(panel, level, seed) {
  const m = await core.loadExtra().catch((err) => { throw core.extraFailed(err); });
  return m.practice(panel.id, level, seed, options.angle_unit, options.quat_order);
}

/** Practice mode on or off: on, a new exercise (or `open`'s) loaded into the panel's inputs,
 * which are kept aside until practice ends. */
async function practiceMode(panel, on, open) {
  if (on) {
    const view = await panel.practiceView();
    panel.enterPractice();
    view.open();
    const { newSeed } = await import('./practice.js');
    const { level, seed } = open || { level: Number(view.level.value) || 1, seed: newSeed() };
    return view.start(level, seed);
  }
  if (!panel.practice) return undefined;
  panel.leavePractice();
  update(panel);
  return undefined;
}

/** A practice link's exercise (`level-seed`), or a new one with a notice when it is damaged. */
export async function openPractice(panel, param, levels) {
  const { readPracticeParam } = await import('./practice.js');
  let open;
  try {
    open = readPracticeParam(param, levels);
    notice('');
  } catch (err) {
    notice(t('This exercise link could not be read ({0}), so a new exercise is shown.', err.message));
  }
  return practiceMode(panel, true, open);
}

/** Puts `text` on the clipboard (and in the copied box, to see it), and says so on the button. */
async function writeCopy(text, button) {
  const idle = button.textContent;
  const out = document.getElementById('copied');
  out.textContent = text;
  try {
    await navigator.clipboard.writeText(text);
    button.textContent = t('Copied');
  } catch {
    button.textContent = t('Copy failed: the text is shown below');
  }
  setTimeout(() => { button.textContent = idle; }, 1500);
}

async function copyResult(r, button) {
  const numbers = copyNumbers(copyFormat(), options.exact);
  let m;
  try {
    m = await core.loadExtra();
  } catch (err) {
    button.textContent = core.extraFailed(err).message;
    return;
  }
  const text = m.exportValue({ rows: exportRows(r.value), format: copyFormat(), numbers, precision: options.precision });
  await writeCopy(text, button);
}

/** The derivation on the page, copied as LaTeX (a document pdflatex compiles) or, where Copy as
 * is Markdown, as Markdown; `step` copies that step alone. One call into the core, on click. */
async function copyDerivation(panel, button, step) {
  const last = computed.get(panel);
  if (!last) return;
  const kind = copyFormat() === 'markdown' ? 'markdown' : 'latex';
  try {
    const m = await core.loadExtra().catch((err) => { throw core.extraFailed(err); });
    // In Korean, the core writes the sentences from the page's catalogue (and a LaTeX document
    // loads ko.TeX); the title and the givens' labels are the panel's, as shown.
    const catalogue = language() === 'en' ? null : await loadCatalogue();
    const text = m.copyDerivation(last.half, last.request, kind, panel.title, panel.givens(), step, catalogue);
    await writeCopy(text, button);
  } catch (err) {
    panel.renderError(err);
  }
}

const HANDLERS = {
  edit: (panel) => update(panel),
  practise: async (panel, level, seed) => {
    const e = await exerciseFor(panel, level, seed);
    panel.setState(JSON.parse(e.state));
    panel.setAnswer('');
    panel.renderVerdict(null);
    update(panel);
    return e;
  },
  exercise: exerciseFor,
  practiceLink: (panel, level, seed) => new URL(`#${panel.id}?practice=${level}-${seed}`, location.href).href,
  practiceMode: (panel, on) => practiceMode(panel, on).catch((err) => panel.renderError(core.extraFailed(err))),
  example: (panel, state) => {
    panel.setState(state);
    update(panel);
  },
  check,
  copyResult,
  copyStep: (panel, k, button) => copyDerivation(panel, button, k),
  copyDerivation: (panel, button) => copyDerivation(panel, button),
  snippets: (request) => core.loadExtra().then((m) => m.snippets(request)),
};

/** The Euler sequence of every panel that has one follows the bar (each can still be edited);
 * a panel built later follows it too. */
export function followSequence(sequence) {
  followed = sequence;
  for (const panel of panels.values()) followSequenceIn(panel, sequence);
}

function followSequenceIn(panel, sequence) {
  if (panel.followSequence(sequence)) fresh.delete(panel);
}

/** A change of the conventions store: every panel is computed again when next shown; a new
 * quaternion order or product redraws the editors that depend on it; an exercise's angles (and
 * quaternion rows) were typed in the old unit (order): the same exercise again, in the new one. */
export function conventionsChanged(changed) {
  if (changed.includes('quat_order') || changed.includes('product')) {
    for (const p of panels.values()) p.redrawEditor();
  }
  for (const p of panels.values()) fresh.delete(p);
  if (changed.includes('angle_unit') || changed.includes('quat_order')) {
    for (const p of panels.values()) p.restartExercise();
  }
}

/** Every panel built so far, built again in the language now in use, with its inputs (and the
 * answer being checked). */
export function rebuildPanels() {
  const kept = [...panels].map(([id, p]) => [id, p.getState(), p.answerText()]);
  for (const p of panels.values()) p.section.remove();
  panels.clear();
  for (const [id, state, answer] of kept) {
    const p = panelFor(id);
    try {
      p.setState(state);
    } catch {
      // Cannot happen (the state is the panel's own); the panel keeps its defaults.
    }
    p.setAnswer(answer);
  }
}

/** The paste reader is in the second module only (crate/src/bindings.rs): a paste before it is
 * here fetches it, and is read again (`again`) once it is, or says why it could not be. */
export function readPastesWithCore() {
  let pasteFailure = null;
  setPasteReader((text, again) => {
    const m = core.secondModule();
    if (m) return m.parsePaste(text, options.angle_unit);
    if (pasteFailure) {
      const err = pasteFailure;
      pasteFailure = null;
      throw core.extraFailed(err);
    }
    core.loadExtra().then(again, (err) => {
      pasteFailure = err;
      again();
    });
    throw { field: 'paste', message: t('Reading the paste…'), pending: true };
  });
}
