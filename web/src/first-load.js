// Which build of the core a visit that starts on a panel loads first, as the schema states it:
// the lean build of the panel's menu group (web/pkg-lean/<group>; the design: crate/Cargo.toml's
// features), which computes the group's panels as they open. core.js loads it, once the first
// result (the build's answer, first-answer.js) is on the screen.

/** `spec`: a panel of the schema. */
export function firstLoad(spec) {
  return spec.group;
}

/** Whether build `which` computes panel `spec` (a lean build: as it opens; what it leaves out
 * it answers with "Loading the rest of the calculator…"). */
export function computes(which, spec) {
  return which === 'full' || which === spec.group;
}

/** The lean builds, one per name (web/build makes each). */
export function leanBuilds(panels) {
  return [...new Set(panels.map(firstLoad))];
}
