// The first result without waiting for the core. At build time (web/scripts/first-answers.mjs)
// the lean build of the core that the page loads first computes each panel's starting request;
// dist/first/<panel>.json holds that request as text and the core's answer as the core wrote it.
// The HTML fetches the file of the panel in the address beside the core (vite.config.js), and the
// page shows that answer once, for exactly that request (controller.js, update): saved inputs, a
// permalink or other conventions make another request, which waits for the core as before.
import { PANELS, CONVENTIONS, STARTING_POINTS, conventionDefaults, formOf, operationOf, startingValues, asTheBarWrites } from './operations.js';
import { firstLoad } from './first-load.js';

/** The request the page makes for panel `spec` as it starts (its form's defaults, the starting
 * points, the bar's defaults), or null where the first result is the core's: a panel whose editor
 * is more than one form (the chain, the inverse, the decomposition open with an example), or one
 * that only the second module computes. */
export function startingRequest(spec) {
  if (firstLoad(spec) === 'full') return null;
  const form = formOf(spec.op);
  if (!form || form.fields.some((f) => f.kind === 'items' || f.kind === 'item')) return null;
  const operation = asTheBarWrites(operationOf(form, startingValues(form)), conventionDefaults(CONVENTIONS.ui));
  const options = conventionDefaults(CONVENTIONS.options);
  return spec.points ? { operation, options, points: STARTING_POINTS.map((p) => [...p]) } : { operation, options };
}

/** The panels whose first result the build computes. */
export const ANSWERED = PANELS.filter((p) => startingRequest(p)).map((p) => p.id);

/** Where the build puts panel `id`'s first answer, from the page. */
export const answerPath = (id) => `./first/${id}.json`;
