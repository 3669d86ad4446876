//! What crosses from JS, checked.
//!
//! Every parameter of an exported method arrives as a `JsValue` (typed for
//! TypeScript with `unchecked_param_type`), so the generated glue converts
//! nothing: a string where a number belongs, NaN, −1 (which a `u32` parameter
//! would receive as 4,294,967,295), a BigInt or a Symbol reach these readers,
//! which refuse them with an error naming the parameter. Configuration objects
//! are copied field by field into plain data first (`plain`): own fields only,
//! read once, into objects without a prototype, so that a getter, a prototype
//! or a polluted `Object.prototype` can neither change the run nor throw from
//! inside the deserializer.

use babble::env::{AnyEnv, Runner};
use babble::experiment::Chosen;
use babble::explore::{Config, FIELDS, FieldKind, Strategy};
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::{js_err, to_js};

#[wasm_bindgen]
extern "C" {
    /// `Object.keys`, which throws for a revoked Proxy.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    pub(crate) fn object_keys(o: &JsValue) -> Result<Array, JsValue>;
    /// `Object.getOwnPropertyNames` (non-enumerable names too: a class's getters).
    #[wasm_bindgen(catch, js_namespace = Object, js_name = getOwnPropertyNames)]
    pub(crate) fn own_property_names(o: &JsValue) -> Result<Array, JsValue>;
    /// `Object.getPrototypeOf`.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = getPrototypeOf)]
    pub(crate) fn prototype_of(o: &JsValue) -> Result<JsValue, JsValue>;
    /// `Object.prototype.toString.call(o)` ("[object Map]"…), which throws for a revoked Proxy.
    #[wasm_bindgen(catch, js_namespace = ["Object", "prototype", "toString"], js_name = call)]
    pub(crate) fn object_tag(o: &JsValue) -> Result<String, JsValue>;
    /// `Array.isArray`, which throws for a revoked Proxy.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    pub(crate) fn is_array(o: &JsValue) -> Result<bool, JsValue>;
}

/// Nesting depth of a configuration object (it has two levels; a cycle stops here).
pub(crate) const MAX_DEPTH: usize = 6;
/// Elements of an array crossing as plain data (`choice_space` has at most dim
/// M × S elements; a learning curve given to [`Lab::summarise`] one per evaluation).
pub(crate) const MAX_ARRAY: u32 = 1 << 16;
/// Characters of a string crossing as plain data (names are short).
pub(crate) const MAX_STRING: usize = 1000;
/// Prototypes followed when looking for inherited fields.
pub(crate) const MAX_PROTOTYPES: usize = 32;

/// A short, safe rendering of a JS value for an error message (strings quoted
/// and cut at 40 characters; objects by their type).
pub(crate) fn shown(v: &JsValue) -> String {
    if let Some(x) = v.as_f64() {
        return format!("{x}");
    }
    if let Some(s) = v.as_string() {
        let cut: String = s.chars().take(40).collect();
        return if cut.len() < s.len() {
            format!("\"{cut}\"… ({} characters)", s.chars().count())
        } else {
            format!("\"{cut}\"")
        };
    }
    if v.is_undefined() {
        return "undefined".into();
    }
    if v.is_null() {
        return "null".into();
    }
    if let Some(b) = v.as_bool() {
        return b.to_string();
    }
    if v.is_bigint() {
        return "a BigInt".into();
    }
    if v.is_symbol() {
        return "a Symbol".into();
    }
    if v.is_function() {
        return "a function".into();
    }
    if is_array(v).unwrap_or(false) {
        return "an array".into();
    }
    "an object".into()
}

/// A whole JS number in `[min, max]`, or an error naming `what`.
pub(crate) fn read_whole(
    v: &JsValue,
    what: &str,
    min: f64,
    max: f64,
    hint: &str,
) -> Result<f64, JsError> {
    match read_real(v, what, min, max, hint)? {
        x if x.fract() == 0.0 => Ok(x),
        _ => Err(JsError::new(&format!(
            "invalid `{what}`: {}: {hint}",
            shown(v)
        ))),
    }
}

/// A finite JS number in `[min, max]`, or an error naming `what`.
pub(crate) fn read_real(
    v: &JsValue,
    what: &str,
    min: f64,
    max: f64,
    hint: &str,
) -> Result<f64, JsError> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x >= min && x <= max => Ok(x),
        _ => Err(JsError::new(&format!(
            "invalid `{what}`: {}: {hint}",
            shown(v)
        ))),
    }
}

#[wasm_bindgen]
extern "C" {
    /// `ArrayBuffer.isView` (a typed array or a DataView), which reads no property.
    #[wasm_bindgen(catch, js_namespace = ArrayBuffer, js_name = isView)]
    pub(crate) fn is_view(o: &JsValue) -> Result<bool, JsValue>;
}

/// A point of `n` finite numbers from JS, an array or a typed array (read
/// element by element, so that a Proxy or a getter cannot throw past here), or
/// an error naming `what`.
pub(crate) fn read_point(
    v: &JsValue,
    what: &str,
    n: usize,
    hint: &str,
) -> Result<Vec<f64>, JsError> {
    let listed = is_array(v).map_err(|e| threw(what, &e))? || is_view(v).unwrap_or(false);
    if !listed {
        return Err(JsError::new(&format!(
            "invalid `{what}`: {}: {hint}",
            shown(v)
        )));
    }
    let len = Reflect::get(v, &JsValue::from_str("length")).map_err(|e| threw(what, &e))?;
    if len.as_f64() != Some(n as f64) {
        return Err(JsError::new(&format!(
            "invalid `{what}`: {} values: {hint}",
            shown(&len)
        )));
    }
    (0..n)
        .map(|i| {
            let p = format!("{what}[{i}]");
            let x = Reflect::get_u32(v, i as u32).map_err(|e| threw(&p, &e))?;
            match x.as_f64() {
                Some(x) if x.is_finite() => Ok(x),
                _ => Err(JsError::new(&format!(
                    "invalid `{p}`: {}: {hint}",
                    shown(&x)
                ))),
            }
        })
        .collect()
}

/// A seed from JS: a whole number in [0, 2⁵³) (a `u64` would be a BigInt in JS,
/// so seeds cross as numbers).
pub(crate) fn read_seed(seed: &JsValue) -> Result<u64, JsError> {
    read_whole(
        seed,
        "seed",
        0.0,
        9_007_199_254_740_991.0,
        "use a whole number between 0 and 2^53 - 1",
    )
    .map(|s| s as u64)
}

/// The environment's name: one of [`Lab::envs`] (`"arm"` or `"vocal"`).
pub(crate) fn read_env(env: &JsValue) -> Result<String, JsError> {
    match env.as_string() {
        Some(name) if name.len() <= 64 => Ok(name),
        _ => {
            let names: Vec<String> = AnyEnv::of(Runner::Loop)
                .map(|i| format!("\"{}\"", i.name))
                .collect();
            Err(JsError::new(&format!(
                "invalid `env`: {}: give {}",
                shown(env),
                names.join(", ")
            )))
        }
    }
}

/// A reading of a JS property that threw, as an error naming the field.
pub(crate) fn threw(path: &str, e: &JsValue) -> JsError {
    let why = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|| shown(e));
    let cut: String = why.chars().take(200).collect();
    JsError::new(&format!("invalid `{path}`: reading it threw: {cut}"))
}

pub(crate) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// Plain data from a JS value of a configuration: numbers, strings, booleans,
/// `null`/`undefined`, arrays of those and objects of those, copied into new
/// arrays and prototype-less objects. `expected` is the same place in the
/// paper's configuration (`undefined` where there is none); `top` marks the
/// configuration object itself, whose flat keys are the core's fields. A field
/// found on a prototype instead of the object itself is an error naming it (an
/// inherited value would be silently ignored otherwise); so are BigInts,
/// Symbols, functions, cycles and throwing getters.
pub(crate) fn plain(
    value: &JsValue,
    expected: &JsValue,
    path: &str,
    depth: usize,
) -> Result<JsValue, JsError> {
    let here = if path.is_empty() { "config" } else { path };
    if let Some(s) = value.as_string() {
        let n = s.chars().count();
        if n > MAX_STRING {
            return Err(JsError::new(&format!(
                "invalid `{here}`: a string of {n} characters: at most {MAX_STRING}"
            )));
        }
        return Ok(value.clone());
    }
    if value.is_undefined()
        || value.is_null()
        || value.as_bool().is_some()
        || value.as_f64().is_some()
    {
        return Ok(value.clone());
    }
    if value.is_bigint() || value.is_symbol() || value.is_function() {
        return Err(JsError::new(&format!(
            "invalid `{here}`: {}: give a number, a name or an object of fields",
            shown(value)
        )));
    }
    if depth >= MAX_DEPTH {
        return Err(JsError::new(&format!(
            "invalid `{here}`: nested too deeply (a cycle?): a configuration has two levels"
        )));
    }
    if is_array(value).map_err(|e| threw(here, &e))? {
        return plain_array(value, expected, here, depth);
    }
    plain_object(value, expected, path, depth)
}

/// [`plain`] of an array (at `here`, `depth`).
fn plain_array(
    value: &JsValue,
    expected: &JsValue,
    here: &str,
    depth: usize,
) -> Result<JsValue, JsError> {
    if expected.is_object() && !is_array(expected).unwrap_or(false) {
        return Err(JsError::new(&format!(
            "invalid `{here}`: an array: give an object of fields"
        )));
    }
    let arr: &Array = value.unchecked_ref();
    let n = arr.length();
    if n > MAX_ARRAY {
        return Err(JsError::new(&format!(
            "invalid `{here}`: {n} elements: at most {MAX_ARRAY}"
        )));
    }
    let out = Array::new();
    for i in 0..n {
        let p = format!("{here}[{i}]");
        let v = Reflect::get_u32(value, i).map_err(|e| threw(&p, &e))?;
        out.push(&plain(&v, &JsValue::UNDEFINED, &p, depth + 1)?);
    }
    Ok(out.into())
}

/// The own enumerable keys of `value` that are strings.
fn string_keys(value: &JsValue) -> Result<Vec<String>, JsValue> {
    Ok(object_keys(value)?
        .iter()
        .filter_map(|k| k.as_string())
        .collect())
}

/// [`plain`] of an object (at `path`, `depth`): a plain object (a class
/// instance too), not a Map, a Date, a boxed number…; inherited fields first,
/// then the nested keys, then the own fields copied.
fn plain_object(
    value: &JsValue,
    expected: &JsValue,
    path: &str,
    depth: usize,
) -> Result<JsValue, JsError> {
    let here = if path.is_empty() { "config" } else { path };
    let tag = object_tag(value).map_err(|e| threw(here, &e))?;
    if tag != "[object Object]" {
        let what = tag.trim_start_matches("[object ").trim_end_matches(']');
        return Err(JsError::new(&format!(
            "invalid `{here}`: {}: give a plain object of fields",
            &what.chars().take(40).collect::<String>()
        )));
    }
    let expected_names: Vec<String> = if expected.is_object() {
        string_keys(expected).unwrap_or_default()
    } else {
        Vec::new()
    };
    let own = string_keys(value).map_err(|e| threw(here, &e))?;
    no_inherited_fields(value, &own, &expected_names, path, depth)?;
    // Below the top level (whose flat keys `read_config` checks), the fields are
    // those of the paper's configuration at the same place.
    if depth > 0
        && expected.is_object()
        && let Some(key) = own.iter().find(|k| !expected_names.contains(k))
    {
        let hint = babble::explore::nearest_key(key, expected_names.iter().map(String::as_str))
            .map(|k| format!("did you mean `{k}`? "))
            .unwrap_or_default();
        return Err(JsError::new(&format!(
            "invalid `{}`: not a field of `{here}`; {hint}its fields are {}",
            join(path, &key.chars().take(40).collect::<String>()),
            expected_names.join(", ")
        )));
    }
    let out: Object = Object::create(JsValue::NULL.unchecked_ref::<Object>());
    for key in &own {
        let p = join(path, key);
        let k = JsValue::from_str(key);
        let v = Reflect::get(value, &k).map_err(|e| threw(&p, &e))?;
        let child = if expected.is_object() {
            Reflect::get(expected, &k).unwrap_or(JsValue::UNDEFINED)
        } else {
            JsValue::UNDEFINED
        };
        let v = plain(&v, &child, &p, depth + 1)?;
        Reflect::set(&out, &k, &v).map_err(|e| threw(&p, &e))?;
    }
    Ok(out.into())
}

/// An error naming the first field of `value` found on its prototype chain
/// instead of on the object itself (a field of the configuration, or an
/// enumerable one): an inherited value would be silently ignored otherwise.
fn no_inherited_fields(
    value: &JsValue,
    own: &[String],
    expected_names: &[String],
    path: &str,
    depth: usize,
) -> Result<(), JsError> {
    let here = if path.is_empty() { "config" } else { path };
    let is_field = |name: &str| {
        expected_names.iter().any(|n| n == name)
            || (depth == 0 && babble::explore::field_of(name).is_some())
    };
    let mut proto = prototype_of(value).map_err(|e| threw(here, &e))?;
    for _ in 0..MAX_PROTOTYPES {
        if proto.is_null() || proto.is_undefined() {
            break;
        }
        let enumerable = string_keys(&proto).map_err(|e| threw(here, &e))?;
        let names = own_property_names(&proto).map_err(|e| threw(here, &e))?;
        for name in names.iter().filter_map(|k| k.as_string()) {
            if own.contains(&name) {
                continue;
            }
            if is_field(&name) || enumerable.contains(&name) {
                return Err(JsError::new(&format!(
                    "invalid `{}`: inherited from the object's prototype, not a field of the object itself: set it on the object (for example {{...config}} copies a class instance's fields)",
                    join(path, &name)
                )));
            }
        }
        proto = prototype_of(&proto).map_err(|e| threw(here, &e))?;
    }
    Ok(())
}

/// Reads a (possibly partial) configuration object, nested
/// (`{strategy, choice_space, sensorimotor: {…}, interest: {…}}`) or flat with
/// the keys of [`FIELDS`] (`{strategy, k_sm, sm_step, …}`, the page's and
/// earlier versions' form), or both: missing fields take the paper's values.
/// An unknown field is an error naming it (and the field it most likely
/// meant): a misspelt field silently left at the paper's value would be a run
/// the user did not ask for. So is a value of the wrong type, a field
/// inherited from a prototype, or a value the core refuses. The second value
/// says which fields with an environment's own default the object chose (the
/// sensorimotor model, the reach gate's cells): the others take the
/// environment's ([`babble::experiment::default_sm_model`]: `nn` on the
/// playground; [`babble::experiment::default_reach_cells`]).
pub(crate) fn read_config(value: &JsValue) -> Result<(Config, Chosen), JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok((Config::default(), Chosen::default()));
    }
    if !value.is_object() || value.is_function() || is_array(value).unwrap_or(true) {
        return Err(JsError::new(&format!(
            "invalid `config`: {}: pass an object of configuration fields, or undefined for the paper's values",
            shown(value)
        )));
    }
    // The shape of every nested part, the playground's toy included (a default
    // configuration's JSON leaves it out).
    let defaults = to_js(&Config::default())?;
    Reflect::set(
        &defaults,
        &JsValue::from_str("playground"),
        &to_js(&babble::explore::PlaygroundOptions::default())?,
    )
    .map_err(|e| threw("playground", &e))?;
    let value = plain(value, &defaults, "", 0)?;
    let nested = |part: &str, key: &str| {
        Reflect::get(&value, &JsValue::from_str(part))
            .ok()
            .filter(|v| v.is_object())
            .is_some_and(|v| gives(&v, key))
    };
    let chosen = Chosen::by(|key| {
        gives(&value, key)
            || babble::explore::field_of(key).is_some_and(|f| {
                let (part, inner) = f.path.split_once('.').unwrap_or(("", f.path));
                nested(part, inner)
            })
    });
    let known = babble::explore::NESTED_KEYS;
    for key in Object::keys(value.unchecked_ref::<Object>())
        .iter()
        .filter_map(|k| k.as_string())
    {
        if !known.contains(&key.as_str()) && babble::explore::field_of(&key).is_none() {
            let keys: Vec<&str> = known
                .iter()
                .copied()
                .chain(FIELDS.iter().map(|f| f.key))
                .collect();
            let hint = babble::explore::nearest_key(&key, keys.iter().copied())
                .map(|k| format!("did you mean `{k}`? "))
                .unwrap_or_default();
            let cut: String = key.chars().take(40).collect();
            return Err(JsError::new(&format!(
                "invalid `{cut}`: not a configuration field; {hint}the fields are {}",
                keys.join(", ")
            )));
        }
        let v = Reflect::get(&value, &JsValue::from_str(&key)).unwrap_or(JsValue::UNDEFINED);
        match babble::explore::field_of(&key).map(|f| f.kind) {
            Some(FieldKind::Choice(names)) if v.as_string().is_none_or(|s| s.len() > 64) => {
                return Err(JsError::new(&format!(
                    "invalid `{key}`: {}: give one of {}",
                    shown(&v),
                    names.join(", ")
                )));
            }
            Some(FieldKind::Count | FieldKind::Real) if v.as_f64().is_none() => {
                return Err(JsError::new(&format!(
                    "invalid `{key}`: {}: give a number",
                    shown(&v)
                )));
            }
            _ => {}
        }
        if key == "strategy" && !v.is_undefined() && !v.is_null() {
            match v.as_string() {
                Some(name) if name.len() <= 64 => {
                    name.parse::<Strategy>().map_err(js_err)?;
                }
                _ => {
                    return Err(JsError::new(&format!(
                        "invalid `strategy`: {}: give a name such as \"sagg-riac\"",
                        shown(&v)
                    )));
                }
            }
        }
    }
    let config: Config = serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(
        value,
    ))
    .map_err(|e| {
        let path = e.path().to_string();
        let inner = e.inner().to_string();
        if path == "." {
            JsError::new(&inner)
        } else {
            JsError::new(&format!("invalid `{path}`: {inner}"))
        }
    })?;
    config.validate().map_err(js_err)?;
    Ok((config, chosen))
}

/// `true` when the plain object `o` has the field `key`, neither undefined nor null.
fn gives(o: &JsValue, key: &str) -> bool {
    Reflect::get(o, &JsValue::from_str(key)).is_ok_and(|v| !v.is_undefined() && !v.is_null())
}

/// The voice of a sound (`f0` Hz in the core's range, `seconds` above 0 and
/// at most the core's longest, `sampleRate` a whole number of Hz in range, at
/// least one sample), or an error naming the bad argument.
pub(crate) fn read_voice(
    f0: &JsValue,
    seconds: &JsValue,
    sample_rate: &JsValue,
) -> Result<babble::env::Voice, JsError> {
    use babble::env::vocal::sound::{F0_RANGE_HZ, MAX_SECONDS, RATE_RANGE_HZ};
    let (lo, hi) = F0_RANGE_HZ;
    let f0 = read_real(
        f0,
        "f0",
        lo,
        hi,
        &format!("give a fundamental frequency from {lo} to {hi} Hz"),
    )?;
    let seconds = read_real(
        seconds,
        "seconds",
        f64::MIN_POSITIVE,
        MAX_SECONDS,
        &format!("give a duration above 0 and at most {MAX_SECONDS} s"),
    )?;
    let (lo, hi) = RATE_RANGE_HZ;
    let rate = read_whole(
        sample_rate,
        "sampleRate",
        f64::from(lo),
        f64::from(hi),
        &format!("give a whole number of Hz from {lo} to {hi}"),
    )? as u32;
    let voice = babble::env::Voice {
        f0_hz: f0,
        seconds,
        sample_rate: rate,
    };
    if voice.n_samples() == 0 {
        return Err(JsError::new(&format!(
            "invalid `seconds`: {seconds}: shorter than one sample at {rate} Hz"
        )));
    }
    Ok(voice)
}
