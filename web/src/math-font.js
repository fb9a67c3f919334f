// Whether the system has a math font of style.css's stack: where it has none (most Linux and
// Android machines), the page's own (web/src/fonts) is fetched beside the core.
import { KEYS, readJson, writeJson } from './storage.js';

/** The system math fonts of style.css's stack, in its order (before the page's own). */
const SYSTEM_MATH_FONTS = ['Latin Modern Math', 'STIX Two Math', 'Cambria Math', 'Libertinus Math', 'TeX Gyre Termes Math', 'DejaVu Math TeX Gyre'];

/** Whether one of them is installed, found as fonts are found: a text drawn in the font (with a
 * generic fallback) is as wide as in the fallback alone only where the font is missing. Checked
 * against two fallbacks, so that a font as wide as one of them is still found. */
function systemMathFont() {
  try {
    const ctx = document.createElement('canvas').getContext('2d');
    if (!ctx) return false;
    const width = (family) => {
      ctx.font = `48px ${family}`;
      return ctx.measureText('mmmmmmmmmmlli∑∫√[]()=+−0123').width;
    };
    return ['serif', 'monospace'].some((generic) => {
      const alone = width(generic);
      return SYSTEM_MATH_FONTS.some((f) => width(`"${f}", ${generic}`) !== alone);
    });
  } catch {
    return false;
  }
}

// systemMathFont's answer, kept for a week with the browser it was found in: the check is on the
// way to the first result and costs milliseconds (more where no math font is installed), so a
// later visit reads it instead. An answer gone stale costs little: a font installed since then is
// not used until the next check (the page's own is fetched instead), and one removed since then
// is replaced by the page's own when the stack reaches it.
const MATH_FONT_KEPT_MS = 7 * 24 * 3600 * 1000;

export function hasSystemMathFont() {
  const kept = readJson(KEYS.mathFont, null);
  const age = kept ? Date.now() - kept.at : NaN;
  if (kept && kept.ua === navigator.userAgent && typeof kept.found === 'boolean' && age >= 0 && age < MATH_FONT_KEPT_MS) return kept.found;
  const found = systemMathFont();
  writeJson(KEYS.mathFont, { found, at: Date.now(), ua: navigator.userAgent });
  return found;
}

/** The page's math font, fetched where the system has none (failing to load it leaves the
 * stack); settles when it is here or could not be. */
export function loadMathFont() {
  return hasSystemMathFont()
    ? Promise.resolve()
    : document.fonts.load('16px "XForm Latin Modern Math"', '[∑]').catch(() => {});
}
