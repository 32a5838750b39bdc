//! JSON as the tool writes it: pretty, and with no negative zero (a value that rounds to
//! nothing has no sign to report; `-0.0` reads as a finding).

use serde::Serialize;
use serde_json::Value;

/// A value as pretty JSON, every −0.0 written as 0.0.
pub fn pretty(value: &impl Serialize) -> String {
    let mut v = serde_json::to_value(value).expect("the tool's results serialise");
    unsign_zeros(&mut v);
    serde_json::to_string_pretty(&v).expect("a JSON value serialises")
}

/// Replace every −0.0 in a JSON value by 0.0.
pub fn unsign_zeros(v: &mut Value) {
    match v {
        Value::Number(n)
            if n.as_f64() == Some(0.0) && n.as_f64().is_some_and(f64::is_sign_negative) =>
        {
            *v = serde_json::json!(0.0);
        }
        Value::Array(items) => items.iter_mut().for_each(unsign_zeros),
        Value::Object(map) => map.values_mut().for_each(unsign_zeros),
        _ => {}
    }
}

/// A number for people with `digits` decimals, without a sign where it rounds to zero.
pub fn fixed(x: f64, digits: usize) -> String {
    let text = format!("{x:.digits$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}
