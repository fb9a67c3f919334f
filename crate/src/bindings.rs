//! The only `#[wasm_bindgen]` file: thin wrappers that convert between JavaScript values and the
//! core's types, nothing else. Every export returns a `Result`, so bad input reaches the page as a
//! `{ field, message }` object and never as a panic.

use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::input::FieldError;
use crate::operation;

fn request<T: DeserializeOwned>(value: JsValue) -> Result<T, JsValue> {
    serde_wasm_bindgen::from_value(value).map_err(|e| {
        to_js(&FieldError::new(
            "request",
            format!("The page sent a malformed request: {e}"),
        ))
    })
}

fn to_js<T: Serialize>(value: &T) -> JsValue {
    // Serialising the core's own plain structs cannot fail; if it ever did, the page gets the
    // error text instead of a panic.
    serde_wasm_bindgen::to_value(value).unwrap_or_else(|e| JsValue::from_str(&e.to_string()))
}

fn respond<T: Serialize>(result: Result<T, FieldError>) -> Result<JsValue, JsValue> {
    result.map(|v| to_js(&v)).map_err(|e| to_js(&e))
}

/// Computes one request of the transformation half: `{ operation: { op, ...fields }, options?,
/// points? }` (see `operation::Request`; angles in `options.angle_unit`, degrees by default).
/// Returns the whole derivation, or throws `{ field, message }`.
#[wasm_bindgen]
pub fn compute(req: JsValue) -> Result<JsValue, JsValue> {
    respond(operation::compute(&request::<operation::Request>(req)?))
}

/// Computes one request of the quaternion half: `{ operation: { op: "convert" | "algebra", … },
/// options? }` (see `operation::RotationRequest`). Returns the derivation, or throws
/// `{ field, message }`.
#[wasm_bindgen(js_name = computeRotation)]
pub fn compute_rotation(req: JsValue) -> Result<JsValue, JsValue> {
    respond(operation::compute_rotation(&request::<
        operation::RotationRequest,
    >(req)?))
}
