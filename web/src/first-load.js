// Which build of the core a visit that starts on a panel loads first, as the schema states it
// (crate/src/schema.rs, Panel::first_load): the lean build of the panel's own operation
// (web/pkg-lean/<op>: `compute` or `computeRotation` knowing that operation alone), 'transform'
// (web/pkg-lean/transform: every operation of the transformation half, for the chain, the
// inverse and the decomposition), or 'full' (web/pkg, the second module) for a panel only it
// computes. main.js loads it; the built HTML fetches the same one before any script runs
// (vite.config.js), and web/build makes every lean build the schema names.

/** `spec`: a panel of the schema (`first_load`, `half`, `extra`). */
export function firstLoad(spec) {
  return spec.first_load;
}

/** The lean build that computes `spec`, or null for a panel only the second module computes. */
export function leanBuild(spec) {
  return spec.first_load === 'full' ? null : spec.first_load;
}

/** Whether build `which` computes panel `spec`. */
export function computes(which, spec) {
  if (which === 'full') return true;
  if (spec.extra) return false;
  return which === spec.first_load || (which === 'transform' && spec.half === 'transform');
}

/** The lean builds, one per name (web/build makes each). */
export function leanBuilds(panels) {
  return [...new Set(panels.map(leanBuild).filter(Boolean))];
}
