//! A JSON tree that keeps what strict checking needs and `serde_json::Value` throws away.
//!
//! `serde_json::Value` keeps only the last of two equal keys and cannot tell `640` from
//! `640.0`. The scene format rejects duplicate keys and wants integers where it says
//! "pixels" or "level", so this tree keeps every key of an object, in file order, and keeps
//! integers apart from other numbers. `serde_json` still does the parsing (it already
//! rejects `NaN`, `Infinity` and numbers outside the f64 range, which are not JSON).
//!
//! The alternative, serde structs with `deny_unknown_fields`, was turned down: the scene's
//! `material` and `mesh` keys take several shapes, and serde's untagged enums then report
//! "data did not match any variant" instead of the key and the reason.

use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

/// One JSON value.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Json {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number written without fraction or exponent that fits an `i128`.
    Int(i128),
    /// Any other number (always finite: JSON has no NaN or infinity).
    Float(f64),
    /// A string.
    Str(String),
    /// An array.
    Array(Vec<Json>),
    /// An object: every key in file order, duplicates kept.
    Object(Vec<(String, Json)>),
}

impl Json {
    /// Parses `text`; the error is `serde_json`'s, with its line and column.
    pub(crate) fn parse(text: &str) -> Result<Json, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// How an error message names this value: `the string "0.5"`, `the number 3`, `an array`.
    pub(crate) fn describe(&self) -> String {
        match self {
            Json::Null => "null".to_owned(),
            Json::Bool(b) => format!("the boolean {b}"),
            Json::Int(i) => format!("the number {i}"),
            Json::Float(x) => format!("the number {x}"),
            Json::Str(s) => format!("the string {}", quoted(s)),
            Json::Array(a) => format!("an array of length {}", a.len()),
            Json::Object(_) => "an object".to_owned(),
        }
    }
}

/// `s` as a JSON string literal, shortened to 40 characters.
pub(crate) fn quoted(s: &str) -> String {
    const MAX_CHARS: usize = 40;
    let short: String = s.chars().take(MAX_CHARS).collect();
    let mut out = serde_json::to_string(&short).unwrap_or_else(|_| format!("\"{short}\""));
    if s.chars().count() > MAX_CHARS {
        out.insert(out.len() - 1, '…');
    }
    out
}

impl<'de> Deserialize<'de> for Json {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(JsonVisitor)
    }
}

struct JsonVisitor;

impl<'de> Visitor<'de> for JsonVisitor {
    type Value = Json;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_unit<E: de::Error>(self) -> Result<Json, E> {
        Ok(Json::Null)
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Json, E> {
        Ok(Json::Bool(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Json, E> {
        Ok(Json::Int(i128::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Json, E> {
        Ok(Json::Int(i128::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Json, E> {
        if v.is_finite() {
            Ok(Json::Float(v))
        } else {
            Err(E::custom("number out of range"))
        }
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Json, E> {
        Ok(Json::Str(v.to_owned()))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Json, E> {
        Ok(Json::Str(v))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Json, A::Error> {
        let mut out = Vec::new();
        while let Some(v) = seq.next_element()? {
            out.push(v);
        }
        Ok(Json::Array(out))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Json, A::Error> {
        let mut out = Vec::new();
        while let Some((k, v)) = map.next_entry::<String, Json>()? {
            out.push((k, v));
        }
        Ok(Json::Object(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integers_and_floats_stay_apart() {
        let j = Json::parse("[640, 640.0, -3, 1e2]").expect("valid JSON");
        assert_eq!(
            j,
            Json::Array(vec![
                Json::Int(640),
                Json::Float(640.0),
                Json::Int(-3),
                Json::Float(100.0)
            ]),
            "640 is an integer, 640.0 and 1e2 are not"
        );
    }

    #[test]
    fn duplicate_keys_are_kept() {
        let j = Json::parse(r#"{"a": 1, "a": 2}"#).expect("valid JSON");
        assert_eq!(
            j,
            Json::Object(vec![
                ("a".to_owned(), Json::Int(1)),
                ("a".to_owned(), Json::Int(2))
            ]),
            "both entries survive"
        );
    }

    #[test]
    fn nan_infinity_and_overflow_are_rejected() {
        for bad in ["[NaN]", "[Infinity]", "[-Infinity]", "[1e999]"] {
            assert!(Json::parse(bad).is_err(), "{bad} must not parse");
        }
    }

    #[test]
    fn descriptions_name_type_and_value() {
        assert_eq!(
            Json::Str("0.5".into()).describe(),
            "the string \"0.5\"",
            "string"
        );
        assert_eq!(Json::Int(3).describe(), "the number 3", "int");
        assert_eq!(Json::Null.describe(), "null", "null");
        let long = "x".repeat(100);
        assert!(
            Json::Str(long).describe().ends_with("…\""),
            "long strings are cut"
        );
    }
}
