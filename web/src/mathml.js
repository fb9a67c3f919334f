// Formulas on the page. User text never reaches the DOM as HTML: formulas arrive as MathML Core
// that the core drew from its own formula tree (crate/src/steps/math.rs: every element closed,
// every text escaped). The page only turns that markup into nodes, with the browser's HTML
// sanitizer (which keeps MathML Core elements and the core's attributes, nothing else) or an XML
// parser: no script, no handler, no inline style (the strict CSP holds); the browser lays out
// MathML. Parsed formulas are cached, a formula whose numbers alone changed is patched in place,
// a piece too wide for a phone is set smaller, and steps off screen are drawn after the first
// frame.

import { t } from './i18n.js';
import { MATHML_VOCABULARY } from './operations.js';
import { el } from './dom.js';

const xml = new DOMParser();
const MATHML = 'http://www.w3.org/1998/Math/MathML';

// Where the browser has the HTML Sanitizer API (Element.setHTML; Chromium does): the HTML
// parser, which keeps only the elements and attributes the core's MathML writer may write (its
// list, crate/src/steps/math.rs, through the schema; crate/tests/math.rs checks every formula
// against it), so no script, handler or style can come through, whatever the markup. It takes
// about half the time of the XML parser and the import into the page, most of the first result's
// formulas. It is used for a formula only when it kept every element and attribute of the
// markup; else, and in other browsers, the XML parser.
const sanitizer = (() => {
  try {
    if (typeof Element.prototype.setHTML !== 'function' || typeof Sanitizer !== 'function') return null;
    const { elements, attributes } = MATHML_VOCABULARY;
    return new Sanitizer({ elements: elements.map((name) => ({ name, namespace: MATHML })), attributes });
  } catch {
    return null;
  }
})();

/** `markup` as a <math> element by the HTML parser and the sanitizer; null where that is not
 * available or the result lost an element or an attribute. */
function sanitized(markup) {
  if (!sanitizer) return null;
  const holder = document.createElement('div');
  holder.setHTML(markup, { sanitizer });
  const root = holder.firstElementChild;
  if (!root || holder.childNodes.length !== 1 || root.namespaceURI !== MATHML || root.localName !== 'math') return null;
  // Text is escaped (&lt;), and the core quotes every attribute's value with ' (never inside a
  // value), so each "<" followed by a letter opens an element and each "='" starts an
  // attribute's value; the xmlns declaration is not kept as an attribute.
  const elements = root.getElementsByTagName('*');
  let attributes = root.attributes.length;
  for (const e of elements) attributes += e.attributes.length;
  const count = (re) => (markup.match(re) || []).length;
  return elements.length + 1 === count(/<[a-z]/g) && attributes === count(/='/g) - count(/ xmlns='/g) ? root : null;
}

// The same lists hold for the XML parser, which keeps whatever the markup has: an element or an
// attribute the core does not write makes the formula an inline message (a handler could not run
// under the CSP anyway, and an element from another namespace would not be drawn as MathML).
const ELEMENTS = new Set(MATHML_VOCABULARY.elements);
const ATTRIBUTES = new Set(MATHML_VOCABULARY.attributes);
const XMLNS = 'http://www.w3.org/2000/xmlns/';

/** Whether every element under and including `root` (a <math>) is one of the core's MathML
 * elements, and every attribute one of its attributes (or the root's xmlns declaration). */
function vocabularyOnly(root) {
  if (root.namespaceURI !== MATHML || root.localName !== 'math') return false;
  for (const e of [root, ...root.getElementsByTagName('*')]) {
    if (e.namespaceURI !== MATHML || !ELEMENTS.has(e.localName)) return false;
    for (const a of e.attributes) {
      const ok = a.namespaceURI === XMLNS ? e === root && a.localName === 'xmlns' && a.value === MATHML : a.namespaceURI === null && ATTRIBUTES.has(a.name);
      if (!ok) return false;
    }
  }
  return true;
}

/** `markup` as a <math> element by the XML parser, imported into the page; an inline message
 * where it is not well-formed MathML of the core's vocabulary. */
function parsed(markup) {
  const doc = xml.parseFromString(markup, 'application/xml');
  const root = doc.documentElement;
  return !doc.getElementsByTagName('parsererror').length && vocabularyOnly(root)
    ? document.importNode(root, true)
    : el('span', { class: 'math-error' }, t('This formula could not be drawn.'));
}

// Symbolic formulas and labels repeat from one edit to the next: parse each once and clone it.
const cache = new Map();
const CACHE_SIZE = 600;

export function mathNode(markup) {
  let node = cache.get(markup);
  if (!node) {
    node = sanitized(markup) || parsed(markup);
    if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value);
    cache.set(markup, node);
  }
  return node.cloneNode(true);
}

/** An inline formula from the core's MathML (a result's label). */
export function math(markup) {
  const holder = el('div', { class: 'math' });
  holder.append(mathNode(markup));
  return holder;
}

// A piece wider than its line (one big matrix), or a result's table wider than its box (a 4×4
// matrix of exact forms on a phone or in a small laptop's column), is set smaller, in steps,
// before it would scroll: what was drawn since the last frame is measured once, together, at its
// full size.
const narrow = typeof matchMedia === 'function' ? matchMedia('(max-width: 600px)') : { matches: false };
const SHRINK = [['', 1], ['shrink-1', 0.85], ['shrink-2', 0.72], ['shrink-3', 0.6], ['shrink-4', 0.5]];
// A table's numbers are the answer itself: they are set no smaller than 0.7 of their size
// (style.css), and scroll beyond that.
const TABLE_SHRINK = [['', 1], ['shrink-1', 0.9], ['shrink-2', 0.8], ['shrink-3', 0.7]];
const SHRUNK = SHRINK.slice(1).map(([c]) => c);
let drawn = [];

/** The width `box` may take: its parent's, less what stands beside it there (a result's label
 * and its Copy button, each with the gap after it). */
function room(box) {
  const parent = box.parentElement;
  if (!parent) return 0;
  if (!parent.classList.contains('result-item')) return parent.clientWidth;
  const gap = parseFloat(getComputedStyle(parent).columnGap) || 0;
  const beside = [...parent.children].filter((c) => c !== box).reduce((w, c) => w + c.getBoundingClientRect().width + gap, 0);
  return parent.clientWidth - beside;
}

function fitPieces() {
  const pieces = [...new Set(drawn)].filter((p) => p.isConnected);
  drawn = [];
  for (const p of pieces) p.classList.remove(...SHRUNK);
  // A table between brackets is measured with its brackets.
  const measured = pieces.map((p) => {
    const box = p.closest('.bracketed') || p;
    return { p, box, room: room(box) };
  });
  // A <math> laid out as a block is as wide as its line: what it draws is its scroll width.
  const width = (box) => Math.max(box.getBoundingClientRect().width, box.scrollWidth);
  const over = [];
  for (const m of measured) {
    const w = width(m.box);
    if (!w || !m.room || w <= m.room) continue;
    m.steps = m.p.localName === 'table' ? TABLE_SHRINK : SHRINK;
    const found = m.steps.findIndex(([, f]) => w * f <= m.room);
    m.p.classList.add(m.steps[found < 0 ? m.steps.length - 1 : found][0]);
    over.push(m);
  }
  // What does not scale with the font (a bracket's ends, padding) can leave a piece a few
  // pixels over: one step smaller, measured again.
  for (const { p, box, room: space, steps } of over) {
    let k = steps.findIndex(([c]) => c && p.classList.contains(c));
    while (k > 0 && k < steps.length - 1 && width(box) > space + 0.5) {
      p.classList.remove(steps[k][0]);
      k += 1;
      p.classList.add(steps[k][0]);
    }
  }
}

/** Fits `node` to its box, at the next frame. */
export function fit(node) {
  if (typeof requestAnimationFrame !== 'function') return;
  if (!drawn.length) requestAnimationFrame(fitPieces);
  drawn.push(node);
}

/** A piece of a formula: one <math>, remembering its markup. */
function piece(markup, node = mathNode(markup)) {
  node.markup = markup;
  fit(node);
  return node;
}

/** The text nodes of `a` paired with those of `b` if the two trees have the same elements with
 * the same attributes (a new number in the same formula); null if they differ in shape. */
function sameMathShape(a, b, pairs = []) {
  if (a.nodeType !== b.nodeType) return null;
  if (a.nodeType === Node.TEXT_NODE) {
    pairs.push([a, b.data]);
    return pairs;
  }
  if (a.localName !== b.localName || a.attributes.length !== b.attributes.length) return null;
  for (const attr of a.attributes) if (b.getAttribute(attr.name) !== attr.value) return null;
  const [ca, cb] = [a.childNodes, b.childNodes];
  if (ca.length !== cb.length) return null;
  for (let i = 0; i < ca.length; i++) if (!sameMathShape(ca[i], cb[i], pairs)) return null;
  return pairs;
}

// A piece's markup with each text between two tags replaced by one mark: two markups with the
// same skeleton differ only in their texts (a new number in the same formula).
const TEXT = />([^<]+)</g;
const skeleton = (markup) => markup.replace(TEXT, '>\u0001<');
const ENTITY = /&(?:#x([0-9a-f]+)|#([0-9]+)|(amp|lt|gt|quot|apos));/gi;
const NAMED = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };
const unescapeXml = (s) => (s.includes('&')
  ? s.replace(ENTITY, (_, hex, dec, name) => (name ? NAMED[name.toLowerCase()] : String.fromCodePoint(parseInt(hex || dec, hex ? 16 : 10))))
  : s);

/** The texts of a piece that only its numbers changed, set in its text nodes without parsing the
 * new markup (the XML parser was most of an edit's time in the page): true if it was done. */
function retext(node, markup) {
  if (node.localName !== 'math' || !node.markup || skeleton(node.markup) !== skeleton(markup)) return false;
  const next = Array.from(markup.matchAll(TEXT), (m) => unescapeXml(m[1]));
  const walker = document.createTreeWalker(node, NodeFilter.SHOW_TEXT);
  const nodes = [];
  for (let t = walker.nextNode(); t; t = walker.nextNode()) nodes.push(t);
  if (nodes.length !== next.length) return false;
  nodes.forEach((t, i) => { if (t.data !== next[i]) t.data = next[i]; });
  return true;
}

/** A piece whose markup changed: where only its numbers changed, their text nodes are set in
 * place (the elements stay, so only what changed is restyled and laid out again); else the piece
 * is swapped for a new one. */
function repiece(node, markup) {
  if (retext(node, markup)) {
    piece(markup, node);
    return;
  }
  const next = mathNode(markup);
  const pairs = sameMathShape(node, next);
  if (!pairs) {
    node.replaceWith(piece(markup, next));
    return;
  }
  for (const [text, data] of pairs) if (text.data !== data) text.data = data;
  piece(markup, node);
}

function line(pieces) {
  const div = el('div', { class: 'line' });
  for (const m of pieces) div.append(piece(m));
  return div;
}

/**
 * A display formula as the core cut it (crate/src/steps/math.rs, Node::pieces): lines of
 * pieces, each piece one <math>, so a narrow screen wraps a line between its pieces (after a
 * comma, before =, between factors) instead of running off the edge. Only what changed is
 * swapped: a piece whose markup is new, or the lines when the shape changed.
 */
export function setFormula(holder, formula) {
  const shape = formula.map((l) => l.length).join(',');
  if (holder.shape === shape) {
    formula.forEach((l, i) => {
      const nodes = holder.children[i].children;
      l.forEach((m, j) => {
        if (nodes[j].markup !== m) repiece(nodes[j], m);
      });
    });
  } else {
    holder.replaceChildren(...formula.map(line));
    holder.shape = shape;
  }
}

export function formula(f) {
  const holder = formulaHolder();
  setFormula(holder, f);
  return holder;
}

// Focusable: a piece wider than a phone scrolls sideways, by keyboard too.
export const formulaHolder = () => el('div', { class: 'math display', tabindex: '0' });

// A new derivation's steps below the first few are off screen when it is drawn: their formulas
// are drawn right after the first frame that shows the result, so that frame waits for neither
// their parsing nor their layout. Until then each keeps its place (content-visibility's
// intrinsic size); an edit before then draws it at once (setFormula), and so does printing.
// Drawn at once: on a phone none (every panel's first step starts 1100 px down or more at
// 375×812); on a desk those that may be on screen (the first step starts 540 px down or more at
// 1280 wide, and a step is 145 px tall or more): two at 800 px high, four at 1000.
export const eagerSteps = () => (narrow.matches ? 0 : Math.max(2, Math.ceil((innerHeight - 540) / 145)));
let pending = [];
/** Draws every formula still waiting (before the page is printed, or after the first frame). */
export function drawPending() {
  const waiting = pending;
  pending = [];
  for (const [holder, f] of waiting) if (holder.shape === undefined && holder.isConnected) setFormula(holder, f);
}
export function later(holder, f) {
  if (!pending.length) requestAnimationFrame(() => setTimeout(drawPending, 0));
  pending.push([holder, f]);
}
