// After `vite build`: writes dist/first/<panel>.json, each panel's first result as the core gives
// it (web/src/first-answer.js): the request the page makes as it starts, as text, and the answer
// of the lean build of the core that the page loads first for that panel (web/pkg-lean/<build>,
// the same bytes as dist/assets), as that build wrote it. Computed here in Node
// by the wasm itself, not by a native build: a native build uses the system's sin and cos, which
// may differ from the wasm's in the last bit.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { PANELS } from '../src/operations.js';
import { startingRequest, answerPath } from '../src/first-answer.js';
import { firstLoad } from '../src/first-load.js';

const web = new URL('../', import.meta.url);
const cores = {};
async function core(which) {
  if (!cores[which]) {
    const m = await import(new URL(`pkg-lean/${which}/xform3d.js`, web).href);
    m.initSync({ module: readFileSync(new URL(`pkg-lean/${which}/xform3d_bg.wasm`, web)) });
    cores[which] = m;
  }
  return cores[which];
}

/** The core's answer to `request` as the text it wrote: its boundary hands the page JSON text,
 * which the engine's JSON.parse reads (crate/src/bindings.rs), so that text is kept as it is
 * (a JSON.stringify of the object would write −0 as 0). */
async function answerText(which, spec, request) {
  const m = await core(which);
  const parse = JSON.parse;
  let text = null;
  JSON.parse = (s, ...rest) => { text = s; return parse(s, ...rest); };
  try {
    if (spec.half === 'transform') m.compute(request);
    else if (spec.half === 'interpolation') m.interpolate(request);
    else m.computeRotation(request);
  } finally {
    JSON.parse = parse;
  }
  if (text === null) throw new Error('first-answers: the core wrote no answer');
  return text;
}

mkdirSync(new URL('dist/first/', web), { recursive: true });
let total = 0;
let count = 0;
for (const spec of PANELS) {
  const request = startingRequest(spec);
  if (!request) continue;
  let text;
  try {
    text = await answerText(firstLoad(spec), spec, request);
  } catch (err) {
    // The lecture's starting example must compute: a build that cannot is broken.
    throw new Error(`first-answers: the starting request of ${spec.id} failed: ${err && err.message ? err.message : JSON.stringify(err)}`, { cause: err });
  }
  const file = `{"request":${JSON.stringify(JSON.stringify(request))},"answer":${text}}\n`;
  JSON.parse(file);
  writeFileSync(new URL(`dist/${answerPath(spec.id).slice(2)}`, web), file);
  total += gzipSync(file, { level: 9 }).length;
  count += 1;
}
console.log(`size: first answers: ${count} panels in dist/first/, ${(total / 1024).toFixed(1)} KB gzipped in all`);
