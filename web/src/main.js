// The page: one panel per operation, one wasm call per edit, errors next to their fields, and the
// last good result kept (dimmed) while the input is bad.
// The first load is the core of the first panel only, a lean build of its operation (loadFirst);
// the other panels and everything else, and what a lean build leaves out, come from the second
// module, fetched when idle after the first result or on first use (loadExtra).
import { el, exportRows, drawPending } from './render.js';
import { setPasteReader } from './editor.js';
import { store } from './conventions.js';
import { PANELS, GROUPS, CONVENTIONS, PRACTICE, PRACTICE_LEVELS, panelTitle, withProduct } from './operations.js';
import { Panel } from './panel.js';
import { firstLoad, leanBuild, computes } from './first-load.js';
import { readHash, permalink, shareLink, saveLocal, loadLocal, cleanOptions, cleanUi, conventionOk, limit } from './state.js';
import { t, initialLanguage, setLanguage, onLanguage, language, LANGUAGES, glossary, loadCatalogue } from './i18n.js';

// The conventions bar's store (conventions.js): read here, written only through store.set.
const { options, ui } = store;
const COPY_KEY = 'xform3d.copyFormat';
const UNDO_KEY = 'xform3d.beforeReset';

function setUi(u) {
  store.set('ui', cleanUi(u));
  document.getElementById('opt-product').value = ui.product;
  document.getElementById('opt-sequence').value = ui.sequence;
}
const copy = { format: CONVENTIONS.copy.value };
try {
  const saved = localStorage.getItem(COPY_KEY);
  if (conventionOk(CONVENTIONS.copy, saved)) copy.format = saved;
} catch {
  // Storage disabled: the default format.
}

/** The bar's labels and choices, as the schema states them (the HTML has the controls only). */
function fillChoices() {
  const ids = { angle_unit: 'opt-unit', quat_order: 'opt-order', exact: 'opt-exact', precision: 'opt-precision', product: 'opt-product', sequence: 'opt-sequence', format: 'opt-copy' };
  for (const f of [...CONVENTIONS.options, ...CONVENTIONS.ui, CONVENTIONS.copy]) {
    const id = ids[f.id];
    const label = f.kind === 'checkbox' ? document.getElementById(`${id}-text`) : document.querySelector(`label[for="${id}"]`);
    label.textContent = t(f.label);
    if (f.hint) document.getElementById(`${id}-hint`).textContent = t(f.hint);
    if (f.kind !== 'select') continue;
    const select = document.getElementById(id);
    const chosen = select.value;
    select.replaceChildren(...f.options.map(([value, text]) => el('option', { value }, t(text))));
    if (chosen) select.value = chosen;
  }
  const precision = document.getElementById('opt-precision');
  precision.max = String(limit('precision_max'));
}

// The second module: the whole core (crate/src/bindings.rs, default features): interpolation, the
// mean and align panels, the checker, copying and code snippets, and the half of the core the
// first load did not bring.
let extra = null;
let extraLoading = null;
function loadExtra() {
  if (!extraLoading) {
    extraLoading = import('../pkg/xform3d.js').then(async (m) => {
      await instantiate(m, 'full');
      extra = m;
      document.body.dataset.extra = 'ready';
      warmUp(m);
      return m;
    });
    // A failed fetch is tried again on the next use.
    extraLoading.catch(() => { extraLoading = null; });
  }
  return extraLoading;
}

/** A copy of `value` with each plain number in its texts moved by `k` thousandths (an edit's
 * new numbers: the core's caches do not answer them). */
function nudged(value, k) {
  if (typeof value === 'string') return /^-?\d+(\.\d+)?$/.test(value) ? String(Number(value) + k / 1000) : value;
  if (Array.isArray(value)) return value.map((v) => nudged(v, k));
  if (value && typeof value === 'object') return Object.fromEntries(Object.entries(value).map(([key, v]) => [key, nudged(v, k)]));
  return value;
}

// Calls in the warm-up: V8 runs a wasm function in its baseline code until it has run for a while,
// then in optimised code, nearly twice as fast: without the warm-up a student's first edits are
// the slow ones.
const WARM_UP_CALLS = 60;
/** Whether the second module has computed an edit (the warm-up stops then). */
let edited = false;

/** The second module's first calls are its slowest (V8 compiles each of its functions on first
 * use and optimises them only once they have run for a while; the exact-value tables are built
 * on the first): made when it arrives, in idle time and a few at a time, with the last request of
 * the panel shown, its numbers nudged a little more each time (the answers dropped), so that the student's next
 * keystrokes, which it computes, meet optimised code. An edit ends it: the edits warm it too. */
function warmUp(m) {
  const idle = window.requestIdleCallback || ((f) => setTimeout(() => {
    const end = performance.now() + 8;
    f({ timeRemaining: () => end - performance.now() });
  }, 50));
  let made = 0;
  const slice = (deadline) => {
    const shown = [...panels.values()].find((p) => !p.section.hidden);
    const last = shown && computed.get(shown);
    if (!last || edited) return;
    do {
      try {
        const request = nudged(last.request, made);
        if (last.half === 'transform') m.compute(request);
        else if (last.half === 'rotation') m.computeRotation(request);
        else return;
      } catch {
        // An error is an answer too: the code it ran is as warm.
      }
      made++;
    } while (made < WARM_UP_CALLS && deadline.timeRemaining() > 4);
    if (made >= WARM_UP_CALLS) document.body.dataset.warm = 'true';
    else if (!document.hidden) idle(slice);
  };
  idle(slice);
}
// The first load (first-load.js): the lean build of the first panel's operation
// (web/pkg-lean/<op>: compute or computeRotation, knowing that operation, and for a composite
// the operations of the example it opens with), or the second module itself for a panel only it
// computes. The HTML fetches the same one (vite.config.js), or the second module where the
// service worker serves the page (its cache holds that one, not the lean builds). The single file
// carries the second module only: its bytes are all on disk already.
const LEAN = import.meta.glob('../pkg-lean/*/xform3d.js');
/** The lean builds started (which → promise of its glue, instantiated). */
const leans = new Map();
/** The lean builds here (which → glue). */
const leanReady = new Map();
function loadLean(which) {
  if (!leans.has(which)) {
    const load = LEAN[`../pkg-lean/${which}/xform3d.js`];
    const p = (load ? load() : Promise.reject(new Error(`no lean build ${which}`))).then(async (m) => {
      await instantiate(m, which);
      leanReady.set(which, m);
      return m;
    });
    // A failed fetch is tried again on the next use.
    p.catch(() => leans.delete(which));
    leans.set(which, p);
  }
  return leans.get(which);
}

/** What the start loaded: { build, core }, null while it is loading; { build: null, core: null }
 * where the second module was the first load and failed for a panel no lean build computes (the
 * page starts anyway, and that panel says inline that its part could not be loaded). */
let first = null;
async function loadFirst(spec) {
  const early = self.xform3dFirst;
  let which = import.meta.env.MODE === 'single' || (early && early.build === 'full') ? 'full' : firstLoad(spec);
  if (which === 'full') {
    try {
      first = { build: 'full', core: await loadExtra() };
      return;
    } catch (err) {
      // The page starts anyway, with the panel's lean build where it has one: other panels then
      // load their own when the second module still fails (update).
      if (import.meta.env.MODE === 'single') throw err;
      which = leanBuild(spec);
      if (!which) {
        first = { build: null, core: null };
        return;
      }
    }
  }
  first = { build: which, core: await loadLean(which) };
}

/** Starts the glue `m` of build `which`: from the module the HTML began to compile, if it is that
 * build's (vite.config.js, preloadFirstLoad) and compiled, else from a fetch of its wasm. */
async function instantiate(m, which) {
  const early = self.xform3dFirst;
  if (early && early.build === which && early.module) {
    try {
      return await m.default({ module_or_path: await early.module });
    } catch {
      // Not compiled (a server that does not send the wasm as application/wasm, a failed
      // fetch): the glue's own fetch, with its fallbacks.
    }
  }
  return m.default();
}

// The first result of the panel in the address, where the build computed it (first-answer.js):
// fetched by the HTML beside the core, and shown once, for exactly the request it answers.
let firstAnswer = null;
/** The core's start (loadFirst), for the edits made before it is there. */
let starting = null;
/** Whether the page has shown its first panel (the conventions and the language redraw it). */
let started = false;

/** The first answer the HTML fetched for panel `id`: { panel, request, answer }, or null (none
 * for that panel, a failed fetch or a damaged file: the first result is then the core's). */
async function fetchedAnswer(id, ready) {
  const early = self.xform3dFirst;
  if (!early || !early.answer || early.panel !== id) return null;
  try {
    // Not waited for past the core: where the core is here before the file has begun to come
    // (a slow server), the core computes the first result. Once it has begun, its body (a few KB)
    // is read.
    const r = await Promise.race([early.answer, ready.then(() => null, () => null)]);
    const file = r && r.ok ? await r.json() : null;
    return file && typeof file.request === 'string' && file.answer && typeof file.answer === 'object' ? { panel: id, ...file } : null;
  } catch {
    return null;
  }
}

/** The first answer, if it answers exactly `request` of `panel`; taken once. */
function takeFirstAnswer(panel, request) {
  const a = firstAnswer;
  if (!a || a.panel !== panel.id) return null;
  firstAnswer = null;
  return JSON.stringify(request) === a.request ? a.answer : null;
}

function startFailed(err) {
  return { field: 'request', message: t('The calculator could not start: {0}', String(err)) };
}

/** The module that computes `panel`: the second module once it is here (the same core built for
 * speed, opt-level 3: a 7-matrix call takes ~0.25 ms in it against ~0.45 ms in the lean builds,
 * `node tests/bench/core-call.mjs`), until then a lean build here that computes it; null while
 * none can. */
function coreFor(panel) {
  if (extra) return extra;
  const spec = SPECS.get(panel.id);
  for (const [which, m] of leanReady) if (spec && computes(which, spec)) return m;
  return null;
}

function extraFailed(err) {
  return { field: 'request', message: t('This part of the calculator could not be loaded ({0}); check the connection and try again.', err && err.message ? err.message : String(err)) };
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
  // Exact forms where the exact-values box is ticked (LaTeX, plain, Markdown); every decimal at
  // the Decimals setting, as shown.
  const numbers = options.exact ? 'exact' : 'rounded';
  let m;
  try {
    m = await loadExtra();
  } catch (err) {
    button.textContent = extraFailed(err).message;
    return;
  }
  const text = m.exportValue({ rows: exportRows(r.value), format: copy.format, numbers, precision: options.precision });
  await writeCopy(text, button);
}

/** The derivation on the page, copied as LaTeX (a document pdflatex compiles) or, where Copy as
 * is Markdown, as Markdown; `step` copies that step alone. One call into the core, on click. */
async function copyDerivation(panel, button, step) {
  const last = computed.get(panel);
  if (!last) return;
  const kind = copy.format === 'markdown' ? 'markdown' : 'latex';
  try {
    const m = await loadExtra().catch((err) => { throw extraFailed(err); });
    // In Korean, the core writes the sentences from the page's catalogue (and a LaTeX document
    // loads ko.TeX); the title and the givens' labels are the panel's, as shown.
    const catalogue = language() === 'en' ? null : await loadCatalogue();
    const text = m.copyDerivation(last.half, last.request, kind, panel.title, panel.givens(), step, catalogue);
    await writeCopy(text, button);
  } catch (err) {
    panel.renderError(err);
  }
}

/** The panels, by id, each built when it is first shown (the first result waits for one panel,
 * not fourteen); their menu links; what each last computed (its half and request, for copying
 * and the answer checker). */
const SPECS = new Map(PANELS.map((p) => [p.id, p]));
const panels = new Map();
const tabs = new Map();
const computed = new WeakMap();
/** The saved inputs of every panel (localStorage), applied to each as it is built. */
let saved = null;
/** The bar's Euler sequence, once it has been pushed into the panels this visit. */
let followed = null;

/** The panel `id`, built (with its saved inputs) on first use; undefined for no such panel. */
function panelFor(id) {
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
function remember(panel) {
  const all = loadLocal() || {};
  // An exercise's inputs are not the panel's own: what was there before comes back after it.
  if (panel && !panel.practising) all[panel.id] = panel.getState();
  all.options = options;
  all.ui = ui;
  saveLocal(all);
}

/** One edit, one call into the core: the panel's operation computed and drawn, or its error
 * shown next to the field that caused it (the last good result kept, dimmed). */
function update(panel) {
  try {
    // An exercise says which product it asks for; the bar's switch does not change it.
    const operation = panel.practising ? panel.operation() : withProduct(panel.operation(), ui);
    const request = panel.points ? { operation, options, points: panel.points.points } : { operation, options };
    const m = coreFor(panel);
    const answer = takeFirstAnswer(panel, request);
    if (answer) {
      // The core's own answer to this request, computed when the page was built: shown even
      // where the core is here already, whose first call is its slowest (V8 compiles each of
      // its functions on first use).
      performance.mark('xform3d:first-answer');
      computed.set(panel, { half: panel.half, request });
      remember(panel);
      panel.render(answer, { operation });
      layoutNow(panel);
      return;
    }
    if (!m && !first && starting) {
      // The core is still starting (the first result came with the page): computed when it is.
      panel.renderPending();
      starting.then(() => update(panel), (err) => panel.renderError(startFailed(err)));
      return;
    }
    if (!m) {
      // The second module's panels (the interpolation, the mean, the alignment), and the other
      // panels until it or their own lean build is here: computed as soon as one is. Where the
      // second module cannot be loaded, the panel's own lean build, if it has one.
      const lean = leanBuild(SPECS.get(panel.id) || {});
      whenSecondModule(panel, lean && ((err) => loadLean(lean).then(() => update(panel), () => panel.renderError(extraFailed(err)))));
      return;
    }
    if (panel.half === 'interpolation') {
      const t0 = performance.now();
      const r = m.interpolate(request);
      performance.measure('xform3d:compute', { start: t0 });
      computed.set(panel, { half: 'interpolation', request });
      remember(panel);
      panel.render(r.derivation, { curves: r.curves });
      layoutNow(panel);
      return;
    }
    if (m === extra) edited = true;
    const t0 = performance.now();
    const d = panel.half === 'transform' ? m.compute(request) : m.computeRotation(request);
    // The one call into the core per edit, timed for the speed spec.
    performance.measure('xform3d:compute', { start: t0 });
    computed.set(panel, { half: panel.half, request });
    remember(panel);
    panel.render(d, { operation });
    layoutNow(panel);
  } catch (err) {
    if (!extra && inSecondModule(err)) {
      // What a lean build leaves out (another operation, a conversion's other input, a chain's
      // other item, a paste): the request is computed again by the second module.
      whenSecondModule(panel);
      return;
    }
    panel.renderError(err);
  }
}

/** What a lean build answers a request it holds no code for with (crate/src/text/input.rs,
 * NOT_HERE), and what a panel waiting for the second module says. */
const NOT_HERE = 'Loading the rest of the calculator…';

/** Whether the core's error `err` is a lean build's NOT_HERE (as such, or inside a chain item's
 * message). */
function inSecondModule(err) {
  const said = (s) => !!s && typeof s === 'object' && (s.id === NOT_HERE || [...(s.args || []), ...(s.more || [])].some(said));
  return !!err && typeof err === 'object' && said(err.say);
}

/** Computes `panel` again once the second module is here (fetched now if it is not on its way),
 * saying so meanwhile above its last result; `failed(err)` if it cannot be loaded (by default,
 * the panel says so inline). */
function whenSecondModule(panel, failed) {
  panel.renderPending(NOT_HERE);
  loadExtra().then(() => update(panel), failed || ((err) => panel.renderError(extraFailed(err))));
}

/** Lays the page out at once, in the time left before the next frame, so that the frame which
 * shows the new result only paints it: ~2–4 ms less from keystroke to painted on the 7-matrix
 * and rotate panels (tests/e2e/speed.spec.js). The work is the same, done sooner; steps off
 * screen are still not laid out (content-visibility, style.css). */
function layoutNow(panel) {
  panel.section.getBoundingClientRect();
}

/** The answer checker (second module) against the panel's last computed request. */
function check(panel, answer) {
  const last = computed.get(panel);
  if (!last) return;
  if (!extra) {
    panel.renderVerdict({ pending: t('Loading the answer checker…') });
    loadExtra().then(() => panel.runCheck(), (err) => panel.renderVerdict(extraFailed(err)));
    return;
  }
  try {
    // An exercise may ask for another result than the first (a decomposition's factor).
    const label = panel.practising && panel.practice.exercise ? panel.practice.exercise.label : undefined;
    panel.renderVerdict(extra.checkAnswer({ half: last.half, request: last.request, answer, ...(label ? { label } : {}) }));
  } catch (err) {
    panel.renderVerdict(err && err.message ? err : { message: String(err) });
  }
}

/** An exercise of the core's for `panel` (the second module), in the bar's angle unit and
 * quaternion order. */
async function exerciseFor(panel, level, seed) {
  const m = await loadExtra().catch((err) => { throw extraFailed(err); });
  return m.practice(panel.id, level, seed, options.angle_unit, options.quat_order);
}

/** Practice mode on or off: on, a new exercise (or `open`'s) loaded into the panel's inputs,
 * which are kept aside until practice ends. */
async function practiceMode(panel, on, open) {
  if (on) {
    const view = await panel.practiceView();
    if (!panel.practising) {
      panel.beforePractice = panel.getState();
      panel.practising = true;
    }
    view.open();
    const { newSeed } = await import('./practice.js');
    const { level, seed } = open || { level: Number(view.level.value) || 1, seed: newSeed() };
    return view.start(level, seed);
  }
  if (!panel.practice) return undefined;
  panel.practising = false;
  panel.practice.close();
  if (panel.beforePractice) {
    try {
      panel.setState(panel.beforePractice);
    } catch {
      // Cannot happen (the state is the panel's own).
    }
  }
  panel.beforePractice = null;
  panel.answer.value = '';
  update(panel);
  return undefined;
}

/** A practice link's exercise (`level-seed`), or a new one with a notice when it is damaged. */
async function openPractice(panel, param) {
  const { readPracticeParam } = await import('./practice.js');
  let open;
  try {
    open = readPracticeParam(param, PRACTICE_LEVELS);
    notice('');
  } catch (err) {
    notice(t('This exercise link could not be read ({0}), so a new exercise is shown.', err.message));
  }
  return practiceMode(panel, true, open);
}

const HANDLERS = {
  edit: (panel) => update(panel),
  practise: async (panel, level, seed) => {
    const e = await exerciseFor(panel, level, seed);
    panel.setState(JSON.parse(e.state));
    panel.answer.value = '';
    panel.renderVerdict(null);
    update(panel);
    return e;
  },
  exercise: exerciseFor,
  practiceLink: (panel, level, seed) => new URL(`#${panel.id}?practice=${level}-${seed}`, location.href).href,
  practiceMode: (panel, on) => practiceMode(panel, on).catch((err) => panel.renderError(extraFailed(err))),
  example: (panel, state) => {
    panel.setState(state);
    update(panel);
  },
  check,
  copyResult,
  copyStep: (panel, k, button) => copyDerivation(panel, button, k),
  copyDerivation: (panel, button) => copyDerivation(panel, button),
  snippets: (request) => loadExtra().then((m) => m.snippets(request)),
};

/** Whether a panel has been computed since its inputs or the conventions last changed. */
const fresh = new WeakSet();

function show(id) {
  const target = SPECS.has(id) ? id : PANELS[0].id;
  const panel = panelFor(target);
  for (const [pid, tab] of tabs) tab.setAttribute('aria-current', pid === target ? 'page' : 'false');
  for (const [pid, p] of panels) p.section.hidden = pid !== target;
  if (!fresh.has(panel)) {
    update(panel);
    fresh.add(panel);
  }
}

function buildOptions() {
  const unit = document.getElementById('opt-unit');
  const precision = document.getElementById('opt-precision');
  unit.addEventListener('change', () => store.set('options', { angle_unit: unit.value }));
  const exact = document.getElementById('opt-exact');
  exact.addEventListener('change', () => store.set('options', { exact: exact.checked }));
  const format = document.getElementById('opt-copy');
  format.value = copy.format;
  format.addEventListener('change', () => {
    copy.format = format.value;
    localStorage.setItem(COPY_KEY, format.value);
  });
  const linkButton = document.getElementById('permalink');
  linkButton.addEventListener('click', async () => {
    const id = SPECS.has(currentPanel()) ? currentPanel() : PANELS[0].id;
    // The link is copied, not left in the address bar: a link there would win over later edits
    // at the next reload.
    const url = new URL(permalink(id, { ...panelFor(id).getState(), options, ui, lang: language() }), location.href).href;
    await shareLink(url, linkButton, () => t('Permalink'));
  });
  document.getElementById('reset').addEventListener('click', () => {
    // Undoable: the inputs are kept aside until the page has been reloaded once.
    const all = loadLocal();
    if (all) localStorage.setItem(UNDO_KEY, JSON.stringify(all));
    localStorage.removeItem('xform3d.state');
    history.replaceState(null, '', `#${SPECS.has(currentPanel()) ? currentPanel() : PANELS[0].id}`);
    location.reload();
  });
  const product = document.getElementById('opt-product');
  product.addEventListener('change', () => {
    store.set('ui', { product: product.value });
    remember();
  });
  const sequence = document.getElementById('opt-sequence');
  sequence.addEventListener('change', () => {
    const value = sequence.value.trim().slice(0, limit('sequence_chars'));
    // The Euler sequence of every panel that has one follows the bar (a restored state keeps
    // each panel's own), before the store's change computes the panel shown.
    followSequence(value);
    store.set('ui', { sequence: value });
    remember();
    // Computes the panel shown if the store's change has not (the bar's sequence was already
    // this one, but a panel's was not).
    show(currentPanel());
  });
  const order = document.getElementById('opt-order');
  order.addEventListener('change', () => store.set('options', { quat_order: order.value }));
  precision.addEventListener('input', () => {
    const n = Number.parseInt(precision.value, 10);
    if (conventionOk(CONVENTIONS.options.find((f) => f.id === 'precision'), n)) store.set('options', { precision: n });
  });
}

/**
 * The panels follow the conventions store: every change is a new computation of the panel shown
 * (the others when they are next shown); a new quaternion order or product redraws the editors
 * that depend on it; the bar's summary line follows.
 */
function followConventions() {
  store.subscribe((part, changed) => {
    if (changed.includes('quat_order')) {
      for (const p of panels.values()) if (p.editor.render) p.editor.render();
    }
    if (changed.includes('product')) {
      const algebra = panels.get('algebra');
      if (algebra) algebra.editor.render();
    }
    for (const p of panels.values()) fresh.delete(p);
    if (changed.includes('angle_unit') || changed.includes('quat_order')) {
      // An exercise's angles (and quaternion rows) were typed in the old unit (order): the same
      // exercise again, in the new one.
      for (const p of panels.values()) if (p.practising && p.practice.exercise) p.practice.start(p.practice.exercise.level, p.practice.exercise.seed);
    }
    summarise();
    if (started) show(currentPanel());
  });
}

/** The Euler sequence of every panel that has one follows the bar (each can still be edited);
 * a panel built later follows it too. */
function followSequence(sequence) {
  followed = sequence;
  for (const panel of panels.values()) followSequenceIn(panel, sequence);
}

function followSequenceIn(panel, sequence) {
  const set = (field, value) => {
    const st = panel.editor.getState();
    const target = st.values ? st.values : st;
    if (field in target) {
      target[field] = value;
      try { panel.editor.setState(st.values ? st : target); } catch { /* keep the panel as it was */ }
      fresh.delete(panel);
    }
  };
  if (panel.half === 'interpolation') {
    const st = panel.editor.getState();
    st.sequence = sequence;
    try { panel.editor.setState(st); } catch { /* keep it */ }
    fresh.delete(panel);
  } else if (panel.editor.getState) {
    set('sequence', sequence);
    set('to_sequence', sequence);
  }
}

function currentPanel() {
  try {
    return readHash(location.hash).panel;
  } catch {
    return location.hash.slice(1).split('?')[0];
  }
}

/** The conventions bar, closed, as one line: what every panel currently assumes. */
function summarise() {
  const parts = [
    options.angle_unit === 'deg' ? t('degrees') : t('radians'),
    options.quat_order === 'xyzw' ? 'x y z w' : 'w x y z',
    ui.product === 'hamilton' ? t('Hamilton') : t("the lecture's qq′"),
    ui.sequence,
    options.exact ? t('exact') : t('decimals only'),
    t('{0} decimals', String(options.precision)),
  ];
  document.getElementById('conventions-summary').textContent = parts.join(' · ');
}

function setOptions(o) {
  store.set('options', cleanOptions(o));
  document.getElementById('opt-unit').value = options.angle_unit;
  document.getElementById('opt-order').value = options.quat_order;
  document.getElementById('opt-precision').value = String(options.precision);
  document.getElementById('opt-exact').checked = options.exact;
}

function notice(text) {
  const box = document.getElementById('notice');
  box.textContent = text;
  box.hidden = !text;
}

/** A permalink in the address bar, if there is one: validated, else the defaults and a notice. */
function applyHash() {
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
    openPractice(panel, parsed.practice).catch((err) => notice(String(err)));
    return;
  }
  if (!parsed.state) return;
  const panel = panelFor(parsed.panel);
  try {
    if (!panel) throw new Error(t('there is no panel “{0}”', String(parsed.panel).slice(0, 40)));
    setOptions(parsed.state.options || {});
    setUi(parsed.state.ui || {});
    panel.setState(parsed.state);
    fresh.delete(panel);
    notice('');
    // Applied: the inputs are now the page's own (saved as they are edited), so the link leaves
    // the address bar; a reload after an edit keeps the edit.
    history.replaceState(null, '', `#${parsed.panel}`);
    remember(panel);
  } catch (err) {
    notice(t('This link could not be read ({0}), so the defaults are shown.', err.message));
  }
}

/** The last state of every panel from localStorage, then the permalink (which wins). */
function restore() {
  const all = loadLocal();
  if (all) {
    setOptions(all.options || {});
    setUi(all.ui || {});
    // Each panel's own inputs, applied when it is built (panelFor).
    saved = all;
  }
  applyHash();
  offerUndo();
}

/** After "Reset", once: the inputs from before it, one click away. */
function offerUndo() {
  let before = null;
  try {
    before = localStorage.getItem(UNDO_KEY);
    localStorage.removeItem(UNDO_KEY);
  } catch {
    return;
  }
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

/**
 * On a touch screen, a row of the keys a phone keyboard hides (π, √, °, ^, …) above it while
 * a number field has the focus; a key types into that field as the keyboard would.
 */
function keysRow() {
  const row = document.getElementById('keys-row');
  if (!matchMedia('(pointer: coarse)').matches) return;
  let field = null;
  document.addEventListener('focusin', (e) => {
    const t = e.target;
    if (t instanceof HTMLInputElement && t.dataset.field && t.type !== 'checkbox' && t.type !== 'radio') {
      field = t;
      row.hidden = false;
    }
  });
  document.addEventListener('focusout', (e) => {
    if (e.target === field && !row.contains(e.relatedTarget)) setTimeout(() => { if (document.activeElement !== field) row.hidden = true; }, 0);
  });
  // pointerdown, not click: the field keeps the focus (and the phone its keyboard).
  row.addEventListener('pointerdown', (e) => {
    const key = e.target.closest('button');
    if (!key || !field) return;
    e.preventDefault();
    const start = field.selectionStart ?? field.value.length;
    const end = field.selectionEnd ?? start;
    field.setRangeText(key.dataset.insert, start, end, 'end');
    field.dispatchEvent(new Event('input', { bubbles: true }));
  });
}

/** The menu, grouped as the lecture groups its topics (each group named for screen readers);
 * each link's full name on hover. Drawn again in a new language. */
function buildNav() {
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

/** The page's own texts in index.html (marked data-i18n; aria-labels marked data-i18n-label),
 * from their English. */
function translateStatic() {
  for (const node of document.querySelectorAll('[data-i18n]')) {
    if (node.dataset.en === undefined) node.dataset.en = node.textContent.replace(/\s+/g, ' ').trim();
    node.textContent = t(node.dataset.en);
  }
  for (const node of document.querySelectorAll('[data-i18n-label]')) {
    if (node.dataset.enLabel === undefined) node.dataset.enLabel = node.getAttribute('aria-label');
    node.setAttribute('aria-label', t(node.dataset.enLabel));
  }
  for (const node of document.querySelectorAll('[data-i18n-empty]')) {
    if (node.dataset.enEmpty === undefined) node.dataset.enEmpty = node.dataset.empty;
    node.dataset.empty = t(node.dataset.enEmpty);
  }
  if (document.documentElement.dataset.enTitle === undefined) document.documentElement.dataset.enTitle = document.title;
  document.title = t(document.documentElement.dataset.enTitle);
}

/** The glossary (English ↔ Korean), filled when it is first opened (Korean's catalogue is
 * fetched then, in English too). */
function glossaryBox() {
  const box = document.getElementById('glossary');
  const fill = async () => {
    await loadCatalogue();
    const head = el('tr');
    head.append(el('th', { scope: 'col' }, 'English'), el('th', { scope: 'col' }, '한국어'));
    const rows = glossary().map(([ko, en]) => {
      const tr = el('tr');
      tr.append(el('td', { lang: 'en' }, en), el('td', { lang: 'ko' }, ko));
      return tr;
    });
    const table = el('table', { 'data-testid': 'glossary-table' });
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    tbody.append(...rows);
    table.append(thead, tbody);
    document.getElementById('glossary-body').replaceChildren(table);
  };
  box.addEventListener('toggle', () => { if (box.open) fill().catch(() => {}); });
  document.getElementById('glossary-open').addEventListener('click', () => {
    box.open = true;
    box.scrollIntoView({ block: 'start' });
  });
}

/** The language switch in the header: every text changes in place, the inputs stay. */
function languageSwitch() {
  const select = document.getElementById('lang');
  select.replaceChildren(...LANGUAGES.map(([id, name]) => el('option', { value: id, lang: id }, name)));
  select.value = language();
  select.addEventListener('change', () => {
    setLanguage(select.value).catch((err) => notice(String(err)));
  });
  onLanguage(() => {
    select.value = language();
    translateStatic();
    fillChoices();
    summarise();
    buildNav();
    rebuildPanels();
  });
}

/** Every panel built so far, built again in the language now in use, with its inputs (and the
 * answer being checked); the one shown is computed again, the others when next shown. */
function rebuildPanels() {
  const kept = [...panels].map(([id, p]) => [id, p.getState(), p.answer ? p.answer.value : '']);
  for (const p of panels.values()) p.section.remove();
  panels.clear();
  for (const [id, state, answer] of kept) {
    const p = panelFor(id);
    try {
      p.setState(state);
    } catch {
      // Cannot happen (the state is the panel's own); the panel keeps its defaults.
    }
    if (p.answer) p.answer.value = answer;
  }
  if (started) show(currentPanel());
}

/** The system math fonts of style.css's stack, in its order (before the page's own). */
const SYSTEM_MATH_FONTS = ['Latin Modern Math', 'STIX Two Math', 'Cambria Math', 'Libertinus Math', 'TeX Gyre Termes Math', 'DejaVu Math TeX Gyre'];

/** Whether one of them is installed, found as fonts are found: a text drawn in the font (with a
 * generic fallback) is as wide as in the fallback alone only where the font is missing. Checked
 * against two fallbacks, so that a font as wide as one of them is still found. */
function systemMathFont() {
  try {
    const ctx = document.createElement('canvas').getContext('2d');
    if (!ctx) return false;
    const width = (family) => {
      ctx.font = `48px ${family}`;
      return ctx.measureText('mmmmmmmmmmlli∑∫√[]()=+−0123').width;
    };
    return ['serif', 'monospace'].some((generic) => {
      const alone = width(generic);
      return SYSTEM_MATH_FONTS.some((f) => width(`"${f}", ${generic}`) !== alone);
    });
  } catch {
    return false;
  }
}

// systemMathFont's answer, kept in localStorage for a week with the browser it was found in: the
// check is on the way to the first result and costs milliseconds (more where no math font is
// installed), so a later visit reads it instead.
// An answer gone stale costs little: a font installed since then is not used until the next
// check (the page's own is fetched instead), and one removed since then is replaced by the page's
// own when the stack reaches it.
const MATH_FONT_KEY = 'xform3d.mathFont';
const MATH_FONT_KEPT_MS = 7 * 24 * 3600 * 1000;

function hasSystemMathFont() {
  try {
    const kept = JSON.parse(localStorage.getItem(MATH_FONT_KEY) || 'null');
    const age = kept ? Date.now() - kept.at : NaN;
    if (kept && kept.ua === navigator.userAgent && typeof kept.found === 'boolean' && age >= 0 && age < MATH_FONT_KEPT_MS) return kept.found;
  } catch {
    // Storage disabled or a damaged entry: checked again.
  }
  const found = systemMathFont();
  try {
    localStorage.setItem(MATH_FONT_KEY, JSON.stringify({ found, at: Date.now(), ua: navigator.userAgent }));
  } catch {
    // Storage disabled: checked at every visit.
  }
  return found;
}

async function start() {
  const status = document.getElementById('status');
  // The core is fetched (preloaded by the HTML) and compiled while the menu and the bar are drawn.
  const ready = loadFirst(SPECS.get(currentPanel()) || PANELS[0]);
  starting = ready;
  ready.then(() => performance.mark('xform3d:core-ready'), () => {});
  // The first result, where the build computed it: it does not wait for the core.
  const answer = fetchedAnswer(SPECS.has(currentPanel()) ? currentPanel() : PANELS[0].id, ready);
  // The page's math font (style.css) only where the system has none of the math fonts the stack
  // names before it (Windows, macOS and TeX installations do): fetched then while the core
  // loads, not at the first formula, so the page makes no request after it is ready. Failing to
  // load it leaves the font stack.
  // The first result waits for it (bounded), so that its formulas are not drawn in the fallback
  // font and then redrawn when it arrives.
  const mathFont = hasSystemMathFont()
    ? Promise.resolve()
    : document.fonts.load('16px "XForm Latin Modern Math"', '[∑]').catch(() => {});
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
  languageSwitch();
  glossaryBox();
  firstAnswer = await answer;
  if (!firstAnswer) {
    try {
      await ready;
    } catch (err) {
      status.textContent = startFailed(err).message;
      return;
    }
  }
  status.remove();
  // The paste reader is in the second module only (crate/src/bindings.rs): a paste before it is
  // here fetches it, and is read again (`again`) once it is, or says why it could not be.
  let pasteFailure = null;
  setPasteReader((text, again) => {
    if (extra) return extra.parsePaste(text, options.angle_unit);
    if (pasteFailure) {
      const err = pasteFailure;
      pasteFailure = null;
      throw extraFailed(err);
    }
    loadExtra().then(again, (err) => {
      pasteFailure = err;
      again();
    });
    throw { field: 'paste', message: t('Reading the paste…'), pending: true };
  });
  buildOptions();
  followConventions();
  const forPaper = () => {
    drawPending();
    for (const p of panels.values()) if (!p.section.hidden) p.writeStatement();
  };
  window.addEventListener('beforeprint', forPaper);
  matchMedia('print').addEventListener('change', (e) => { if (e.matches) forPaper(); });
  keysRow();
  document.getElementById('skip').addEventListener('click', (e) => {
    const first = document.querySelector('section.panel:not([hidden]) form.inputs input[data-field], section.panel:not([hidden]) form.inputs select');
    if (!first) return;
    e.preventDefault();
    first.focus();
  });
  summarise();
  restore();
  window.addEventListener('hashchange', () => { applyHash(); show(currentPanel()); });
  // The math font, where it is being fetched: it comes beside the core and is there by now on
  // most loads; a slow one is not waited for past 2 s (the stack's fallback draws until then).
  await Promise.race([mathFont, new Promise((resolve) => setTimeout(resolve, 2000))]);
  // For the speed spec (tests/e2e/speed.spec.js): when the first result was on the page (the
  // first frame after it was drawn; asked for before it is drawn, so that this runs before the
  // formulas of the steps below it are, render.js). Then, when the page is idle, the second
  // module.
  requestAnimationFrame(() => setTimeout(() => {
    performance.mark('xform3d:first-result');
    (window.requestIdleCallback || ((f) => setTimeout(f, 300)))(() => {
      // Offline after this visit (dist/sw.js, made at build time; not from disk or the dev server).
      if (import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol.startsWith('http')) {
        navigator.serviceWorker.register('./sw.js').catch(() => {});
      }
      loadExtra().catch(() => {});
    });
  }, 0));
  show(currentPanel());
  performance.mark('xform3d:shown');
  started = true;
  // Ready for the tests (and for anyone who waits for it): shown, and the core here.
  ready.then(() => { document.body.dataset.ready = 'true'; }, (err) => notice(startFailed(err).message));
}

start();
