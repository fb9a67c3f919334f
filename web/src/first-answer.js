// The first result without waiting for the core. At build time (web/scripts/first-answers.mjs)
// the lean build of the core that the page loads first computes each panel's starting request;
// dist/first/<panel>.json holds that request as text and the core's answer as the core wrote it.
// The HTML fetches the file of the panel in the address beside the core (vite.config.js), and the
// page shows that answer once, for exactly that request (controller.js, update): saved inputs, a
// permalink or other conventions make another request, which waits for the core as before.
import { PANELS, CONVENTIONS, STARTING_POINTS, EXAMPLES, CHAIN, KEYFRAMES, INTERPOLATION, conventionDefaults, formOf, operationOf, startingValues, asTheBarWrites } from './operations.js';

/** An operation of a form as its editor starts it: the form's defaults, then `values` (editor.js,
 * OperationEditor). */
const started = (form, values) => operationOf(form, { ...startingValues(form), ...values });

/** A composite's or a chain item's editor state (`{ op, values }`) as its editor's request
 * (editor.js, ChoosableEditor and ChainEditor). */
function item(state) {
  if (state.op === CHAIN.tag) return { op: CHAIN.tag, [CHAIN.fields[0].id]: state.values[CHAIN.fields[0].id].map(item) };
  return started(formOf(state.op), state.values);
}

/** The operation panel `spec`'s editor starts with (panel.js, editorFor): the chain's first
 * lecture example, the item a composite opens with (its first example), the interpolation's
 * keyframes and settings, or the form's defaults. */
function startingOperation(spec) {
  if (spec.half === 'interpolation') {
    return {
      keys: INTERPOLATION.keys.map(([kind, angles]) => started(KEYFRAMES[kind], { angles: [...angles] })),
      t: INTERPOLATION.t,
      times: '',
      shortest: INTERPOLATION.shortest,
      sequence: INTERPOLATION.sequence,
      samples: INTERPOLATION.samples,
    };
  }
  const form = formOf(spec.op);
  const [field] = form.fields;
  const [first] = EXAMPLES[spec.id] || [];
  if (field && field.kind === 'items') return { op: form.tag, [field.id]: first ? first[1].editor[field.id].map(item) : [] };
  if (field && field.kind === 'item') return first ? { op: form.tag, [field.id]: item(first[1].editor) } : null;
  return started(form, {});
}

/** The request the page makes for panel `spec` as it starts (its editor's starting operation,
 * the starting points, the bar's defaults), or null where there is none to compute ahead. */
export function startingRequest(spec) {
  const start = startingOperation(spec);
  if (!start) return null;
  const operation = asTheBarWrites(start, conventionDefaults(CONVENTIONS.ui));
  const options = conventionDefaults(CONVENTIONS.options);
  return spec.points ? { operation, options, points: STARTING_POINTS.map((p) => [...p]) } : { operation, options };
}

/** The panels whose first result the build computes. */
export const ANSWERED = PANELS.filter((p) => startingRequest(p)).map((p) => p.id);

/** Where the build puts panel `id`'s first answer, from the page. */
export const answerPath = (id) => `./first/${id}.json`;
