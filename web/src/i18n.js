// The page's two languages, English and Korean. Every text the page shows is a message whose id
// is its English template (as in gettext): the page's own texts through `t('…')`, the schema's
// labels through `t(label)`, and the core's sentences and errors ({ id, args, more }, see
// crate/src/messages/sentence.rs) through `say`. Korean comes from web/src/i18n/ko.json, fetched
// only when Korean is chosen, keyed by each id's messageKey (web/src/i18n/key.js); English is the
// ids themselves. crate/tests/catalogue.rs fails when a message has no Korean entry or an entry
// is used by nothing.
//
// A Korean template marks a course term as [[켤레 사원수|conjugate]]: the first time a panel uses
// it, it reads “켤레 사원수 (conjugate)”, after that “켤레 사원수”. The glossary is those terms.

import { messageKey } from './i18n/key.js';
import { KEYS, read, write } from './storage.js';

export const LANGUAGES = [['en', 'English'], ['ko', '한국어']];
const TERM = /\[\[([^|\]]+)\|([^\]]+)\]\]/g;

let lang = 'en';
let catalogue = null;
/** The terms already glossed in the panel being drawn (null outside a panel: no glosses). */
let seen = null;
const listeners = new Set();

/** The language in use: 'en' or 'ko'. */
export function language() {
  return lang;
}

const known = (l) => LANGUAGES.some(([id]) => id === l);

/** The language to open in: the permalink's, else the one chosen before, else the browser's
 * (`navigator.languages`: Korean where Korean comes first, else English). */
export function initialLanguage(fromLink) {
  if (known(fromLink)) return fromLink;
  const saved = read(KEYS.language);
  if (known(saved)) return saved;
  const prefs = navigator.languages && navigator.languages.length ? navigator.languages : [navigator.language || 'en'];
  for (const p of prefs) {
    const base = String(p).toLowerCase().split('-')[0];
    if (base === 'ko') return 'ko';
    if (base === 'en') return 'en';
  }
  return 'en';
}

/** Switches the language (fetching its catalogue once), sets `<html lang>`, keeps the choice,
 * and tells every listener. */
export async function setLanguage(next, { keep = true } = {}) {
  const target = known(next) ? next : 'en';
  if (target === 'ko') await loadCatalogue();
  const changed = target !== lang;
  lang = target;
  document.documentElement.lang = lang;
  if (keep) write(KEYS.language, lang);
  if (changed) for (const f of listeners) f(lang);
}

/** The Korean catalogue, fetched once (a chunk of its own: English pages never fetch it). */
export async function loadCatalogue() {
  if (!catalogue) catalogue = (await import('./i18n/ko.json')).default;
  return catalogue;
}

/** Calls `f(lang)` after every change of language. */
export function onLanguage(f) {
  listeners.add(f);
}

/** Runs `draw` with `terms` as the set of terms already glossed (a panel's), so that each term
 * is glossed once per panel; returns what `draw` returns. */
export function withTerms(terms, draw) {
  const before = seen;
  seen = terms;
  try {
    return draw();
  } finally {
    seen = before;
  }
}

function terms(text) {
  if (!text.includes('[[')) return text;
  return text.replace(TERM, (m, local, english) => {
    if (seen && !seen.has(english)) {
      seen.add(english);
      // Korean writes the gloss against the word: 켤레 사원수(conjugate).
      return `${local}(${english})`;
    }
    return local;
  });
}

// Korean particles after a slot are written with both forms, 을(를), 이(가), 은(는), 과(와),
// (으)로, and chosen by how the word before them ends when read aloud: a final consonant (받침)
// takes the first form. A number or letter is read as Korean reads it (3 삼, 7 칠, x 엑스, l 엘);
// closing quotes are passed over; a gloss in parentheses right after a word (행렬(3×3)) is
// passed over to the word, a value in parentheses ((0, 1, 0)) read to its last entry; a fraction
// is read denominator first, so its numerator ends it (1/2 이분의 일); a power ends in 승 or
// 제곱, a consonant (the core's messages::sentence does the same).
const JOSA = /(을\(를\)|이\(가\)|은\(는\)|과\(와\)|\(으\)로)/g;
const SKIP = new Set([...'”’"\']}>»】 ']);
const IN_WORD = /[\p{L}\p{N}′]/u;
const POWERS = '⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺ⁿ';
const CONSONANT_DIGITS = { 0: 'ㅇ', 1: 'ㄹ', 3: 'ㅁ', 6: 'ㄱ', 7: 'ㄹ', 8: 'ㄹ' };
const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';

/** How the text before `end` ends when read aloud: null (a vowel), 'ㄹ', or another consonant. */
function finalSound(text, end) {
  // A course term, [[켤레 사원수|conjugate]]: read as its Korean.
  if (text.startsWith(']]', end - 2)) {
    const open = text.lastIndexOf('[[', end - 2);
    if (open >= 0) {
      const inner = text.slice(open + 2, end - 2);
      const local = inner.split('|')[0];
      return finalSound(local, local.length);
    }
  }
  let i = end;
  while (i > 0 && SKIP.has(text[i - 1])) i--;
  if (i <= 0) return null;
  const c = text[i - 1];
  if (c === ')') {
    let depth = 0;
    let open = -1;
    for (let j = i - 1; j >= 0; j--) {
      if (text[j] === ')') depth++;
      else if (text[j] === '(' && --depth === 0) { open = j; break; }
    }
    return open > 0 && IN_WORD.test(text[open - 1]) ? finalSound(text, open) : finalSound(text, i - 1);
  }
  if (POWERS.includes(c)) return 'C';
  let k = i;
  while (k > 0 && (IN_WORD.test(text[k - 1]) || '.√π'.includes(text[k - 1]))) k--;
  if (k < i && k > 0 && text[k - 1] === '/') return finalSound(text, k - 1);
  const code = c.charCodeAt(0);
  if (code >= 0xac00 && code <= 0xd7a3) {
    const jong = (code - 0xac00) % 28;
    return jong === 0 ? null : jong === 8 ? 'ㄹ' : 'C';
  }
  const digit = /[0-9]/.test(c) ? Number(c) : SUBSCRIPTS.indexOf(c);
  if (digit >= 0) return CONSONANT_DIGITS[digit] === 'ㄹ' ? 'ㄹ' : CONSONANT_DIGITS[digit] ? 'C' : null;
  const l = c.toLowerCase();
  if (l === 'l' || l === 'r') return 'ㄹ';
  if (l === 'm' || l === 'n' || c === '′') return 'C';
  return null;
}

export function particles(text) {
  if (!text.includes('(')) return text;
  return text.replace(JOSA, (m, josa, at, all) => {
    const end = finalSound(all, at);
    if (josa === '(으)로') return end && end !== 'ㄹ' ? '으로' : '로';
    return end ? josa[0] : josa[2];
  });
}

function fill(template, args) {
  return args.length
    ? template.replace(/\{(\d+)\}/g, (slot, k) => (k < args.length ? say(args[k]) : slot))
    : template;
}

// Each id's template once found (the catalogue is keyed by messageKey, not by the English).
const templates = new Map();
function template(id) {
  if (lang === 'en' || !catalogue) return id;
  let found = templates.get(id);
  if (found === undefined) {
    found = catalogue[messageKey(id)] || id;
    templates.set(id, found);
  }
  return found;
}

/** A template of the language in use, filled: its particles chosen, its terms glossed. */
function speak(id, args) {
  const filled = fill(template(id), args);
  return terms(lang === 'ko' ? particles(filled) : filled);
}

/** The page's own message `id` (its English template) in the language in use, its {0}, {1}, …
 * filled with `args` (texts, or the core's sentences). */
export function t(id, ...args) {
  return speak(id, args);
}

/**
 * A sentence of the core's ({ id, args?, more? }) as text: its template in the language in use,
 * the slots filled with the arguments (a nested sentence is said the same way), then the
 * sentences that follow it. A plain string is the core's own text (a number, a name).
 */
export function say(sentence) {
  if (typeof sentence === 'string') return sentence;
  if (!sentence || !sentence.id) return '';
  let text = speak(sentence.id, sentence.args || []);
  for (const next of sentence.more || []) {
    const s = say(next);
    if (s) text = text ? `${text} ${s}` : s;
  }
  return text;
}

/** An error or verdict from the core ({ message, say? }) in the language in use. */
export function sayError(err) {
  if (err && typeof err === 'object') {
    if (err.say) return say(err.say);
    if ('message' in err) return String(err.message);
  }
  return String(err);
}

/** The course's terms in the catalogue: [Korean, English] pairs, in English alphabetical order. */
export function glossary() {
  const pairs = new Map();
  for (const v of Object.values(catalogue || {})) {
    for (const m of v.matchAll(TERM)) if (!pairs.has(m[2])) pairs.set(m[2], m[1]);
  }
  return [...pairs].map(([en, ko]) => [ko, en]).sort((a, b) => a[1].localeCompare(b[1], 'en', { sensitivity: 'base' }));
}
