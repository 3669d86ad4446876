//! What crosses the boundary: arrays in and out (checked, each error naming
//! the argument), configurations from Python dictionaries and keyword fields
//! (through the core's table of fields and its unknown-key check), JSON values
//! to Python objects, and the core's errors as `ValueError`.
use babble::experiment::Chosen;
use babble::explore::{Config, FieldKind, check_keys, field_of, gives};
use numpy::{
    PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::{Map, Value};

/// A core error as a `ValueError` (its message names the field and says what to change).
pub fn value_error(e: babble::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A `ValueError` with this message.
pub fn bad(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

/// `obj` as a float64 array (a NumPy array as it is, anything else through
/// `numpy.asarray`), an error naming `name` if it is not numbers.
pub fn array<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if let Ok(a) = obj.extract::<PyReadonlyArrayDyn<'py, f64>>() {
        return Ok(a);
    }
    if obj.is_instance_of::<PyString>() || obj.is_none() {
        return Err(bad(format!(
            "`{name}` is {}: give an array of numbers",
            short_repr(obj)
        )));
    }
    let np = obj.py().import("numpy")?;
    let a = np.call_method1("asarray", (obj, "float64")).map_err(|e| {
        bad(format!(
            "`{name}` is not an array of numbers ({}): give a list or a NumPy array of floats",
            e.value(obj.py())
        ))
    })?;
    a.extract::<PyReadonlyArrayDyn<'py, f64>>()
        .map_err(|_| bad(format!("`{name}`: cannot be read as float64")))
}

/// The values of an array in row-major order: one copy when it is
/// contiguous (the usual case), else element by element.
pub fn flat(a: &PyReadonlyArrayDyn<'_, f64>) -> Vec<f64> {
    match a.as_slice() {
        Ok(s) => s.to_vec(),
        Err(_) => a.as_array().iter().copied().collect(),
    }
}

/// A short `repr` for messages (at most 60 characters).
pub fn short_repr(obj: &Bound<'_, PyAny>) -> String {
    let r = obj
        .repr()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| "an object".into());
    if r.chars().count() > 60 {
        format!("{}…", r.chars().take(60).collect::<String>())
    } else {
        r
    }
}

/// Every value finite, else an error naming `name` and the index: `[i]` for
/// a 1-D array (`cols == None`), `[row, column]` for rows of `cols` values.
pub fn check_finite(name: &str, data: &[f64], cols: Option<usize>) -> PyResult<()> {
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        let at = match cols {
            Some(c) if c > 0 => format!("[{}, {}]", i / c, i % c),
            _ => format!("[{i}]"),
        };
        return Err(bad(format!(
            "`{name}{at}` is {}: every value must be finite",
            data[i]
        )));
    }
    Ok(())
}

/// A point: a 1-D array of `len` finite numbers.
pub fn point(obj: &Bound<'_, PyAny>, name: &str, len: usize) -> PyResult<Vec<f64>> {
    let a = array(obj, name)?;
    if a.ndim() != 1 || a.len() != len {
        return Err(bad(format!(
            "`{name}` has shape {:?}: give {len} numbers (shape ({len},))",
            a.shape()
        )));
    }
    let v = flat(&a);
    check_finite(name, &v, None)?;
    Ok(v)
}

/// One point (1-D, `one == true`) or a batch of points (2-D, n × `cols`), as
/// row-major data and the number of rows; every value finite.
pub fn points(
    obj: &Bound<'_, PyAny>,
    name: &str,
    cols: usize,
) -> PyResult<(Vec<f64>, usize, bool)> {
    let a = array(obj, name)?;
    let shape = a.shape().to_vec();
    let (rows, one) = match shape.as_slice() {
        [c] if *c == cols => (1, true),
        [r, c] if *c == cols => (*r, false),
        _ => {
            return Err(bad(format!(
                "`{name}` has shape {shape:?}: give {cols} numbers (shape ({cols},)) or n rows of {cols} (shape (n, {cols}))"
            )));
        }
    };
    let v: Vec<f64> = flat(&a);
    check_finite(name, &v, (!one).then_some(cols))?;
    Ok((v, rows, one))
}

/// Row-major data as a NumPy array of shape (`rows`, `cols`), or (`cols`,) when `one`.
pub fn to_array<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    rows: usize,
    cols: usize,
    one: bool,
) -> PyResult<Bound<'py, PyAny>> {
    if one {
        return Ok(PyArray1::from_vec(py, data).into_any());
    }
    let a = PyArray1::from_vec(py, data);
    Ok(a.reshape([rows, cols])?.into_any())
}

/// Row-major data as a 2-D NumPy array.
pub fn matrix<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    rows: usize,
    cols: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    PyArray1::from_vec(py, data).reshape([rows, cols])
}

/// Row-major data as a NumPy array of any shape.
pub fn shaped<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    PyArray1::from_vec(py, data).reshape(shape)
}

/// Bounds `(low, high)` per dimension as a (d, 2) array.
pub fn bounds_array<'py>(py: Python<'py>, b: &[(f64, f64)]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = b.iter().flat_map(|&(lo, hi)| [lo, hi]).collect();
    matrix(py, flat, b.len(), 2)
}

/// A Python value of a configuration as JSON: dictionaries with string keys,
/// lists and tuples, strings, booleans, whole numbers, finite floats, `None`.
/// `path` names the value in errors.
pub fn to_json(obj: &Bound<'_, PyAny>, path: &str, depth: usize) -> PyResult<Value> {
    if depth > 6 {
        return Err(bad(format!(
            "`{path}` is nested too deeply (a cycle?): a configuration has two levels"
        )));
    }
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if obj.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(obj.extract::<bool>()?));
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(Value::String(obj.extract::<String>()?));
    }
    if obj.is_instance_of::<PyInt>() {
        return match obj.extract::<i64>() {
            Ok(v) => Ok(Value::from(v)),
            Err(_) => match obj.extract::<u64>() {
                Ok(v) => Ok(Value::from(v)),
                Err(_) => Err(bad(format!("`{path}` is {}: too large", short_repr(obj)))),
            },
        };
    }
    if obj.is_instance_of::<PyFloat>() {
        return finite(obj.extract::<f64>()?, path);
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut m = Map::new();
        for (k, v) in d.iter() {
            let Ok(key) = k.extract::<String>() else {
                return Err(bad(format!(
                    "`{path}` has the key {}: the keys of a configuration are strings",
                    short_repr(&k)
                )));
            };
            let p = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            let val = to_json(&v, &p, depth + 1)?;
            m.insert(key, val);
        }
        return Ok(Value::Object(m));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            out.push(to_json(&v?, &format!("{path}[{i}]"), depth + 1)?);
        }
        return Ok(Value::Array(out));
    }
    // NumPy arrays and scalars: as the Python lists and numbers of their `tolist`.
    if obj.hasattr("tolist")? {
        if let Ok(plain) = obj.call_method0("tolist") {
            if !plain.hasattr("tolist")? {
                return to_json(&plain, path, depth + 1);
            }
        }
    }
    // Other numbers: whole ones (`__index__`) as counts, the rest as floats.
    if obj.hasattr("__index__")? {
        if let Ok(i) = obj
            .call_method0("__index__")
            .and_then(|i| i.extract::<i64>())
        {
            return Ok(Value::from(i));
        }
    }
    if obj.hasattr("__float__")? {
        if let Ok(v) = obj
            .call_method0("__float__")
            .and_then(|f| f.extract::<f64>())
        {
            return finite(v, path);
        }
    }
    Err(bad(format!(
        "`{path}` is {}: give a number, a name, a list or a dictionary of fields",
        short_repr(obj)
    )))
}

fn finite(v: f64, path: &str) -> PyResult<Value> {
    serde_json::Number::from_f64(v)
        .map(Value::Number)
        .ok_or_else(|| bad(format!("`{path}` is {v}: give a finite number")))
}

/// A JSON value as a Python object (dictionaries, lists, floats, ints, strings).
pub fn from_json<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(from_json(py, x)?)?;
            }
            l.into_any()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, from_json(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// What a configuration given from Python says: the configuration and
/// whether it chose `planned_updates` (otherwise α is planned over the run's updates).
pub struct GivenConfig {
    /// The configuration (not yet planned for the run's length, not validated).
    pub config: Config,
    /// `true` if the dictionary or a keyword set `planned_updates`.
    pub planned_updates: bool,
    /// The fields with an environment's own default the dictionary or a keyword gave.
    pub chosen: Chosen,
}

/// The configuration of `config` (a dictionary in the JSON's form: nested,
/// flat keys of the core's table of fields, or both; `None` = the defaults)
/// with the keyword `fields` over it (flat keys, `choice_space`), as the
/// command line reads `--config FILE` and its flags: unknown keys are refused
/// with the core's "did you mean" hint, values by the core's deserialiser and
/// [`Config::set`].
pub fn config_of(
    config: Option<&Bound<'_, PyAny>>,
    fields: Option<&Bound<'_, PyDict>>,
) -> PyResult<GivenConfig> {
    let mut planned = false;
    let mut chosen = Chosen::default();
    let mut c = match config {
        None => Config::default(),
        Some(obj) if obj.is_none() => Config::default(),
        Some(obj) => {
            let Value::Object(mut object) = to_json(obj, "config", 0)? else {
                return Err(bad(format!(
                    "`config` is {}: give a dictionary of configuration fields",
                    short_repr(obj)
                )));
            };
            check_keys(&object, "config").map_err(bad)?;
            if object.get("strategy").is_some_and(Value::is_null) {
                object.remove("strategy");
            }
            let nested = |part: &str, key: &str| {
                object
                    .get(part)
                    .and_then(Value::as_object)
                    .is_some_and(|s| s.contains_key(key))
            };
            planned =
                object.contains_key("planned_updates") || nested("sensorimotor", "planned_updates");
            chosen = Chosen::by(|key| gives(&object, key));
            serde_path_to_error::deserialize::<_, Config>(Value::Object(object)).map_err(|e| {
                let at = e.path().to_string();
                let inner = e.inner().to_string();
                if at == "." {
                    bad(inner)
                } else {
                    bad(format!("`config.{at}`: {inner}"))
                }
            })?
        }
    };
    if let Some(fields) = fields {
        // A preset first, over `config`: the other keywords override it.
        if let Some(v) = fields.get_item("preset")? {
            let name: String = v.extract().map_err(|_| {
                bad(format!(
                    "`preset` is {}: give a preset's name such as \"paper\"",
                    short_repr(&v)
                ))
            })?;
            c.apply_preset(&name).map_err(value_error)?;
        }
        for (k, v) in fields.iter() {
            let key: String = k.extract()?;
            if key == "preset" {
                continue;
            }
            set_field(&mut c, &key, &v)?;
            planned |= key == "planned_updates";
            chosen = chosen.or(Chosen::by(|k| k == key));
        }
    }
    Ok(GivenConfig {
        config: c,
        planned_updates: planned,
        chosen,
    })
}

/// Sets one keyword field: a flat key of the core's table, `strategy` or
/// `choice_space`; an unknown key is the core's error with its hint.
pub fn set_field(c: &mut Config, key: &str, v: &Bound<'_, PyAny>) -> PyResult<()> {
    match key {
        "strategy" => {
            let name: String = v.extract().map_err(|_| {
                bad(format!(
                    "`strategy` is {}: give a name such as \"sagg-riac\"",
                    short_repr(v)
                ))
            })?;
            c.strategy = name.parse().map_err(value_error)?;
        }
        "choice_space" => {
            c.choice_space = if v.is_none() {
                None
            } else {
                Some(v.extract::<Vec<usize>>().map_err(|_| {
                    bad(format!(
                        "`choice_space` is {}: give a list of dimensions of M × S (motor first), e.g. [0, 8]",
                        short_repr(v)
                    ))
                })?)
            };
        }
        _ => match field_of(key).map(|f| f.kind) {
            None => {
                // The core's error, with its "did you mean".
                c.set(key, 0.0).map_err(value_error)?;
            }
            Some(FieldKind::Choice(names)) => {
                let name: String = v.extract().map_err(|_| {
                    bad(format!(
                        "`{key}` is {}: give one of {}",
                        short_repr(v),
                        names.join(", ")
                    ))
                })?;
                c.set_choice(key, &name).map_err(value_error)?;
            }
            Some(FieldKind::Count | FieldKind::Real) => {
                if v.is_instance_of::<PyBool>() || v.is_instance_of::<PyString>() {
                    return Err(bad(format!("`{key}` is {}: give a number", short_repr(v))));
                }
                let x: f64 = v
                    .extract()
                    .map_err(|_| bad(format!("`{key}` is {}: give a number", short_repr(v))))?;
                c.set(key, x).map_err(value_error)?;
            }
        },
    }
    Ok(())
}
