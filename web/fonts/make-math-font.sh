#!/usr/bin/env bash
# Makes web/src/fonts/latinmodern-math-subset.woff2, the math font served with the page, so that
# brackets, bars and radicals stretch to their content on machines with no math font (many Linux
# and Android machines; Chromium then draws [ ] one row tall beside a 4×4 matrix).
#
# Source: Latin Modern Math 2.005 (GUST Font License; web/fonts/GUST-FONT-LICENSE.txt) from
# Debian's fonts-lmodern, which has an OpenType MATH table. fonttools' subsetter keeps the MATH
# table and closes the glyph set over its stretch variants and assembly parts, so every size of
# every delimiter the page emits stays. Kept: Basic Latin and Latin-1 signs, Greek, the
# Mathematical Alphanumeric italic and bold letters that MathML's <mi> maps to, and the
# operators, arrows and delimiters the derivations use.
# Run (once, by hand; the output is committed):  bash web/fonts/make-math-font.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get download fonts-lmodern >/dev/null && dpkg -x fonts-lmodern_*.deb x)
otf="$work/x/usr/share/texmf/fonts/opentype/public/lm-math/latinmodern-math.otf"
python3 -m venv "$work/venv"
"$work/venv/bin/pip" install --quiet fonttools==4.68.0 brotli==1.2.0
unicodes=(
  U+0020-007E U+00AF U+00B0 U+00B1 U+00B7 U+00D7 U+00F7  # Basic Latin, ¯ (\bar) ° ± · × ÷
  U+0393 U+0394 U+0398 U+03A3 U+03A6 U+03A8 U+03A9        # Γ Δ Θ Σ Φ Ψ Ω
  U+03B1-03C9 U+03D1 U+03D5 U+03F5                       # α…ω, ϑ ϕ ϵ
  U+2016 U+2026 U+2032 U+2033 U+2061 U+2062              # ‖ … ′ ″, function application, times
  U+2192 U+21A6 U+21D2 U+21D4                            # → ↦ ⇒ ⇔
  U+2208 U+2211 U+2212 U+2218 U+221A U+221E U+2220       # ∈ ∑ − ∘ √ ∞ ∠
  U+2223 U+2225 U+2248 U+2260 U+2261 U+2264 U+2265       # ∣ ∥ ≈ ≠ ≡ ≤ ≥
  U+22A5 U+22C5 U+22EF U+27E8 U+27E9                     # ⊥ ⋅ ⋯ ⟨ ⟩
  U+1D400-1D433 U+1D434-1D467 U+1D6A4 U+1D6A5            # bold and italic A–z, ı ȷ
  U+1D6E2-1D71B                                          # italic Greek
)
"$work/venv/bin/pyftsubset" "$otf" --unicodes="$(IFS=,; echo "${unicodes[*]}")" \
  --layout-features='' --no-hinting --desubroutinize --flavor=woff2 \
  --output-file="$root/web/src/fonts/latinmodern-math-subset.woff2"
"$work/venv/bin/python" - "$root/web/src/fonts/latinmodern-math-subset.woff2" <<'PY'
import sys
from fontTools.ttLib import TTFont
f = TTFont(sys.argv[1])
assert "MATH" in f, "the MATH table was dropped"
v = f["MATH"].table.MathVariants
print(f"{sys.argv[1]}: {len(f.getGlyphOrder())} glyphs, MATH table with {v.VertGlyphCount} vertical constructions")
PY
