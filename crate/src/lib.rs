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
//!   them column-major. The conversion happens in one place only: [`base::matrix`].
//! * **Angles**: radians inside the core. The page takes degrees by default; a request says which
//!   unit each angle field is in.
//! * **Numbers**: `f64` everywhere; every number shown passes through [`base::format::number`].
//!
//! ## Layers
//!
//! Each module names only modules of its own layer or of those below it, and no modules name
//! each other in a circle (crate/tests/layers.rs reads every path and holds both), lowest first
//! (`folder::*` is every module in that folder):
//!
//! 1. **base**: `base`, `base::json`, `base::format`, `base::exact`, `base::surd`, `base::matrix`, `base::units`, `base::random` (JSON in and out, number digits and exact forms, exact numbers, the matrix layout, angle units, seeded random numbers)
//! 2. **messages**: `messages`, `messages::sentence`, `messages::errors` (what the core says, and the error naming a field)
//! 3. **input**: `text`, `text::expression`, `text::input`, `text::paste` (what a student types)
//! 4. **step model**: `steps`, `steps::math`, `steps::numbers` (the formula tree, the steps, numbers as nodes)
//! 5. **operation kit**: `context`, `practice` (what every operation is built with)
//! 6. **operations**: `transformations`, `transformations::*`, `rotations`, `rotations::*` (the lecture's concepts, one module each; each folder's mod.rs is its half's registry, one line per operation, beside the module it names)
//! 7. **registries**: `operation`, `exercises`, `checker` (the requests and their one call, every exercise and mistake by name)
//! 8. **output and API**: `paper`, `document`, `export`, `schema`, `bindings` (a formula's lines on paper, what is copied out, the page's schema, the wasm boundary)
//!
//! ## Errors, never panics
//!
//! A panic would poison the WebAssembly instance, so every operation returns a
//! `Result<_, FieldError>` whose message names the field and the cause in a student's words.

pub mod base;
pub mod bindings;
pub mod checker;
pub mod context;
pub mod document;
pub mod exercises;
pub mod export;
pub mod messages;
pub mod operation;
pub mod paper;
pub mod practice;
pub mod rotations;
pub mod schema;
pub mod steps;
pub mod text;
pub mod transformations;

pub use messages::errors::FieldError;

// The allocator of the wasm builds: talc instead of the standard library's dlmalloc, which
// makes every build smaller and the core's call faster (allocation is a large part of a call's
// profile). The page's wasm is single-threaded (no atomics), which talc's cell requires.
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
