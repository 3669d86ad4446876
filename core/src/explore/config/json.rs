//! The keys of a configuration read as JSON (feature `json`): every front end
//! that reads a configuration object — the command line's `--config FILE`, the
//! Python package's dictionaries — refuses an unknown key with the same error,
//! naming its place and the key it most likely meant ([`nearest_key`]).
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use serde_json::{Map, Value};

use super::{Config, FIELDS, NESTED_KEYS, PlaygroundOptions, field_of, nearest_key};

/// `true` when the configuration object `object` gives the field `key` of
/// [`FIELDS`]: as a flat key at the top level (`sm_model`), or at its place in
/// the nested form (`sensorimotor.model`), with a value that is not `null`.
/// A front end asks it which fields the user chose
/// ([`Chosen`](crate::experiment::Chosen)).
///
/// ```
/// let o = serde_json::json!({"sensorimotor": {"model": "nn"}, "reach_cells": null});
/// let o = o.as_object().unwrap();
/// assert!(babble::explore::gives(o, "sm_model"));
/// assert!(!babble::explore::gives(o, "reach_cells"));
/// ```
#[must_use]
pub fn gives(object: &Map<String, Value>, key: &str) -> bool {
    let given = |v: Option<&Value>| v.is_some_and(|v| !v.is_null());
    if given(object.get(key)) {
        return true;
    }
    let Some(field) = field_of(key) else {
        return false;
    };
    let mut at = object;
    let mut parts = field.path.split('.').peekable();
    while let Some(part) = parts.next() {
        if parts.peek().is_none() {
            return given(at.get(part));
        }
        match at.get(part) {
            Some(Value::Object(inner)) => at = inner,
            _ => return false,
        }
    }
    false
}

/// Checks that every key of the configuration object `object` is a field: at
/// the top level a key of the nested form ([`NESTED_KEYS`], `choice_scale`) or
/// a flat key of [`FIELDS`], inside `sensorimotor` and `interest` (and their
/// own objects) the fields of the paper's configuration at that place. `place`
/// is where the object sits in what the user gave (`""`, `config`,
/// `runs[0].config`), for the message. The error is the message a front end
/// shows: "`interest.k_ii` is not a field of `interest`; did you mean `k_i`?
/// its fields are …". The values are not checked here (deserialising the
/// object into a [`Config`] does that).
pub fn check_keys(object: &Map<String, Value>, place: &str) -> Result<(), String> {
    let mut expected = match serde_json::to_value(Config::default()) {
        Ok(Value::Object(m)) => m,
        _ => unreachable!("a configuration serialises to an object"),
    };
    // The playground's toy is left out of a default configuration's JSON.
    if let Ok(toy) = serde_json::to_value(PlaygroundOptions::default()) {
        expected.insert("playground".into(), toy);
    }
    check_under(object, &expected, place, true)
}

fn check_under(
    object: &Map<String, Value>,
    expected: &Map<String, Value>,
    place: &str,
    top: bool,
) -> Result<(), String> {
    for (key, value) in object {
        match expected.get(key) {
            Some(Value::Object(inner)) => {
                if let Value::Object(given) = value {
                    check_under(given, inner, &join(place, key), false)?;
                }
            }
            Some(_) => {}
            None if top && field_of(key).is_some() => {}
            None => {
                let names: Vec<&str> = if top {
                    NESTED_KEYS
                        .iter()
                        .copied()
                        .chain(expected.keys().map(String::as_str))
                        .chain(FIELDS.iter().map(|f| f.key))
                        .fold(Vec::new(), |mut v, k| {
                            if !v.contains(&k) {
                                v.push(k);
                            }
                            v
                        })
                } else {
                    expected.keys().map(String::as_str).collect()
                };
                let hint = nearest_key(key, names.iter().copied())
                    .map(|k| format!("did you mean `{k}`? "))
                    .unwrap_or_default();
                let cut: String = key.chars().take(40).collect();
                let within = if place.is_empty() {
                    "the configuration".to_string()
                } else {
                    format!("`{place}`")
                };
                return Err(format!(
                    "`{}` is not a field of {within}; {hint}its fields are {}",
                    join(place, &cut),
                    names.join(", ")
                ));
            }
        }
    }
    Ok(())
}

fn join(place: &str, key: &str) -> String {
    if place.is_empty() {
        key.to_string()
    } else {
        format!("{place}.{key}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn object(text: &str) -> Map<String, Value> {
        match serde_json::from_str(text).unwrap() {
            Value::Object(m) => m,
            _ => panic!("not an object"),
        }
    }

    #[test]
    fn known_keys_pass_and_an_unknown_one_names_its_place_and_the_nearest() {
        let ok = object(
            r#"{"strategy": "sagg-riac", "k_sm": 4, "sensorimotor": {"sm_step": 50}, "interest": {"tree": {}}}"#,
        );
        assert_eq!(check_keys(&ok, ""), Ok(()));
        let e = check_keys(&object(r#"{"sensorimotor": {"k_smm": 4}}"#), "config").unwrap_err();
        assert!(
            e.starts_with("`config.sensorimotor.k_smm` is not a field of `config.sensorimotor`; did you mean `k_sm`?"),
            "{e}"
        );
        let e = check_keys(&object(r#"{"choice_scal": 2}"#), "").unwrap_err();
        assert!(
            e.contains("not a field of the configuration; did you mean `choice_scale`?"),
            "{e}"
        );
    }
}
