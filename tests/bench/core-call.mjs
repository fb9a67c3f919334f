// The page's one call into the core per edit, in Node (a measurement, not a test):
//   node tests/bench/core-call.mjs [web/pkg-lean/rotations|web/pkg] [calls]
// The 7-matrix lecture request (P1 = (1, 2, 3), P2 = (2, 4, 5), one point, exact forms on) with a
// new angle on every call, so the exact-value cache never answers: what `compute` costs from the
// page's object in to the page's object out. Then the same with every value computed exactly:
// integer points P2 and standard angles (multiples of 15°), a new pair on every call. Printed: the first call after instantiation (cold:
// V8 compiles wasm functions lazily), then the median and p95 of `calls` calls after 200 warm-up
// calls. The page's own figure, in Chromium, is the core call tests/bench/page.spec.js prints (make bench).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const dir = path.resolve(root, process.argv[2] || 'web/pkg-lean/rotations');
const calls = Number(process.argv[3] || 400);
const m = await import(path.join(dir, 'xform3d.js'));
await m.default({ module_or_path: readFileSync(path.join(dir, 'xform3d_bg.wasm')) });
const request = (angle) => ({
  operation: { op: 'arbitrary_axis', p1: ['1', '2', '3'], p2: ['2', '4', '5'], angle: String(angle) },
  options: { angle_unit: 'deg', precision: 6, exact: true, quat_order: 'xyzw' },
  points: [['1', '2', '3']],
});
let t0 = performance.now();
const first = m.compute(request(60));
const cold = performance.now() - t0;
if (!first.results.length) throw new Error('the 7-matrix request gave no result');
for (let i = 0; i < 200; i++) m.compute(request(11 + i));
const times = [];
for (let i = 0; i < calls; i++) {
  t0 = performance.now();
  m.compute(request(11.5 + (i % 300)));
  times.push(performance.now() - t0);
}
const q = (ts, p) => [...ts].sort((a, b) => a - b)[Math.min(ts.length - 1, Math.floor(p * ts.length))].toFixed(3);
console.log(`core call (${path.relative(root, dir)}, 7-matrix, ${calls} calls): first ${cold.toFixed(1)} ms, median ${q(times, 0.5)} ms, p95 ${q(times, 0.95)} ms`);
const exactly = (i) => ({
  ...request(15 * (1 + (i % 23))),
  operation: { op: 'arbitrary_axis', p1: ['1', '2', '3'], p2: [String(2 + (i % 5)), String(4 + (Math.floor(i / 5) % 5)), String(6 + (Math.floor(i / 25) % 4))], angle: String(15 * (1 + (i % 23))) },
});
const exact = [];
for (let i = 0; i < calls; i++) {
  t0 = performance.now();
  const d = m.compute(exactly(i + 7));
  exact.push(performance.now() - t0);
  if (i === 0 && JSON.stringify(d.results).includes('.')) console.log('(not every entry exact:', JSON.stringify(d.results[0]).slice(0, 200), ')');
}
console.log(`core call (${path.relative(root, dir)}, 7-matrix computed exactly, ${calls} calls): median ${q(exact, 0.5)} ms, p95 ${q(exact, 0.95)} ms`);
