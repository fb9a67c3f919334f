// Which build of the core a visit that starts on a panel loads first, as the schema states it
// (Panel::first_load): the lean build named after the panel's operation (web/pkg-lean/<op>; the
// design: crate/Cargo.toml's features), or 'full' (web/pkg, the second module) for a panel only
// it computes. core.js loads it; the built HTML fetches the same one before any script runs
// (vite.config.js).

/** `spec`: a panel of the schema (`first_load`, `extra`). */
export function firstLoad(spec) {
  return spec.first_load;
}

/** The lean build that computes `spec`, or null for a panel only the second module computes. */
export function leanBuild(spec) {
  return spec.first_load === 'full' ? null : spec.first_load;
}

/** Whether build `which` computes panel `spec` (a lean build: as it opens; what it leaves out
 * it answers with "Loading the rest of the calculator…"). */
export function computes(which, spec) {
  if (which === 'full') return true;
  return !spec.extra && which === spec.first_load;
}

/** The lean builds, one per name (web/build makes each). */
export function leanBuilds(panels) {
  return [...new Set(panels.map(leanBuild).filter(Boolean))];
}
