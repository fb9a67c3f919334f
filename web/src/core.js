// The core, loaded and called: the first load (a lean build of the first panel's operation, or
// the second module itself), the second module (the whole core, fetched when idle after the first
// result or on first use), the build-time first answer, the warm-up, and what a lean build says
// for what it leaves out. The lean builds' design is told once, in crate/Cargo.toml.
import { firstLoad, leanBuild, computes } from './first-load.js';
import { t } from './i18n.js';

/** What a lean build answers a request it holds no code for with (crate/src/messages/errors.rs,
 * NOT_HERE), and what a panel waiting for the second module says. */
export const NOT_HERE = 'Loading the rest of the calculator…';

// The second module: the whole core (crate/src/bindings.rs, default features): interpolation, the
// mean and align panels, the checker, copying and code snippets, and the half of the core the
// first load did not bring.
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
/** The last request of the panel shown, { half, request }, for the warm-up (set by the
 * controller). */
let lastShown = () => null;

export function warmUpWith(source) {
  lastShown = source;
}

/** The second module's first calls are its slowest (V8 compiles each of its functions on first
 * use and optimises them only once they have run for a while; the exact-value tables are built
 * on the first): made when it arrives, in idle time and a few at a time, with the last request of
 * the panel shown, its numbers nudged a little more each time (the answers dropped), so that the
 * student's next keystrokes, which it computes, meet optimised code. An edit ends it: the edits
 * warm it too. */
function warmUp(m) {
  const idle = window.requestIdleCallback || ((f) => setTimeout(() => {
    const end = performance.now() + 8;
    f({ timeRemaining: () => end - performance.now() });
  }, 50));
  let made = 0;
  const slice = (deadline) => {
    const last = lastShown();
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
// (web/pkg-lean/<op>), or the second module itself for a panel only it computes. The HTML fetches
// the same one (vite.config.js), or the second module where the service worker serves the page
// (its cache holds that one, not the lean builds). The single file carries the second module
// only: its bytes are all on disk already.
const LEAN = import.meta.glob('../pkg-lean/*/xform3d.js');
/** The lean builds started (which → promise of its glue, instantiated). */
const leans = new Map();
/** The lean builds here (which → glue). */
const leanReady = new Map();

/** The lean build `which`, fetched now if it is not on its way. */
export function loadLean(which) {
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
/** The core's start (loadFirst), for the edits made before it is there. */
let starting = null;

async function loadFirst(spec) {
  const early = self.xform3dFirst;
  let which = import.meta.env.MODE === 'single' || (early && early.build === 'full') ? 'full' : firstLoad(spec);
  if (which === 'full') {
    try {
      first = { build: 'full', core: await loadExtra() };
      return;
    } catch (err) {
      // The page starts anyway, with the panel's lean build where it has one: other panels then
      // load their own when the second module still fails (the controller's update).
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

/** Starts the core for the panel `spec` opens with; the promise settles when it is here. */
export function startCore(spec) {
  starting = loadFirst(spec);
  return starting;
}

/** The promise of the core's start while it is still starting (nothing has computed yet), else
 * null. */
export function stillStarting() {
  return !first && starting ? starting : null;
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

/** The first answer the HTML fetched for panel `id`: { panel, request, answer }, or null (none
 * for that panel, a failed fetch or a damaged file: the first result is then the core's); kept
 * for takeFirstAnswer. */
export async function fetchFirstAnswer(id, ready) {
  firstAnswer = await fetchedAnswer(id, ready);
  return firstAnswer;
}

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

/** One edit's call: the panel's half of the core with `request` (the second module's first
 * edit ends its warm-up). */
export function call(m, half, request) {
  if (half === 'interpolation') return m.interpolate(request);
  if (m === extra) edited = true;
  return half === 'transform' ? m.compute(request) : m.computeRotation(request);
}

/** Whether the core's error `err` says a lean build does not hold what was asked (its code
 * `not_here`, crate/src/messages/errors.rs). */
export function inSecondModule(err) {
  return !!err && typeof err === 'object' && err.code === 'not_here';
}
