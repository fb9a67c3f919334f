// The benchmark (not a test): the same Rust code natively and as wasm (our batch API under
// Node), three.js and gl-matrix, on 10⁶ SLERP samples and 10⁶ point transforms. Prints the
// median of 9 runs after a warm-up, and the ratios. Run by `make bench`.
//   node tests/bench/bench.mjs '<native JSON line>'
import { readFileSync } from 'node:fs';
import os from 'node:os';
import * as THREE from 'three';
import { glMatrix, quat, vec3, mat4 } from 'gl-matrix';
import { initSync, Sampler, PointBatch } from '../../web/pkg/xform3d.js';

const N = 1_000_000;
const RUNS = 9;
const native = JSON.parse(process.argv[2] || '{}');
const wasm = initSync({ module: readFileSync(new URL('../../web/pkg/xform3d_bg.wasm', import.meta.url)) });

function median(f) {
  f(); // warm-up
  const times = [];
  for (let r = 0; r < RUNS; r++) {
    const t0 = performance.now();
    f();
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  return times[RUNS >> 1];
}

// The same keyframes and matrix as crate/examples/bench.rs.
const axisAngle = (x, y, z, a) => {
  const n = Math.hypot(x, y, z), s = Math.sin(a / 2);
  return [(x / n) * s, (y / n) * s, (z / n) * s, Math.cos(a / 2)];
};
const qa = axisAngle(1, 2, 3, 0.3);
const qb = axisAngle(-1, 0.5, 2, 2.1);
const keys = new Float64Array([...qa, ...qb]);
const step = 1 / (N - 1);
let sink = 0;

// --- SLERP: 10⁶ samples into a Float64Array --------------------------------------------------
const sampler = new Sampler();
const wasmSlerp = median(() => {
  sampler.sample(keys, 'slerp', N, true, false);
  const out = new Float64Array(wasm.memory.buffer, sampler.quatsPtr, 4 * sampler.count);
  sink += out[2 * N];
});

const threeOut = new Float64Array(4 * N);
const ta = new THREE.Quaternion(...qa), tb = new THREE.Quaternion(...qb), tq = new THREE.Quaternion();
const threeSlerp = median(() => {
  for (let k = 0; k < N; k++) {
    tq.slerpQuaternions(ta, tb, k * step);
    const o = 4 * k;
    threeOut[o] = tq.x; threeOut[o + 1] = tq.y; threeOut[o + 2] = tq.z; threeOut[o + 3] = tq.w;
  }
  sink += threeOut[2 * N];
});

glMatrix.setMatrixArrayType(Float64Array);
const ga = quat.fromValues(...qa), gb = quat.fromValues(...qb), gq = quat.create();
const glOut = new Float64Array(4 * N);
const glSlerp = median(() => {
  for (let k = 0; k < N; k++) {
    quat.slerp(gq, ga, gb, k * step);
    glOut.set(gq, 4 * k);
  }
  sink += glOut[2 * N];
});

// --- Points: 10⁶ points transformed in place -------------------------------------------------
// M = T·R·S with S = (2, 1, 0.5), R = qa, T = (1, −2, 3), as in the native benchmark.
const m3 = new THREE.Matrix4().compose(new THREE.Vector3(1, -2, 3), ta, new THREE.Vector3(2, 1, 0.5));
const rowMajor = new Float64Array(16);
for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) rowMajor[4 * i + j] = m3.elements[4 * j + i];
const fill = (a) => { for (let k = 0; k < a.length; k++) a[k] = (k % 1000) * 0.001; };

const batch = new PointBatch();
batch.resize(N);
fill(new Float64Array(wasm.memory.buffer, batch.ptr, 3 * N));
const wasmPoints = median(() => {
  batch.transform(rowMajor);
  sink += new Float64Array(wasm.memory.buffer, batch.ptr, 3 * N)[3 * (N >> 1)];
});

const threePts = new Float64Array(3 * N);
fill(threePts);
const tv = new THREE.Vector3();
const threePoints = median(() => {
  for (let k = 0; k < 3 * N; k += 3) {
    tv.set(threePts[k], threePts[k + 1], threePts[k + 2]).applyMatrix4(m3);
    threePts[k] = tv.x; threePts[k + 1] = tv.y; threePts[k + 2] = tv.z;
  }
  sink += threePts[3 * (N >> 1)];
});

const glm = mat4.clone(m3.elements);
const glPts = new Float64Array(3 * N);
fill(glPts);
const glPoints = median(() => {
  vec3.forEach(glPts, 0, 0, N, vec3.transformMat4, glm);
  sink += glPts[3 * (N >> 1)];
});

const f = (x) => (x === undefined ? '   n/a' : x.toFixed(1).padStart(6));
const r = (a, b) => (a && b ? (a / b).toFixed(2) : 'n/a');
console.log(`machine: ${os.cpus()[0].model}, ${os.cpus().length} cores; node ${process.version}; three ${THREE.REVISION}; gl-matrix 3.4.4`);
console.log(`10⁶ SLERP samples (ms):   native ${f(native.slerp_ms)}  wasm ${f(wasmSlerp)}  three.js ${f(threeSlerp)}  gl-matrix ${f(glSlerp)}`);
console.log(`10⁶ point transforms (ms): native ${f(native.points_ms)}  wasm ${f(wasmPoints)}  three.js ${f(threePoints)}  gl-matrix ${f(glPoints)}`);
console.log(`SLERP: wasm/native ${r(wasmSlerp, native.slerp_ms)} (target ≤ 1.2), three.js/wasm ${r(threeSlerp, wasmSlerp)} (target ≥ 1), gl-matrix/wasm ${r(glSlerp, wasmSlerp)}`);
console.log(`points: gl-matrix/wasm ${r(glPoints, wasmPoints)} (target ≥ 3), three.js/wasm ${r(threePoints, wasmPoints)}, wasm/native ${r(wasmPoints, native.points_ms)}`);
if (!Number.isFinite(sink)) console.log('(a result was not finite)');
