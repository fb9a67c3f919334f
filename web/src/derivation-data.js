// What the page reads off a derivation besides drawing it: the values the 3D view shows and the
// rotation the "reproduce in code" box asks snippets for, found by the core's stable keys.

/** The numbers of the step value with this stable key (the page's answer carries only the
 * step values with a key, crate/src/steps/mod.rs), never found by its (display-only) label. */
function stepValue(d, key) {
  for (const s of d.steps) for (const n of s.values) if (n.key === key) return n.value.values;
  return undefined;
}

/** What the 3D view shows for a transformation's derivation: values found by the core's stable
 * keys. */
export function viewData(d) {
  const rows = d.results[0].value.rows;
  const points = d.results.filter((r) => (r.key || '').startsWith('point.')).map((r) => r.value.values.slice(0, 3));
  const p0 = stepValue(d, 'p0');
  const u = stepValue(d, 'axis');
  const line = p0 && u ? [p0, p0.map((c, i) => c + u[i])] : undefined;
  return { rows, points, line, pivot: stepValue(d, 'pivot') };
}

/** What the "reproduce in code" box asks the core for, if the result is a rotation. */
export function snippetRequest(d, operation) {
  const angles = operation.op === 'euler' ? stepValue(d, 'angles') : undefined;
  if (angles) {
    const degrees = angles.map((r) => (r * 180) / Math.PI);
    return { euler: { sequence: operation.sequence, degrees } };
  }
  if (operation.op === 'convert' && d.results[0] && d.results[0].value.kind === 'quaternion') {
    return { quaternion: d.results[0].value.xyzw };
  }
  return null;
}
