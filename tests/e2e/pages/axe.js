// axe-core run on the page as it is, injected through the test harness (not the page), so the
// page's CSP stays strict: each violation as "rule: nodes (first node)".
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

export async function axeViolations(page) {
  return page.evaluate(async (src) => {
    (0, eval)(src);
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => `${v.id}: ${v.nodes.length} (${v.nodes[0].target.join(' ')})`);
  }, AXE);
}
