//! The core's JSON reader (base::json), against an independent writer and parser (serde_json with
//! float_roundtrip): strings survive every escape, numbers come back bit for bit, malformed text
//! is refused (never a panic), and a request of the wrong shape says where and why.
mod support;

use serde_json::{json, Value};
use xform3d::base::json::Json;

fn read(text: &str) -> Json {
    Json::parse(text).unwrap_or_else(|e| panic!("not read ({e}): {text}"))
}

test_everywhere! {
    fn strings_survive_every_escape() {
        let mut tricky: Vec<String> = vec![
            String::new(),
            "plain".into(),
            "\"quoted\" and \\backslash\\ and /slash/".into(),
            "<math><mi>θ</mi></math> &amp; \u{2028}\u{2029}".into(),
            "tab\tnew line\ncarriage\r".into(),
            "√3/2 · 한국어 · 𝑥 (astral) · \u{7f}".into(),
        ];
        // Every control character, alone and between letters.
        tricky.extend((0u32..0x20).map(|c| format!("a{}b", char::from_u32(c).unwrap())));
        for s in &tricky {
            // serde_json's escapes, and JavaScript's (JSON.stringify writes \u2028 as it is).
            let text = serde_json::to_string(s).unwrap();
            assert_eq!(read(&text), Json::Text(s.clone()), "{s:?} written as {text}");
        }
        // \u escapes of every kind, a surrogate pair among them.
        assert_eq!(read(r#""\u00e9\u03B8\ud834\uDD1E\u0000""#), Json::Text("éθ𝄞\u{0}".into()));
    }
}

test_everywhere! {
    fn the_core_s_own_strings_read_back_in_both_readers() {
        // write_string (every answer's texts) against the core's reader and serde_json; what it
        // writes is ASCII (the engine then makes its string without decoding UTF-8).
        let mut tricky: Vec<String> = vec![
            "\"q\" \\ 한국어 √3/2 \u{2028}".into(),
            "<math><mo>−</mo><mi>θ</mi><mo>′</mo></math> · 𝑥 𝄞 (astral) · é \u{7f} \u{80} \u{ffff}".into(),
            // Characters outside ASCII at every offset of the eight bytes read at once.
            (0..24).map(|k| format!("{}θ{}", "a".repeat(k), "b".repeat(k))).collect(),
        ];
        tricky.extend((0u32..0x20).map(|c| format!("a{}b", char::from_u32(c).unwrap())));
        for s in &tricky {
            let mut text = String::new();
            xform3d::base::json::write_string(&mut text, s);
            assert!(text.is_ascii(), "{s:?} written as {text}");
            assert_eq!(read(&text), Json::Text(s.clone()), "{s:?} written as {text}");
            assert_eq!(serde_json::from_str::<String>(&text).unwrap(), *s, "{text}");
        }
        let mut text = String::new();
        xform3d::base::json::write_string(&mut text, "θ𝑥");
        assert_eq!(text, r#""\u03b8\ud835\udc65""#);
    }
}

test_everywhere! {
    fn numbers_come_back_bit_for_bit() {
        let xs = [
            0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, std::f64::consts::PI, 3.6e17, 1e-7, 1e-300,
            5e-324, f64::MIN_POSITIVE, f64::MAX, -f64::MAX, 123456789.125, 2f64.powi(53) + 2.0,
        ];
        // A spread of bit patterns besides (these cover every exponent).
        for x in xs.into_iter().chain(spread(0x9e37_79b9_7f4a_7c15)).filter(|x| x.is_finite()) {
            let text = serde_json::to_string(&x).unwrap();
            let Json::Number(back) = read(&text) else { panic!("{text} is not a number") };
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e} written as {text}, read as {back:e}");
        }
        // JavaScript's own forms: 1e+21, 1E-7, an integer past 2⁵³.
        assert_eq!(read("1e+21"), Json::Number(1e21));
        assert_eq!(read("1E-7"), Json::Number(1e-7));
        assert_eq!(read("9007199254740993"), Json::Number(9007199254740992.0));
    }
}

/// 20,000 f64 bit patterns from a xorshift generator seeded with `seed` (every exponent, NaNs and
/// infinities among them).
fn spread(mut bits: u64) -> impl Iterator<Item = f64> {
    (0..20_000).map(move |_| {
        bits ^= bits << 13;
        bits ^= bits >> 7;
        bits ^= bits << 17;
        f64::from_bits(bits)
    })
}

/// The core's reading of `text` in serde_json's terms (to compare the two parsers).
fn as_serde(v: &xform3d::base::json::Json) -> Value {
    match v {
        Json::Null => Value::Null,
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(x) => json!(x),
        Json::Text(s) => Value::String(s.clone()),
        Json::List(items) => Value::Array(items.iter().map(as_serde).collect()),
        Json::Object(fields, _) => Value::Object(
            fields
                .iter()
                .map(|(k, v)| (k.clone(), as_serde(v)))
                .collect(),
        ),
    }
}

/// serde_json's reading with every number as an f64 (the core reads numbers as JavaScript does).
fn floats(v: Value) -> Value {
    match v {
        Value::Number(n) => json!(n.as_f64().unwrap()),
        Value::Array(a) => Value::Array(a.into_iter().map(floats).collect()),
        Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, floats(v))).collect()),
        v => v,
    }
}

test_everywhere! {
    fn the_reader_agrees_with_serde_json() {
        let texts = [
            r#"{"operation":{"op":"arbitrary_axis","p1":["1","2","3"],"p2":["2","4","5"],"angle":"60"},"options":{"angle_unit":"deg","precision":4,"exact":true,"quat_order":"xyzw"},"points":[["1","2","3"]]}"#,
            r#" { "a" : [ 1 , -0.5 , 2.5e-3 , 1E+2 , 0 , -0 ] , "b" : { } , "c" : [ ] , "d" : null , "e" : true , "f" : false } "#,
            r#"["\"\\\/\b\f\n\r\t", "\u00e9\u03b8\uD834\uDD1E", "√3/2 한국어", ""]"#,
            r#"[0.1, 5e-324, 1.7976931348623157e308, 123456789012345678901234567890]"#,
        ];
        for text in texts {
            let ours = Json::parse(text).unwrap_or_else(|e| panic!("{e}: {text}"));
            let theirs: Value = serde_json::from_str(text).unwrap();
            assert_eq!(as_serde(&ours), floats(theirs), "{text}");
        }
    }
}

test_everywhere! {
    fn malformed_text_is_refused_never_a_panic() {
        let deep = "[".repeat(100_000);
        let bad = [
            "", " ", "{", "}", "[1,]", "[1 2]", "{\"a\" 1}", "{\"a\":1,}", "{a:1}", "\"open",
            "\"bad \\x escape\"", "\"\\u12\"", "\"\\uD800\"", "\"\\uDC00\"", "\"tab\tinside\"", "1e999",
            "-", "tru", "nul", "[1]x", "01x", &deep,
        ];
        for text in bad {
            let shown: String = text.chars().take(40).collect();
            assert!(Json::parse(text).is_err(), "{shown:?} was read");
        }
        // Every prefix of a request is refused or read, never a panic; the whole is read.
        let request = r#"{"operation":{"op":"rotate","axis":"z","angle":"30"},"options":{"exact":true},"points":[["1","0","0"]]}"#;
        for end in 0..request.len() {
            let _ = xform3d::messages::errors::read::<xform3d::operation::Request>(&request[..end]);
        }
        assert!(xform3d::messages::errors::read::<xform3d::operation::Request>(request).is_ok());
        // A request of the wrong shape names the field and the cause, in serde's words.
        let e = xform3d::messages::errors::read::<xform3d::operation::Request>(r#"{"operation":{"op":"rotate","axis":"w","angle":"30"}}"#).unwrap_err();
        assert_eq!(e.field, "request");
        assert!(e.to_string().contains("axis: unknown variant `w`, expected one of `x`, `y`, `z`"), "{e}");
        let e = xform3d::messages::errors::read::<xform3d::operation::Request>(r#"{"operation":{"op":"rotate","axis":"z","angle":30}}"#).unwrap_err();
        assert!(e.to_string().contains("angle: invalid type: the number 30, expected a string"), "{e}");
    }
}

// The writer (ToJson): what the page gets back, parsed by the engine's JSON.parse. Checked with
// serde_json as the independent parser.

test_everywhere! {
    fn the_writer_s_numbers_read_back_bit_for_bit_and_non_finite_ones_are_null() {
        use xform3d::base::json::ToJson;
        let xs = [
            0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, std::f64::consts::PI, 3.6e17, 1e-7, 1e-300,
            5e-324, f64::MIN_POSITIVE, f64::MAX, -f64::MAX, 123456789.125, 1e21, 2f64.powi(53) + 2.0,
        ];
        for x in xs.into_iter().chain(spread(0x2545_f491_4f6c_dd1d)).filter(|x| x.is_finite()) {
            let text = x.to_json();
            let back: f64 = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{x:e} written as {text}: {e}"));
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e} written as {text}, read as {back:e}");
            let Json::Number(again) = read(&text) else { panic!("{text} is not a number") };
            assert_eq!(again.to_bits(), x.to_bits(), "{text} in the core's reader");
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(x.to_json(), "null");
        }
        // Lists, arrays, nesting, integers, booleans, options.
        let v: Value = serde_json::from_str(&(vec![vec![1.5, -0.0], vec![]], [7u32, 8], 3usize, true, None::<f64>, Some(2u8)).to_json_tuple()).unwrap();
        assert_eq!(v.to_string(), "[[[1.5,-0.0],[]],[7,8],3,true,null,2]");
        // Whole numbers are written as integers (the same f64 to JSON.parse), −0 with its sign.
        assert_eq!((3.0f64.to_json(), (-2.0f64).to_json(), (-0.0f64).to_json(), 1e15f64.to_json()), ("3".into(), "-2".into(), "-0.0".into(), "1000000000000000.0".into()));
    }
}

/// The same JSON, numbers compared as f64 (serde_json tells `1` from `1.0`; JSON.parse does not).
fn same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            x.as_f64().map(f64::to_bits) == y.as_f64().map(f64::to_bits)
        }
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same(p, q))
        }
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, p)| y.get(k).is_some_and(|q| same(p, q)))
        }
        _ => a == b,
    }
}

/// A tuple written as a JSON list, for the test above (the core writes no tuples).
trait TupleJson {
    fn to_json_tuple(&self) -> String;
}

impl TupleJson
    for (
        Vec<Vec<f64>>,
        [u32; 2],
        usize,
        bool,
        Option<f64>,
        Option<u8>,
    )
{
    fn to_json_tuple(&self) -> String {
        use xform3d::base::json::ToJson;
        format!(
            "[{},{},{},{},{},{}]",
            self.0.to_json(),
            self.1.to_json(),
            self.2.to_json(),
            self.3.to_json(),
            self.4.to_json(),
            self.5.to_json()
        )
    }
}

test_everywhere! {
    fn the_writer_s_objects_and_strings_read_back() {
        use xform3d::base::json::ToJson;
        let mut tricky: Vec<String> = vec![
            String::new(),
            "\"q\" \\ 한국어 √3/2 𝑥 \u{2028}\u{7f}".into(),
            "<math><mo fence=\"true\">[</mo></math>".into(),
        ];
        tricky.extend((0u32..0x20).map(|c| format!("a{}b", char::from_u32(c).unwrap())));
        let mut out = String::new();
        let mut o = xform3d::base::json::object(&mut out);
        for (i, s) in tricky.iter().enumerate() {
            o.field(&format!("k{i}\"\n"), s);
        }
        o.some("absent", &Vec::<f64>::new()).some("none", &None::<String>).some("empty", &String::new());
        o.some("present", &vec![1.0]).field("null", &None::<String>);
        o.end();
        let v: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"));
        for (i, s) in tricky.iter().enumerate() {
            assert_eq!(v[format!("k{i}\"\n")], json!(s), "{s:?}");
        }
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        assert!(!keys.contains(&"absent") && !keys.contains(&"none") && !keys.contains(&"empty"), "{keys:?}");
        assert_eq!(v["present"][0].as_f64(), Some(1.0));
        assert_eq!(v["null"], Value::Null);
        // Also what the core's own reader makes of it.
        assert!(same(&as_serde(&read(&out)), &v), "{out}");
        // serde_json's own text of the same string reads as the same value; the core's is ASCII.
        let text = tricky[1].to_json();
        assert!(text.is_ascii(), "{text}");
        assert_eq!(serde_json::from_str::<Value>(&text).unwrap(), serde_json::from_str::<Value>(&serde_json::to_string(&tricky[1]).unwrap()).unwrap());
    }
}

#[test]
fn every_panel_s_answer_reads_back_in_the_page_s_shape() {
    // Each lecture example of every panel, as `compute`, `computeRotation` and `interpolate`
    // answer it (drawn), with exact forms and without: JSON that serde_json reads, in the shape
    // web/src reads (render.js, panel.js, main.js). Equality with serde's derived output (as
    // JSON values, the sign of zero included) was checked when the writer replaced it: 95
    // answers, two errors and a paste.
    use xform3d::base::json::ToJson;
    let mut answers = 0;
    for p in support::homework() {
        for exact in [false, true] {
            let mut r = p.request.clone();
            r["options"] =
                json!({ "exact": exact, "quat_order": if exact { "wxyz" } else { "xyzw" } });
            let (text, curves) = match p.half.as_str() {
                "transform" => (support::compute(r).unwrap().draw().to_json(), None),
                "rotation" => (support::compute_rotation(r).unwrap().draw().to_json(), None),
                _ => {
                    let mut i = support::compute_interpolation(r).unwrap();
                    i.derivation = i.derivation.draw();
                    let v: Value = serde_json::from_str(&i.to_json()).unwrap();
                    (
                        serde_json::to_string(&v["derivation"]).unwrap(),
                        Some(v["curves"].clone()),
                    )
                }
            };
            let d: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", p.id));
            let what = format!("{} (exact {exact})", p.id);
            for k in [
                "operation",
                "steps",
                "warnings",
                "results",
                "conventions",
                "readings",
            ] {
                assert!(d.get(k).is_some(), "{what}: no {k}");
            }
            assert!(
                d["steps"].as_array().unwrap().iter().all(|s| {
                    s["title"]["id"].is_string()
                        && s["explanation"]["id"].is_string()
                        // Only the values the page reads, by their keys (steps/mod.rs).
                        && s["values"].as_array().is_some_and(|values| {
                            values.iter().all(|v| v["key"].as_str().is_some_and(|k| !k.is_empty()))
                        })
                        && s["mathml"].as_array().is_some_and(|formulas| {
                            formulas.iter().all(|lines| {
                                lines.as_array().unwrap().iter().all(|line| {
                                    line.as_array()
                                        .unwrap()
                                        .iter()
                                        .all(|m| m.as_str().is_some_and(|m| m.starts_with("<math")))
                                })
                            })
                        })
                }),
                "{what}: a step not in the page's shape"
            );
            // The keys the page looks for (panel.js): the 3D view's axis, P0 and pivot, and the
            // snippet's angles.
            let keys: Vec<&str> = d["steps"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|s| s["values"].as_array().unwrap())
                .filter_map(|v| v["key"].as_str())
                .collect();
            let needed: &[&str] = match d["operation"].as_str().unwrap() {
                "arbitrary_axis" => &["axis", "p0"],
                "rodrigues" => &["axis"],
                "pivot" => &["pivot"],
                "euler" => &["angles"],
                _ => &[],
            };
            assert!(needed.iter().all(|k| keys.contains(k)), "{what}: {keys:?}");
            let results = d["results"].as_array().unwrap();
            assert!(!results.is_empty(), "{what}");
            for r in results {
                assert!(
                    r["label"].is_string()
                        && r["mathml"].as_str().is_some_and(|m| m.starts_with("<math")),
                    "{what}: {r}"
                );
                let v = &r["value"];
                let n = |k: &str| v[k].as_array().map_or(0, |a| a.len());
                match v["kind"].as_str().unwrap() {
                    "scalar" => assert!(
                        v["value"].is_number() && v["shown"].is_string(),
                        "{what}: {v}"
                    ),
                    "vector" => {
                        assert!(n("values") > 0 && n("values") == n("shown"), "{what}: {v}")
                    }
                    "matrix" => assert!(n("rows") > 0 && n("rows") == n("shown"), "{what}: {v}"),
                    "quaternion" => {
                        assert_eq!(n("xyzw"), 4, "{what}");
                        assert_eq!(v["order"], if exact { "wxyz" } else { "xyzw" }, "{what}");
                        assert!(n("values") == 4 && n("shown") == 4, "{what}: {v}");
                    }
                    k => panic!("{what}: kind {k}"),
                }
            }
            if let Some(c) = curves {
                assert_eq!(c.as_array().unwrap().len(), 3, "{what}");
                assert!(
                    c.as_array().unwrap().iter().all(
                        |c| ["lerp", "slerp", "squad"].contains(&c["method"].as_str().unwrap())
                    ),
                    "{what}"
                );
            }
            answers += 1;
        }
    }
    assert!(answers >= 90, "{answers} answers");
    // An error: { field, message, say } with the sentence to translate.
    let e = support::compute(json!({ "operation": { "op": "arbitrary_axis", "p1": ["1", "2", "3"], "p2": ["1", "2", "3"], "angle": "5" } })).unwrap_err();
    let v: Value = serde_json::from_str(&e.to_json()).unwrap();
    assert_eq!(v["field"], "p2");
    assert_eq!(v["beside"], "p1", "the error is shown at both points");
    assert!(v["message"].as_str().unwrap().contains("same point"), "{v}");
    assert!(v["say"]["id"].is_string(), "{v}");
}

// A strict reader: what a library caller gets wrong is refused with the path and the cause, never
// read as something else.

fn refused(v: Value) -> String {
    let e = support::read::<xform3d::operation::Request>(v.clone()).err();
    let e = e.unwrap_or_else(|| panic!("read: {v}"));
    assert_eq!(e.field, "request", "{e}");
    e.to_string()
}

test_everywhere! {
    fn a_key_the_reader_does_not_know_is_refused_with_the_nearest_known_key() {
        let rz = json!({ "op": "rotate", "axis": "z", "angle": "1" });
        // A slip of `angle_unit` would have computed Rz(1°) instead of Rz(1 rad).
        let e = refused(json!({ "operation": rz, "options": { "angle_units": "rad" } }));
        assert!(e.contains("options: unknown key `angle_units`, did you mean `angle_unit`?"), "{e}");
        let e = refused(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "1", "angel": "2" } }));
        assert!(e.contains("operation: unknown key `angel`, did you mean `angle`?"), "{e}");
        // A key that is no slip of a known one: the known keys are listed.
        let e = refused(json!({ "operation": { "op": "rodrigues", "axis": ["0", "0", "1"], "angle": "90", "point": ["1", "0", "0"] } }));
        assert!(e.contains("operation: unknown key `point`, expected one of `op`, `axis`, `angle`"), "{e}");
        // Deep inside: the path names the chain's item.
        let e = refused(json!({ "operation": { "op": "chain", "items": [rz, { "op": "scale", "s": ["1", "2", "3"], "pivot": ["0", "0", "0"] }] } }));
        assert!(e.contains("operation: items: 1: unknown key `pivot`"), "{e}");
        let e = refused(json!({ "operation": rz, "pointz": [] }));
        assert!(e.contains("unknown key `pointz`, did you mean `points`?"), "{e}");
        // Every key known: read.
        let ok = support::read::<xform3d::operation::Request>(json!({ "operation": rz, "options": { "angle_unit": "rad", "quat_order": "wxyz", "exact": true, "precision": 15 }, "points": [["1", "0", "0"]] }));
        assert!(ok.is_ok(), "{ok:?}");
        // The checker's request inside its own: the same reader, the same refusal.
        let e = support::read::<xform3d::checker::CheckRequest>(json!({ "half": "transform", "request": { "operation": rz, "option": {} }, "answer": "1" })).unwrap_err();
        assert!(e.to_string().contains("request: unknown key `option`, did you mean `options`?"), "{e}");
    }
}

test_everywhere! {
    fn names_and_numbers_outside_their_choices_are_refused_not_read_as_a_default() {
        let rz = json!({ "op": "rotate", "axis": "z", "angle": "1" });
        let e = refused(json!({ "operation": rz, "options": { "angle_unit": "RAD" } }));
        assert!(e.contains("options: angle_unit: unknown variant `RAD`, expected one of `deg`, `rad`"), "{e}");
        let e = refused(json!({ "operation": rz, "options": { "quat_order": "WXYZ" } }));
        assert!(e.contains("quat_order: unknown variant `WXYZ`, expected one of `xyzw`, `wxyz`"), "{e}");
        // The precision is refused outside 1..=15, never clamped; a fraction is not truncated.
        for (p, came) in [(json!(100), "100"), (json!(0), "0"), (json!(1.5), "1.5"), (json!(-3), "-3")] {
            let e = refused(json!({ "operation": rz, "options": { "precision": p } }));
            assert!(e.contains(&format!("options: precision: invalid value: {came}, expected a whole number from 1 to 15")), "{e}");
        }
        // NaN and ±∞ come as null from JSON.stringify: the message says so.
        let e = refused(json!({ "operation": rz, "options": { "exact": 1 } }));
        assert!(e.contains("exact: invalid type: the number 1, expected a boolean"), "{e}");
        let e = support::read::<xform3d::checker::CheckRequest>(json!({ "half": "transform", "request": { "operation": rz }, "answer": "1", "label": 5 })).unwrap_err();
        assert!(e.to_string().contains("label: invalid type: the number 5, expected a string"), "{e}");
        let e = xform3d::messages::errors::argument::<f64>("t", &Json::Null).unwrap_err();
        assert!(e.to_string().contains("missing argument `t`"), "{e}");
        let e = xform3d::messages::errors::argument::<f64>("t", &Json::Text("1".into())).unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.to_string().contains("t: invalid type: a string, expected a number"), "{e}");
        // Whole numbers: no wrap, no truncation, NaN and ∞ named.
        use xform3d::base::json::whole_number;
        assert_eq!(whole_number(257.0, 1, 3).unwrap_err(), "invalid value: 257, expected a whole number from 1 to 3");
        assert_eq!(whole_number(-1.0, 0, 4294967295).unwrap_err(), "invalid value: -1, expected a whole number from 0 to 4294967295");
        assert!(whole_number(f64::NAN, 0, 9).unwrap_err().contains("NaN"));
        assert!(whole_number(f64::INFINITY, 0, 9).unwrap_err().contains("Infinity"));
        assert!(whole_number(4294967301.0, 0, 20_000_000).is_err());
        assert!(whole_number(1.5, 0, 9).is_err());
        assert_eq!(whole_number(3.0, 1, 3), Ok(3));
        let e = support::read::<Vec<u8>>(json!([1e-20])).unwrap_err();
        assert!(e.to_string().contains("invalid value: 1e-20"), "{e}");
    }
}

test_everywhere! {
    fn an_error_says_not_here_by_its_code_also_inside_a_chain_item() {
        use xform3d::base::json::ToJson;
        use xform3d::messages::errors::FieldError;
        let code = |e: &FieldError| {
            let v: Value = serde_json::from_str(&e.to_json()).unwrap();
            v.get("code").cloned()
        };
        let here = FieldError::not_here("op");
        assert_eq!(code(&here), Some(json!("not_here")));
        // A chain's item wraps its error in "Transformation 2: …": the code stays.
        let item = here.within("items.1", Some(xform3d::say!("Transformation {0}", 2)));
        assert_eq!(item.field, "items.1.op");
        assert_eq!(code(&item), Some(json!("not_here")));
        // Any other error has none.
        assert_eq!(code(&FieldError::new("angle", "The angle is empty")), None);
    }
}
