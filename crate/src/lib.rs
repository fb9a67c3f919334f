//! # xform3d: 3D transformations and quaternions, step by step
//!
//! The core of a web calculator that serves the lecture *3D Transformations*
//! (translation, scale, shear, rotations, Euler angles, pivots, rotation about an arbitrary
//! axis, Rodrigues, quaternions, LERP/SLERP/SQUAD). Every operation returns its result together
//! with its derivation ([`steps::Derivation`]), built by the same code that computes the result.
//!
//! ## Conventions (stated once, here and in the README; every result repeats the ones it uses)
//!
//! * **Handedness**: right-handed; a positive angle turns counter-clockwise when looking from the
//!   tip of the axis toward the origin (the lecture's Rx, Ry, Rz).
//! * **Vectors**: column vectors, `p' = M·p`; homogeneous 4×4 matrices; points have `w = 1`,
//!   directions `w = 0`.
//! * **Composition**: `M = Mₙ ⋯ M₂·M₁` applies `M₁` first (rightmost first).
//! * **Display vs storage**: matrices are shown and serialised row by row, as on paper; glam stores
//!   them column-major. The conversion happens in one place only: [`transformations::matrix`].
//! * **Angles**: radians inside the core. The page takes degrees by default; a request says which
//!   unit each angle field is in.
//! * **Numbers**: `f64` everywhere; every number shown passes through [`text::format::number`].
//!
//! ## Errors, never panics
//!
//! A panic would poison the WebAssembly instance, so every operation returns a
//! `Result<_, FieldError>` whose message names the field and the cause in a student's words.

// The layers, one folder each: text in and out, the step model, the lecture's rotations and its
// transformations; the dispatcher, the answer checker and the wasm boundary stand above them.
pub mod rotations;
pub mod steps;
pub mod text;
pub mod transformations;

pub mod checker;
pub mod context;
pub mod operation;
pub mod practice;
pub mod schema;

pub mod bindings;

pub use text::input::FieldError;

// The allocator of the wasm builds: talc instead of the standard library's dlmalloc, which
// makes every build smaller and the core's call faster (allocation is a large part of a call's
// profile). The page's wasm is single-threaded (no atomics), which talc's cell requires.
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
