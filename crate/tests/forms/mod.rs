//! What the native test files share: the page's forms as it sends them (a form's defaults, the
//! fields whose condition holds), the lecture examples as requests, and one call into either half.
#![allow(dead_code)]

use serde_json::{json, Map, Value};
use xform3d::operation::{
    compute, compute_interpolation, compute_rotation, InterpolationRequest, Request,
    RotationRequest,
};
use xform3d::schema::{self, Field, Form, Half, Kind, When, SCHEMA};
use xform3d::steps::Derivation;
use xform3d::FieldError;

pub fn holds(w: &Option<When>, values: &Map<String, Value>) -> bool {
    match w {
        None => true,
        Some(w) => values
            .get(w.field)
            .and_then(Value::as_str)
            .is_some_and(|v| w.is.contains(&v)),
    }
}

pub fn default(f: &Field) -> Value {
    serde_json::to_value(f.value).unwrap()
}

/// The form's values: its defaults with `over` on top, as the page's editor keeps them.
pub fn values(form: &Form, over: &Map<String, Value>) -> Map<String, Value> {
    let mut v: Map<String, Value> = form
        .fields
        .iter()
        .map(|f| (f.id.to_owned(), default(f)))
        .collect();
    for (k, x) in over {
        v.insert(k.clone(), x.clone());
    }
    v
}

/// The operation as the page sends it: the tag, then every field whose condition holds.
pub fn operation(form: &Form, v: &Map<String, Value>) -> Value {
    let mut op = Map::new();
    let key = if form.half == Half::Interpolation {
        "kind"
    } else {
        "op"
    };
    op.insert(key.into(), json!(form.tag));
    for f in form.fields {
        if holds(&f.when, v) {
            op.insert(f.id.into(), v[f.id].clone());
        }
    }
    Value::Object(op)
}

pub fn form(tag: &str) -> &'static Form {
    SCHEMA
        .transforms
        .iter()
        .chain(SCHEMA.rotations)
        .find(|f| f.tag == tag)
        .unwrap_or_else(|| panic!("no form {tag}"))
}

pub fn keyframe(kind: &str) -> &'static Form {
    SCHEMA.keyframes.iter().find(|f| f.tag == kind).unwrap()
}

/// Computes an operation of either half: Ok, or the id of the field the core named (or
/// "request" when the request itself could not be read).
pub fn run(half: Half, operation: Value, points: Value) -> Result<(), String> {
    derive(
        half,
        operation,
        points,
        json!({ "angle_unit": "deg", "exact": true }),
    )
    .map(|_| ())
    .map_err(|e| match e {
        Failed::Request(e) => format!("request: {e}"),
        Failed::Field(e) => e.field,
    })
}

/// Why a request gave no derivation: it could not be read, or the core named a field.
#[derive(Debug)]
pub enum Failed {
    Request(xform3d::FieldError),
    Field(FieldError),
}

/// Computes an operation of either half under `options`: its derivation.
pub fn derive(
    half: Half,
    operation: Value,
    points: Value,
    options: Value,
) -> Result<Derivation, Failed> {
    match half {
        Half::Transform => {
            let r: Request =
                read_json(json!({ "operation": operation, "options": options, "points": points }))
                    .map_err(Failed::Request)?;
            compute(&r).map_err(Failed::Field)
        }
        Half::Rotation => {
            let r: RotationRequest =
                read_json(json!({ "operation": operation, "options": options }))
                    .map_err(Failed::Request)?;
            compute_rotation(&r).map_err(Failed::Field)
        }
        Half::Interpolation => {
            let r: InterpolationRequest =
                read_json(json!({ "operation": operation, "options": options }))
                    .map_err(Failed::Request)?;
            compute_interpolation(&r)
                .map(|i| i.derivation)
                .map_err(Failed::Field)
        }
    }
}

pub fn one_point() -> Value {
    json!([["1", "2", "3"]])
}

/// A lecture example's state as the page's editor sends it: a composite's field by its kind (a
/// chain's items, or one operation to invert or decompose), any other form's fields as they are.
pub fn example_operation(panel: &schema::Panel, editor: &Value) -> Value {
    fn item(it: &Value) -> Value {
        let tag = it["op"].as_str().unwrap();
        if let Some(c) = SCHEMA.composites.iter().find(|c| c.tag == tag) {
            return composite(c, &it["values"]);
        }
        let f = form(tag);
        let empty = Map::new();
        operation(f, &values(f, it["values"].as_object().unwrap_or(&empty)))
    }
    fn composite(c: &Form, editor: &Value) -> Value {
        let f = &c.fields[0];
        let body = match f.kind {
            Kind::Items => {
                Value::Array(editor[f.id].as_array().unwrap().iter().map(item).collect())
            }
            Kind::Item => item(editor),
            other => panic!("{}: a composite's field is {other:?}", c.tag),
        };
        json!({ "op": c.tag, f.id: body })
    }
    if let Some(c) = SCHEMA.composites.iter().find(|c| c.tag == panel.op) {
        return composite(c, editor);
    }
    if panel.half == Half::Interpolation {
        let e = editor.as_object().unwrap();
        let keys: Vec<Value> = e["keys"]
            .as_array()
            .unwrap()
            .iter()
            .map(|k| {
                let f = keyframe(k["kind"].as_str().unwrap());
                operation(f, &values(f, k["values"].as_object().unwrap()))
            })
            .collect();
        let times = e.get("times").cloned().unwrap_or_else(|| json!(""));
        return json!({ "keys": keys, "t": e["t"], "times": times, "sequence": e["sequence"], "shortest": e["shortest"], "samples": SCHEMA.interpolation.samples });
    }
    let f = form(panel.op);
    operation(f, &values(f, editor.as_object().unwrap()))
}

/// What the page sends, read by the core's own reader.
pub fn read_json<T: xform3d::base::json::FromJson>(
    v: serde_json::Value,
) -> Result<T, xform3d::FieldError> {
    xform3d::messages::errors::read(&v.to_string())
}
