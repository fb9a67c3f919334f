// The core, loaded and called: the first load (the lean build of the first panel's menu group),
// the second module (the whole core, fetched at the student's first key or pointer press,
// main.js, or on first use; a visit the service worker serves starts with it, offline.js), the
// build-time first answer, and what a lean build says for what it leaves out. The lean builds'
// design is told once, in crate/Cargo.toml.
import { firstLoad, computes } from './first-load.js';
import { t } from './i18n.js';
import { wasm } from 'virtual:single-core';

/** What a lean build answers a request it holds no code for with (crate/src/messages/errors.rs,
 * NOT_HERE), and what a panel waiting for the second module says. */
export const NOT_HERE = 'Loading the rest of the calculator…';

// The second module: the whole core (crate/src/bindings.rs, default features): the checker,
// copying and code snippets, practice, pastes, the other menu groups' panels, and what the first
// load's examples do not use.
let extra = null;
let extraLoading = null;

/** The second module, once it is here; null before. */
export function secondModule() {
  return extra;
}

/** The second module, fetched now if it is not on its way. */
export function loadExtra() {
  if (!extraLoading) {
    extraLoading = import('../pkg/xform3d.js').then(async (m) => {
      await instantiate(m);
      extra = m;
      document.body.dataset.extra = 'ready';
      return m;
    });
    // A failed fetch is tried again on the next use.
    extraLoading.catch(() => { extraLoading = null; });
  }
  return extraLoading;
}

// The first load (first-load.js): the lean build of the first panel's menu group
// (web/pkg-lean/<group>), fetched once the first result, the build's answer, is on the screen
// (main.js), or at once where there is none to show. The single file carries the second module
// only: its bytes are all on disk already.
const LEAN = import.meta.env.MODE === 'single' ? {} : import.meta.glob('../pkg-lean/*/xform3d.js');
/** The lean builds started (which → promise of its glue, instantiated). */
const leans = new Map();
/** The lean builds here (which → glue). */
const leanReady = new Map();

/** The lean build `which`, fetched now if it is not on its way. */
export function loadLean(which) {
  if (!leans.has(which)) {
    const load = LEAN[`../pkg-lean/${which}/xform3d.js`];
    const p = (load ? load() : Promise.reject(new Error(`no lean build ${which}`))).then(async (m) => {
      await instantiate(m);
      leanReady.set(which, m);
      return m;
    });
    // A failed fetch is tried again on the next use.
    p.catch(() => leans.delete(which));
    leans.set(which, p);
  }
  return leans.get(which);
}

/** Whether the first load is here. */
let loaded = false;
/** The core's start (startCore), for the edits made before it is there. */
let starting = null;
/** The panel the page opened on (expectCore), whose build an edit starts if nothing has. */
let opening = null;

async function loadFirst(spec) {
  // The single file, and a visit the service worker serves: the second module, which each holds
  // (offline.js).
  if (import.meta.env.MODE === 'single' || (navigator.serviceWorker && navigator.serviceWorker.controller)) {
    await loadExtra();
  } else {
    // A failed fetch of the lean build: the second module, which computes every panel, else the
    // lean build's error.
    await loadLean(firstLoad(spec)).catch((err) => loadExtra().catch(() => { throw err; }));
  }
  loaded = true;
}

/** The panel the page opens on: its core is started by startCore, or by the first edit that
 * needs it (stillStarting). */
export function expectCore(spec) {
  opening = spec;
}

/** Starts the core for the panel `spec` opens with (once); the promise settles when it is here. */
export function startCore(spec) {
  if (!starting) {
    starting = loadFirst(spec);
    starting.then(() => performance.mark('xform3d:core-ready'), () => {});
  }
  return starting;
}

/** The promise of the core's start while it is still starting (started now if it was waiting
 * for the first result to be shown), else null once it is here. */
export function stillStarting() {
  if (loaded) return null;
  return starting || (opening ? startCore(opening) : null);
}

/** Starts the glue `m` of build `which`: its wasm fetched by the glue (the single file: the
 * one it carries). */
async function instantiate(m) {
  if (import.meta.env.MODE === 'single') return m.default({ module_or_path: await wasm() });
  return m.default();
}

// The first result of the panel in the address, where the build computed it (first-answer.js):
// fetched by the HTML beside the core, and shown once, for exactly the request it answers.
let firstAnswer = null;

/** Whether the HTML is fetching a first answer for panel `id` (the build computed one). */
export function answerComing(id) {
  const early = self.xform3dFirst;
  return !!(early && early.answer && early.panel === id);
}

/** The first answer the HTML fetched for panel `id`: { panel, request, answer }, or null (none
 * for that panel, a failed fetch or a damaged file: the first result is then the core's); kept
 * for takeFirstAnswer. */
export async function fetchFirstAnswer(id) {
  firstAnswer = answerComing(id) ? await fetchedAnswer(id) : null;
  return firstAnswer;
}

async function fetchedAnswer(id) {
  try {
    // A few KB: waited for up to a second, then the core is fetched too (a slow server), and
    // whichever is here first draws the first result.
    const late = new Promise((resolve) => { setTimeout(resolve, 1000); }).then(() => stillStarting()).then(() => null, () => null);
    const r = await Promise.race([self.xform3dFirst.answer, late]);
    const file = r && r.ok ? await r.json() : null;
    return file && typeof file.request === 'string' && file.answer && typeof file.answer === 'object' ? { panel: id, ...file } : null;
  } catch {
    return null;
  }
}

/** The first answer, if it answers exactly `request` of panel `id`; taken once. */
export function takeFirstAnswer(id, request) {
  const a = firstAnswer;
  if (!a || a.panel !== id) return null;
  firstAnswer = null;
  return JSON.stringify(request) === a.request ? a.answer : null;
}

export function startFailed(err) {
  return { field: 'request', message: t('The calculator could not start: {0}', String(err)) };
}

export function extraFailed(err) {
  return { field: 'request', message: t('This part of the calculator could not be loaded ({0}); check the connection and try again.', err && err.message ? err.message : String(err)) };
}

/** The module that computes the panel `spec`: the second module once it is here (the same core
 * built for speed, opt-level 3; `node tests/bench/core-call.mjs` times both), until then a lean
 * build here that computes it; null while none can. */
export function coreFor(spec) {
  if (extra) return extra;
  for (const [which, m] of leanReady) if (spec && computes(which, spec)) return m;
  return null;
}

/** One edit's call: the panel's half of the core with `request`. */
export function call(m, half, request) {
  if (half === 'interpolation') return m.interpolate(request);
  return half === 'transform' ? m.compute(request) : m.computeRotation(request);
}

/** Whether the core's error `err` says a lean build does not hold what was asked (its code
 * `not_here`, crate/src/messages/errors.rs). */
export function inSecondModule(err) {
  return !!err && typeof err === 'object' && err.code === 'not_here';
}
