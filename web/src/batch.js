// The batch API's loader: the SIMD build of the core (web/pkg-simd) where the engine supports
// WebAssembly SIMD (Chrome 91+, Firefox 89+, Safari 16.4+, Node 16+), else the scalar build
// (web/pkg). Both compute the same bits (tested); SIMD is faster on the SLERP/SQUAD sampler.
//
//   import { loadBatch } from './batch.js';
//   const { Sampler, PointBatch, memory, simd } = await loadBatch();
//
// In Node, pass the two modules' bytes: loadBatch({ scalar: bytes, simd: bytes }).

/** A minimal module that uses one SIMD instruction: (func (result v128) (v128.const i32x4 0 0 0 0)). */
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 22, 1, 20, 0, 253, 12,
  0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 11,
]);

/** Whether this engine validates WebAssembly SIMD. */
export function hasSimd() {
  try {
    return WebAssembly.validate(SIMD_PROBE);
  } catch {
    return false;
  }
}

/**
 * Loads the build this engine runs best: `{ Sampler, PointBatch, memory, simd }`.
 * `bytes` (optional, for Node): `{ scalar, simd }` module bytes instead of fetching.
 */
export async function loadBatch(bytes) {
  const simd = hasSimd();
  const glue = simd ? await import('../pkg-simd/xform3d.js') : await import('../pkg/xform3d.js');
  const source = bytes ? (simd ? bytes.simd : bytes.scalar) : undefined;
  const wasm = source ? glue.initSync({ module: source }) : await glue.default();
  return { Sampler: glue.Sampler, PointBatch: glue.PointBatch, memory: wasm.memory, simd, glue };
}
