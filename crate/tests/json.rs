//! The core's JSON reader (text::json), against an independent writer and parser (serde_json with
//! float_roundtrip): strings survive every escape, numbers come back bit for bit, malformed text
//! is refused (never a panic), and a request of the wrong shape says where and why.
mod support;

use serde_json::{json, Value};
use xform3d::text::json::Json;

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
        // write_string (a practice state's texts) against the core's reader and serde_json.
        let mut tricky: Vec<String> = vec!["\"q\" \\ 한국어 √3/2 \u{2028}".into()];
        tricky.extend((0u32..0x20).map(|c| format!("a{}b", char::from_u32(c).unwrap())));
        for s in &tricky {
            let mut text = String::new();
            xform3d::text::json::write_string(&mut text, s);
            assert_eq!(read(&text), Json::Text(s.clone()), "{s:?} written as {text}");
            assert_eq!(serde_json::from_str::<String>(&text).unwrap(), *s, "{text}");
        }
    }
}

test_everywhere! {
    fn numbers_come_back_bit_for_bit() {
        let xs = [
            0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, std::f64::consts::PI, 3.6e17, 1e-7, 1e-300,
            5e-324, f64::MIN_POSITIVE, f64::MAX, -f64::MAX, 123456789.125, 2f64.powi(53) + 2.0,
        ];
        // A spread of bit patterns besides (these cover every exponent).
        let mut bits = 0x9e37_79b9_7f4a_7c15u64;
        let spread = (0..20_000).map(|_| {
            bits ^= bits << 13;
            bits ^= bits >> 7;
            bits ^= bits << 17;
            f64::from_bits(bits)
        });
        for x in xs.into_iter().chain(spread).filter(|x| x.is_finite()) {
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

/// The core's reading of `text` in serde_json's terms (to compare the two parsers).
fn as_serde(v: &xform3d::text::json::Json) -> Value {
    match v {
        Json::Null => Value::Null,
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(x) => json!(x),
        Json::Text(s) => Value::String(s.clone()),
        Json::List(items) => Value::Array(items.iter().map(as_serde).collect()),
        Json::Object(fields) => Value::Object(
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
            let _ = xform3d::text::json::read::<xform3d::operation::Request>(&request[..end]);
        }
        assert!(xform3d::text::json::read::<xform3d::operation::Request>(request).is_ok());
        // A request of the wrong shape names the field and the cause, in serde's words.
        let e = xform3d::text::json::read::<xform3d::operation::Request>(r#"{"operation":{"op":"rotate","axis":"w","angle":"30"}}"#).unwrap_err();
        assert_eq!(e.field, "request");
        assert!(e.to_string().contains("axis: unknown variant `w`, expected one of `x`, `y`, `z`"), "{e}");
        let e = xform3d::text::json::read::<xform3d::operation::Request>(r#"{"operation":{"op":"rotate","axis":"z","angle":30}}"#).unwrap_err();
        assert!(e.to_string().contains("angle: invalid type: a number, expected a string"), "{e}");
    }
}
