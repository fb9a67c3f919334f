// The benchmark (not a test; `make bench`): the batch API against peers doing the same work.
//
//   SLERP: n samples of one segment at t = k/(n − 1), shortest path, into a Float64Array.
//   points: n points through a projective 4×4 (perspective·T·R·S) with the divide by w, in place;
//           and the same through the affine T·R·S (our checked fast path) beside it.
//
// Peers, each as its users would write it and as a tuned loop:
//   wasm        our batch API, the scalar build (web/pkg) and the SIMD build (web/pkg-simd)
//   three.js    Quaternion.slerpQuaternions / Vector3.applyMatrix4 per sample, as documented
//   gl-matrix   quat.slerp / vec3.forEach with vec3.transformMat4, as documented
//   JS tuned    a plain loop over Float64Arrays with the same per-segment hoisting as ours
//   JS plain    the same algorithm written straightforwardly (Ω from acos, t = k/(n − 1), one
//               cos and one sin per sample); the goal is measured against the faster of the two
//   native      the same Rust code, measured by criterion (crate/benches/batch.rs), if its
//               estimates are there (make bench runs it first)
//
// Before any timing counts, every peer's output at every size is compared with ours (a few ε).
// Runs are interleaved (peer order rotated each round); "cold" is the first call on fresh
// buffers at that size, "warm" the median of the rounds after it. Small sizes repeat the call
// within one timing so that it lasts ≥ ~2 ms. Times are per call, in ms.
import { readFileSync, existsSync } from 'node:fs';
import os from 'node:os';
import * as THREE from 'three';
import { glMatrix, quat, vec3 } from 'gl-matrix';
import { loadBatch } from '../../web/src/batch.js';

const SIZES = (process.env.BENCH_SIZES || '1000,10000,1000000,10000000').split(',').map(Number);
const ROUNDS = Number(process.env.BENCH_ROUNDS || 7);
const EPS = 2 ** -52;

const file = (p) => readFileSync(new URL(p, import.meta.url));
const scalar = await import('../../web/pkg/xform3d.js');
const scalarWasm = scalar.initSync({ module: file('../../web/pkg/xform3d_bg.wasm') });
const simd = await loadBatch({ scalar: file('../../web/pkg/xform3d_bg.wasm'), simd: file('../../web/pkg-simd/xform3d_bg.wasm') });
if (!simd.simd) console.log('(this engine has no WebAssembly SIMD: the SIMD column is the scalar build)');
const builds = [
  { name: 'wasm', glue: scalar, memory: () => scalarWasm.memory },
  { name: 'wasm SIMD', glue: simd.glue, memory: () => simd.memory },
];

// --- inputs: the same keyframes and matrices as crate/benches/batch.rs -------------------------
const axisAngle = (x, y, z, a) => {
  const n = Math.hypot(x, y, z), s = Math.sin(a / 2);
  return [(x / n) * s, (y / n) * s, (z / n) * s, Math.cos(a / 2)];
};
const qa = axisAngle(1, 2, 3, 0.3);
const qb = axisAngle(-1, 0.5, 2, 2.1);
const keys = new Float64Array([...qa, ...qb]);
const affine = new THREE.Matrix4().compose(new THREE.Vector3(1, -2, -8), new THREE.Quaternion(...qa), new THREE.Vector3(2, 1, 0.5));
const f = 1 / Math.tan((30 * Math.PI) / 180), near = 0.1, far = 100;
const persp = new THREE.Matrix4().set(
  f / 1.5, 0, 0, 0,
  0, f, 0, 0,
  0, 0, (far + near) / (near - far), (2 * far * near) / (near - far),
  0, 0, -1, 0,
);
const projective = new THREE.Matrix4().multiplyMatrices(persp, affine);
const rowMajor = (m) => { const r = new Float64Array(16); for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) r[4 * i + j] = m.elements[4 * j + i]; return r; };
const fillPoints = (a) => { for (let k = 0; k < a.length; k++) a[k] = (k % 1000) * 0.001; return a; };

// --- the tuned JavaScript peers: the same hoisting as ours ---------------------------------------
function jsSlerp(a, b, n, out) {
  // Shortest path, then Ω and the unit direction e ⟂ a of the arc, once per segment.
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sg = dot < 0 ? -1 : 1;
  const b0 = sg * b[0], b1 = sg * b[1], b2 = sg * b[2], b3 = sg * b[3];
  const om = 2 * Math.atan2(Math.hypot(b0 - a[0], b1 - a[1], b2 - a[2], b3 - a[3]), Math.hypot(b0 + a[0], b1 + a[1], b2 + a[2], b3 + a[3]));
  dot = sg * dot;
  let e0 = b0 - dot * a[0], e1 = b1 - dot * a[1], e2 = b2 - dot * a[2], e3 = b3 - dot * a[3];
  const l = Math.hypot(e0, e1, e2, e3);
  e0 /= l; e1 /= l; e2 /= l; e3 /= l;
  const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], step = 1 / (n - 1);
  for (let k = 0; k < n; k++) {
    const x = k * step * om, s = Math.sin(x), c = Math.cos(x), o = 4 * k;
    out[o] = a0 * c + e0 * s; out[o + 1] = a1 * c + e1 * s; out[o + 2] = a2 * c + e2 * s; out[o + 3] = a3 * c + e3 * s;
  }
  out[4 * (n - 1)] = b0; out[4 * (n - 1) + 1] = b1; out[4 * (n - 1) + 2] = b2; out[4 * (n - 1) + 3] = b3;
}

// The same algorithm as a user writes it straightforwardly: the arc's Ω from acos and its
// direction e once, then one cos and one sin per sample, no extra normalisation.
function jsPlain(a, b, n, out) {
  let [bx, by, bz, bw] = b;
  const [ax, ay, az, aw] = a;
  let d = ax * bx + ay * by + az * bz + aw * bw;
  if (d < 0) { bx = -bx; by = -by; bz = -bz; bw = -bw; d = -d; }
  const om = Math.acos(Math.min(d, 1));
  let ex = bx - d * ax, ey = by - d * ay, ez = bz - d * az, ew = bw - d * aw;
  const l = Math.sqrt(ex * ex + ey * ey + ez * ez + ew * ew);
  ex /= l; ey /= l; ez /= l; ew /= l;
  for (let k = 0; k < n; k++) {
    const th = (k / (n - 1)) * om;
    const c = Math.cos(th), s = Math.sin(th);
    out[4 * k] = ax * c + ex * s;
    out[4 * k + 1] = ay * c + ey * s;
    out[4 * k + 2] = az * c + ez * s;
    out[4 * k + 3] = aw * c + ew * s;
  }
}

function jsPoints(m, xyz) {
  const e = m.elements; // column-major
  const m00 = e[0], m01 = e[4], m02 = e[8], m03 = e[12], m10 = e[1], m11 = e[5], m12 = e[9], m13 = e[13];
  const m20 = e[2], m21 = e[6], m22 = e[10], m23 = e[14], m30 = e[3], m31 = e[7], m32 = e[11], m33 = e[15];
  for (let k = 0; k < xyz.length; k += 3) {
    const x = xyz[k], y = xyz[k + 1], z = xyz[k + 2];
    const inv = 1 / (m30 * x + m31 * y + m32 * z + m33);
    xyz[k] = (m00 * x + m01 * y + m02 * z + m03) * inv;
    xyz[k + 1] = (m10 * x + m11 * y + m12 * z + m13) * inv;
    xyz[k + 2] = (m20 * x + m21 * y + m22 * z + m23) * inv;
  }
}

// --- the peers, per size ------------------------------------------------------------------------
// A view of wasm memory, made on the first call and again only when the memory has grown (as a
// user keeps it): a new Float64Array (and a pointer getter, itself a call into wasm) per call
// would be timed as ours, while the JS peers return their array for free. The pointer is stable
// once the first call at a size has made room.
function view(memory, ptr, length) {
  let v = null;
  return () => {
    const buffer = memory().buffer;
    if (!v || v.buffer !== buffer) v = new Float64Array(buffer, ptr(), length);
    return v;
  };
}

glMatrix.setMatrixArrayType(Float64Array);

function slerpPeers(n) {
  const step = 1 / (n - 1);
  const peers = builds.map(({ name, glue, memory }) => {
    const s = new glue.Sampler();
    const out = view(memory, () => s.quatsPtr, 4 * n);
    return { name, run: () => { s.sample(keys, 'slerp', n, true, false); return out(); } };
  });
  const threeOut = new Float64Array(4 * n);
  const ta = new THREE.Quaternion(...qa), tb = new THREE.Quaternion(...qb), tq = new THREE.Quaternion();
  peers.push({ name: 'three.js', run: () => {
    for (let k = 0; k < n; k++) {
      tq.slerpQuaternions(ta, tb, k * step);
      const o = 4 * k;
      threeOut[o] = tq.x; threeOut[o + 1] = tq.y; threeOut[o + 2] = tq.z; threeOut[o + 3] = tq.w;
    }
    return threeOut;
  } });
  const glOut = new Float64Array(4 * n);
  const ga = quat.fromValues(...qa), gb = quat.fromValues(...qb), gq = quat.create();
  peers.push({ name: 'gl-matrix', run: () => {
    for (let k = 0; k < n; k++) { quat.slerp(gq, ga, gb, k * step); glOut.set(gq, 4 * k); }
    return glOut;
  } });
  const jsOut = new Float64Array(4 * n);
  peers.push({ name: 'JS tuned', run: () => { jsSlerp(qa, qb, n, jsOut); return jsOut; } });
  const plainOut = new Float64Array(4 * n);
  peers.push({ name: 'JS plain', run: () => { jsPlain(qa, qb, n, plainOut); return plainOut; } });
  return peers;
}

function pointPeers(n, m) {
  const pristine = fillPoints(new Float64Array(3 * n));
  const rows = rowMajor(m);
  const peers = builds.map(({ name, glue, memory }) => {
    const b = new glue.PointBatch();
    b.resize(n);
    const xyz = view(memory, () => b.ptr, 3 * n);
    return {
      name,
      reset: () => xyz().set(pristine),
      run: () => { b.transform(rows); return xyz(); },
    };
  });
  const own = (name, body) => { const a = new Float64Array(3 * n); peers.push({ name, reset: () => a.set(pristine), run: () => { body(a); return a; } }); };
  const tv = new THREE.Vector3();
  own('three.js', (a) => {
    for (let k = 0; k < a.length; k += 3) {
      tv.set(a[k], a[k + 1], a[k + 2]).applyMatrix4(m);
      a[k] = tv.x; a[k + 1] = tv.y; a[k + 2] = tv.z;
    }
  });
  // vec3.transformMat4 on a Float64Array temporary. (vec3.forEach, the documented bulk helper,
  // keeps a temporary made when gl-matrix is imported, before setMatrixArrayType can make it
  // Float64Array: it rounds every point to float32, 3e-8 off, and fails the cross-check.)
  const gm = Float64Array.from(m.elements), gv = new Float64Array(3);
  own('gl-matrix', (a) => {
    for (let k = 0; k < a.length; k += 3) {
      gv[0] = a[k]; gv[1] = a[k + 1]; gv[2] = a[k + 2];
      vec3.transformMat4(gv, gv, gm);
      a[k] = gv[0]; a[k + 1] = gv[1]; a[k + 2] = gv[2];
    }
  });
  own('JS tuned', (a) => jsPoints(m, a));
  return peers;
}

/** Compares every peer's output with the first's: the largest difference relative to max(1, |x|). */
function crossCheck(peers, tol, what) {
  for (const p of peers) p.reset?.();
  const ref = Float64Array.from(peers[0].run());
  for (const p of peers.slice(1)) {
    const out = p.run();
    let worst = 0;
    for (let k = 0; k < ref.length; k++) worst = Math.max(worst, Math.abs(out[k] - ref[k]) / Math.max(1, Math.abs(ref[k])));
    if (!(worst <= tol)) throw new Error(`${what}: ${p.name} differs from ${peers[0].name} by ${worst.toExponential(2)} (allowed ${tol.toExponential(2)}): no timing counts`);
    p.worst = worst;
  }
}

/** Cold (first call on fresh buffers) and warm (median of interleaved rounds) ms per call. */
function time(peers, n) {
  const reps = Math.max(1, Math.round(2e5 / n));
  const once = (p) => {
    let total = 0;
    for (let r = 0; r < reps; r++) {
      p.reset?.();
      const t0 = performance.now();
      p.run();
      total += performance.now() - t0;
    }
    return total / reps;
  };
  const cold = new Map(peers.map((p) => [p.name, once(p)]));
  const warm = new Map(peers.map((p) => [p.name, []]));
  for (let r = 0; r < ROUNDS; r++) {
    const order = peers.map((_, i) => peers[(i + r) % peers.length]);
    for (const p of order) warm.get(p.name).push(once(p));
  }
  const median = (a) => a.sort((x, y) => x - y)[a.length >> 1];
  return peers.map((p) => ({ name: p.name, cold: cold.get(p.name), warm: median(warm.get(p.name)), worst: p.worst }));
}

/** criterion's median estimate for group/n, in ms, if `cargo bench` has run. */
function native(group, n) {
  const p = new URL(`../../target/criterion/${group}/${n}/new/estimates.json`, import.meta.url);
  if (!existsSync(p)) return undefined;
  return JSON.parse(readFileSync(p, 'utf8')).median.point_estimate / 1e6;
}

const ms = (x) => (x === undefined ? 'n/a' : x < 0.1 ? x.toFixed(4) : x < 10 ? x.toFixed(3) : x.toFixed(1));
console.log(`machine: ${os.cpus()[0].model}, ${os.cpus().length} cores; node ${process.version}; three r${THREE.REVISION}; gl-matrix 3.4.4; rounds ${ROUNDS}`);
const summary = [];
for (const [what, group, make, tol] of [
  ['SLERP samples', 'slerp', (n) => slerpPeers(n), 64 * EPS],
  ['points, projective (÷w)', 'points', (n) => pointPeers(n, projective), 64 * EPS],
]) {
  for (const n of SIZES) {
    const peers = make(n);
    crossCheck(peers, tol, `${what} n = ${n}`);
    const rows = time(peers, n);
    const nat = native(group, n);
    console.log(`\n${what}, n = ${n.toLocaleString('en')} (ms per call; cross-checked to ${(tol / EPS).toFixed(0)} ε)`);
    console.log(`  ${'peer'.padEnd(10)} ${'warm'.padStart(9)} ${'cold'.padStart(9)}  ns/sample  vs wasm SIMD  worst diff`);
    const base = rows.find((r) => r.name === 'wasm SIMD').warm;
    for (const r of [...rows, { name: 'native', warm: nat, cold: undefined }]) {
      const per = r.warm === undefined ? 'n/a' : ((r.warm * 1e6) / n).toFixed(2);
      const ratio = r.warm === undefined ? 'n/a' : (r.warm / base).toFixed(2);
      const diff = r.worst === undefined ? '' : `${(r.worst / EPS).toFixed(1)} ε`;
      console.log(`  ${r.name.padEnd(10)} ${ms(r.warm).padStart(9)} ${ms(r.cold).padStart(9)}  ${per.padStart(9)}  ${ratio.padStart(11)}  ${diff.padStart(10)}`);
    }
    const get = (name) => rows.find((r) => r.name === name)?.warm ?? Infinity;
    // Against the faster of the plain JavaScript loops.
    const js = Math.min(get('JS tuned'), get('JS plain'));
    summary.push({ what, n, js: js / base, native: nat === undefined ? undefined : base / nat, scalar: get('wasm') / base });
  }
}
console.log('\ngoals (warm medians): SLERP wasm SIMD ≥ 1.5× faster than the faster plain JS loop (tuned or plain) and ≤ 1.1× native; projective points wasm ≥ 2× faster than JS tuned');
for (const s of summary) {
  console.log(`  ${s.what.padEnd(24)} n = ${String(s.n).padStart(8)}: fastest plain JS / wasm SIMD ${s.js.toFixed(2)}×, wasm SIMD / native ${s.native === undefined ? 'n/a' : s.native.toFixed(2) + '×'}, scalar wasm / SIMD ${s.scalar.toFixed(2)}×`);
}
