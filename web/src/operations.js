// The page's forms, as the core states them (crate/src/schema.rs, written to schema.json by
// `cargo run -p xform3d --example schema`): operations and their fields, the panels and their
// groups, the lecture's worked examples, the limits. Nothing here re-declares them; this module
// only indexes the schema and reads its conditions.
//
// A field's `kind` decides how it is drawn (editor.js): number | angle | text | textarea | select
// | vec3 | angles3 | quat4 | matrix3 | matrix4. A field is shown, and sent, while its `when`
// holds.
import schema from './schema.json' with { type: 'json' };

const byTag = (forms) => Object.fromEntries(forms.map((f) => [f.tag, f]));

/** The transformation half's forms (each can stand in a chain), by tag. */
export const OPERATIONS = byTag(schema.transforms);
/** The chain, inverse and decompose panels' titles (their fields are other operations). */
export const COMPOSITES = byTag(schema.composites);
/** The quaternion half's forms, by tag. */
export const ROTATION_OPERATIONS = byTag(schema.rotations);
/** The interpolation panel's keyframe forms, by kind. */
export const KEYFRAMES = byTag(schema.keyframes);
/** The interpolation panel's own fields and defaults. */
export const INTERPOLATION = schema.interpolation;
/** Operations that can stand inside a chain, or be inverted or decomposed. */
export const ITEM_OPS = schema.transforms.map((f) => f.tag);
/** The panels of the page, in the menu's order. */
export const PANELS = schema.panels;
/** The menu's groups, as the lecture groups its topics. */
export const GROUPS = schema.groups;
/** What the core's MathML may hold ({ elements, attributes }): the sanitizer keeps only these
 * (mathml.js). */
export const MATHML_VOCABULARY = schema.mathml;
/** The lecture's worked examples per panel: [name, panel state]. */
export const EXAMPLES = Object.fromEntries(schema.examples);
/** The composite whose field is a list of operations (the chain): a choosable item may be one. */
export const CHAIN = schema.composites.find((f) => f.fields[0].kind === 'items');
/** The conventions bar's fields: `options` (what the core reads), `ui` (the product, the Euler
 * sequence) and `copy` (the format results are copied in). */
export const CONVENTIONS = schema.conventions;
/** The core's limits. */
export const LIMITS = schema.limits;
/** The panels with practice exercises, and their number of levels. */
export const PRACTICE = new Set(schema.practice);
export const PRACTICE_LEVELS = schema.practice_levels;
/** The Euler sequences typed as words → the letters each stands for (the core's table). */
export const EULER_ALIASES = new Map(schema.euler_aliases);
/** The stable keys of the values the page reads off a derivation (crate/src/steps/mod.rs). */
export const STEP_KEYS = schema.keys;

/** The form a panel or an item edits. */
export function formOf(tag) {
  return OPERATIONS[tag] || ROTATION_OPERATIONS[tag] || COMPOSITES[tag];
}

/** The panel's title (its form's, or the interpolation's). */
export function panelTitle(p) {
  return p.half === 'interpolation' ? INTERPOLATION.title : formOf(p.op).title;
}

/** Whether a condition of the schema holds for a form's values (and the bar's `ui`). */
export function holds(when, values, ui) {
  if (!when) return true;
  if (when.product && (!ui || ui.product !== when.product)) return false;
  return when.is.includes(values[when.field]);
}

/** The operation of a form as the core reads it: its tag (`op`, or `kind` for a keyframe), then
 * every field shown for these values (editor.js sends it; first-answer.js forms the starting one). */
export function operationOf(form, values) {
  const tag = form.half === 'interpolation' ? 'kind' : 'op';
  return { [tag]: form.tag, ...Object.fromEntries(form.fields.filter((f) => holds(f.when, values)).map((f) => [f.id, values[f.id]])) };
}

/** A form's starting values: each field's default (the schema's). */
export function startingValues(form) {
  return Object.fromEntries(form.fields.map((f) => [f.id, structuredClone(f.value)]));
}

/** The conventions bar's starting values: each field's default (the schema's). */
export function conventionDefaults(fields) {
  return Object.fromEntries(fields.map((f) => [f.id, f.value]));
}

/** The points a panel that transforms points starts with. */
export const STARTING_POINTS = [['1', '2', '3']];

/** The operation as the conventions bar's choices write it (the schema's `rewrites`: with the
 * lecture's qq′ chosen, the algebra panel's product is sent as that product). */
export function asTheBarWrites(operation, ui) {
  for (const r of CONVENTIONS.rewrites) {
    if (ui[r.ui] === r.is && operation.op === r.op && operation[r.field] === r.from) {
      return { ...operation, [r.field]: r.to };
    }
  }
  return operation;
}

/** A field's label for these values: the first of its conditional labels that holds. */
export function labelOf(field, values, ui) {
  for (const [when, label] of field.labels || []) if (holds(when, values, ui)) return label;
  return field.label;
}
