// What the page reads off a derivation besides drawing it: the values the 3D view shows and the
// rotation the "reproduce in code" box asks snippets for, found by the core's stable keys (the
// schema's `keys`), never by a label.
import { STEP_KEYS } from './operations.js';

/** The numbers of the step value with this stable key (the page's answer carries only the
 * step values with a key, crate/src/steps/mod.rs). */
function stepValue(d, key) {
  for (const s of d.steps) for (const n of s.values) if (n.key === key) return n.value.values;
  return undefined;
}

/** What the 3D view shows for a transformation's derivation. */
export function viewData(d) {
  const rows = d.results[0].value.rows;
  const points = d.results.filter((r) => (r.key || '').startsWith(STEP_KEYS.point)).map((r) => r.value.values.slice(0, 3));
  const p0 = stepValue(d, STEP_KEYS.p0);
  const u = stepValue(d, STEP_KEYS.axis);
  const line = p0 && u ? [p0, p0.map((c, i) => c + u[i])] : undefined;
  return { rows, points, line, pivot: stepValue(d, STEP_KEYS.pivot) };
}

/** What the "reproduce in code" box asks the core for: the panel's `kind` of rotation (the
 * schema's `snippets`: its Euler angles with the sequence typed, or its quaternion result), if
 * the derivation has it. */
export function snippetRequest(d, operation, kind) {
  const angles = kind === 'euler' ? stepValue(d, STEP_KEYS.euler_angles) : undefined;
  if (angles) {
    const degrees = angles.map((r) => (r * 180) / Math.PI);
    return { euler: { sequence: operation.sequence, degrees } };
  }
  if (kind === 'quaternion' && d.results[0] && d.results[0].value.kind === 'quaternion') {
    return { quaternion: d.results[0].value.xyzw };
  }
  return null;
}
