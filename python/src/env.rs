//! The environments: the core's arm, vocal tract and playground as Python classes
//! (`execute` on one command or on an (n, d) array, looped in Rust without the
//! GIL), and [`PyEnv`], the adapter that lets any Python object with
//! `motor_bounds`, `sensory_bounds` and `execute(m) -> s` drive a session
//! through the core's `Environment` trait.
use std::sync::Mutex;

use babble::Prng;
use babble::env::{
    Acoustic, AnyEnv, Arm, ArmConfig, Environment, Playground, PlaygroundConfig, VocalConfig,
    VocalTract, Voice,
};
use babble::explore::PlaygroundOptions;
use numpy::{PyArray1, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

use crate::convert::{bad, bounds_array, flat, point, points, short_repr, to_array, value_error};

/// Runs `f` on each row of `data` (`rows` × `md`), writing `sd` values per row,
/// without the GIL.
fn each_row(
    py: Python<'_>,
    data: &[f64],
    rows: usize,
    md: usize,
    sd: usize,
    f: impl Fn(&[f64], &mut [f64]) + Send + Sync,
) -> Vec<f64> {
    let mut out = vec![0.0; rows * sd];
    py.detach(|| {
        for (m, s) in data.chunks_exact(md).zip(out.chunks_exact_mut(sd)) {
            f(m, s);
        }
    });
    out
}

/// `s = f(m)` without noise (the core's `Environment::execute`) of one
/// command (shape (motor_dim,)) or of each row of an (n, motor_dim) array
/// (shape (n, sensory_dim)): every class's `execute`.
fn execute_rows<'py, E: Environment + Sync>(
    py: Python<'py>,
    env: &E,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (md, sd) = (env.motor_dim(), env.sensory_dim());
    let (data, rows, one) = points(m, "m", md)?;
    let out = each_row(py, &data, rows, md, sd, |m, s| env.execute(m, s, None));
    to_array(py, out, rows, sd, one)
}

/// What every environment class of the core has (`babble.Environment`, the base
/// of `Arm`, `VocalTract` and `Playground`): its name, its outcome of commands
/// and its bounds, through the core's `AnyEnv`. Per class, `execute` gives the
/// arm's hand position (2 values), the vocal tract's normalised (F1, F2), the
/// playground's hand, toy (carried to the hand or at its start), random-walking
/// ball where it is (it steps only in a session, with the explorer's noise) and
/// still ball (8 values); its motor bounds are the arm's joint ranges in radians
/// (the playground's too) and the vocal tract's articulatory parameters in
/// [−1, 1]; its sensory bounds the box goals are drawn from.
#[pyclass(name = "Environment", module = "babble", frozen, subclass)]
pub struct PyEnvironment {
    pub env: AnyEnv,
}

#[pymethods]
impl PyEnvironment {
    /// `s = f(m)` without noise, of one command `m` (shape (motor_dim,)) or of
    /// each row of an (n, motor_dim) array (shape (n, sensory_dim)); commands
    /// are clamped into the motor bounds.
    fn execute<'py>(&self, py: Python<'py>, m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        execute_rows(py, &self.env, m)
    }

    /// (motor_dim, 2): each motor dimension's (low, high).
    #[getter]
    fn motor_bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(bounds_array(py, self.env.motor_bounds())?.into_any())
    }

    /// (sensory_dim, 2): the box of S goals are drawn from.
    #[getter]
    fn sensory_bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(bounds_array(py, self.env.sensory_bounds())?.into_any())
    }

    /// Its name in the core's table (`babble.envs()`): `arm`, `vocal` or `playground`.
    #[getter]
    fn name(&self) -> &'static str {
        self.env.name()
    }
}

/// The base of an environment class holding `env`, and the class itself.
fn with_base<T: pyo3::PyClass<BaseType = PyEnvironment>>(
    env: impl Into<AnyEnv>,
    class: T,
) -> PyClassInitializer<T> {
    PyClassInitializer::from(PyEnvironment { env: env.into() }).add_subclass(class)
}

/// The 7-DoF planar arm of the paper's Experiment 1 (`babble::env::Arm`):
/// joint angles (radians, clamped into ±`joint_range`) → hand position.
#[pyclass(name = "Arm", module = "babble", frozen, extends = PyEnvironment)]
pub struct PyArm {
    pub arm: Arm,
}

#[pymethods]
impl PyArm {
    /// The arm of Experiment 1; every argument defaults to the core's
    /// `ArmConfig::default()` (`defaults()`).
    #[new]
    #[pyo3(signature = (n_joints = ArmConfig::default().n_joints, length_ratio = ArmConfig::default().length_ratio, joint_range = ArmConfig::default().joint_range, noise_sd = ArmConfig::default().noise_sd))]
    fn new(
        n_joints: usize,
        length_ratio: f64,
        joint_range: f64,
        noise_sd: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        let arm = Arm::new(ArmConfig {
            n_joints,
            length_ratio,
            joint_range,
            noise_sd,
        })
        .map_err(value_error)?;
        Ok(with_base(arm.clone(), PyArm { arm }))
    }

    /// The arguments' defaults, the core's (the paper's arm: 7 joints, each
    /// segment 2/3 of the one before, joints in [−π/3, π/3], sensory noise sd 0.02).
    #[staticmethod]
    fn defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        defaults_of(py, serde_json::to_value(ArmConfig::default()))
    }

    /// The joint positions of one command (base first, hand last): an
    /// (n_joints + 1, 2) array; the angles must lie in the joint range.
    fn forward<'py>(&self, py: Python<'py>, m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = point(m, "m", self.arm.motor_dim())?;
        let joints = self.arm.try_forward(&m).map_err(value_error)?;
        let n = joints.len();
        to_array(
            py,
            joints.iter().flat_map(|p| [p.x, p.y]).collect(),
            n,
            2,
            false,
        )
    }

    /// The segment lengths (they sum to 1).
    #[getter]
    fn lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.arm.lengths())
    }

    #[getter]
    fn n_joints(&self) -> usize {
        self.arm.config().n_joints
    }

    #[getter]
    fn length_ratio(&self) -> f64 {
        self.arm.config().length_ratio
    }

    #[getter]
    fn joint_range(&self) -> f64 {
        self.arm.config().joint_range
    }

    #[getter]
    fn noise_sd(&self) -> f64 {
        self.arm.config().noise_sd
    }

    fn __repr__(&self) -> String {
        let c = self.arm.config();
        format!(
            "Arm(n_joints={}, length_ratio={}, joint_range={}, noise_sd={})",
            c.n_joints, c.length_ratio, c.joint_range, c.noise_sd
        )
    }
}

/// A configuration's fields as a dict (an environment's `defaults()`: its
/// fields are its constructor's arguments).
fn defaults_of<'py>(
    py: Python<'py>,
    value: serde_json::Result<serde_json::Value>,
) -> PyResult<Bound<'py, PyAny>> {
    crate::convert::from_json(py, &value.map_err(|e| bad(e.to_string()))?)
}

fn acoustic_of(name: &str) -> PyResult<Acoustic> {
    match name {
        "full" => Ok(Acoustic::Full),
        "radiation" => Ok(Acoustic::Radiation),
        "ideal" => Ok(Acoustic::Ideal),
        other => Err(bad(format!(
            "`acoustic` is {other:?}: use \"full\", \"radiation\" or \"ideal\""
        ))),
    }
}

fn acoustic_name(a: Acoustic) -> &'static str {
    match a {
        Acoustic::Full => "full",
        Acoustic::Radiation => "radiation",
        Acoustic::Ideal => "ideal",
    }
}

/// The articulatory vocal tract of the paper's Experiment 2
/// (`babble::env::VocalTract`): 7 articulatory parameters in [−1, 1] →
/// normalised formants `s = [(F1 − 500)/300, (F2 − 1600)/900]`.
#[pyclass(name = "VocalTract", module = "babble", frozen, extends = PyEnvironment)]
pub struct PyVocalTract {
    pub vt: VocalTract,
}

#[pymethods]
impl PyVocalTract {
    /// The vocal tract of Experiment 2; every argument defaults to the core's
    /// `VocalConfig::default()` (`defaults()`).
    #[new]
    #[pyo3(signature = (n_sections = VocalConfig::default().n_sections, noise_sd = VocalConfig::default().noise_sd, acoustic = acoustic_name(VocalConfig::default().acoustic)))]
    fn new(n_sections: usize, noise_sd: f64, acoustic: &str) -> PyResult<PyClassInitializer<Self>> {
        let vt = VocalTract::new(VocalConfig {
            n_sections,
            noise_sd,
            acoustic: acoustic_of(acoustic)?,
        })
        .map_err(value_error)?;
        Ok(with_base(vt.clone(), PyVocalTract { vt }))
    }

    /// The arguments' defaults, the core's.
    #[staticmethod]
    fn defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = VocalConfig::default();
        let d = defaults_of(py, serde_json::to_value(c))?;
        d.set_item("acoustic", acoustic_name(c.acoustic))?;
        Ok(d)
    }

    /// F1, F2, F3 in Hz of one articulation (shape (3,)) or of each row of an
    /// (n, 7) array (shape (n, 3)).
    fn formants<'py>(&self, py: Python<'py>, m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (data, rows, one) = points(m, "m", 7)?;
        let vt = &self.vt;
        let out = each_row(py, &data, rows, 7, 3, |m, f| {
            f.copy_from_slice(&vt.formants_hz(m))
        });
        to_array(py, out, rows, 3, one)
    }

    /// The sound of one articulation voiced at `f0` Hz for `seconds` at `rate`
    /// samples per second: a float32 array in [−1, 1] (`VocalTract::sound`).
    #[pyo3(signature = (m, f0 = 120.0, seconds = 0.5, rate = 16000))]
    fn sound<'py>(
        &self,
        py: Python<'py>,
        m: &Bound<'py, PyAny>,
        f0: f64,
        seconds: f64,
        rate: u32,
    ) -> PyResult<Bound<'py, PyArray1<f32>>> {
        let m = point(m, "m", 7)?;
        let voice = Voice {
            f0_hz: f0,
            seconds,
            sample_rate: rate,
        };
        voice.validate().map_err(value_error)?;
        let vt = &self.vt;
        let samples = py.detach(|| vt.sound(&m, &voice)).map_err(value_error)?;
        Ok(PyArray1::from_vec(py, samples))
    }

    #[getter]
    fn n_sections(&self) -> usize {
        self.vt.config().n_sections
    }

    #[getter]
    fn noise_sd(&self) -> f64 {
        self.vt.config().noise_sd
    }

    #[getter]
    fn acoustic(&self) -> &'static str {
        acoustic_name(self.vt.config().acoustic)
    }

    /// `[F1, F2]` (Hz) of normalised formants `s` (the inverse of the map `execute` applies).
    #[staticmethod]
    fn denormalise(s1: f64, s2: f64) -> (f64, f64) {
        let [f1, f2] = VocalTract::denormalise(s1, s2);
        (f1, f2)
    }

    fn __repr__(&self) -> String {
        let c = self.vt.config();
        format!(
            "VocalTract(n_sections={}, noise_sd={}, acoustic={:?})",
            c.n_sections,
            c.noise_sd,
            acoustic_name(c.acoustic)
        )
    }
}

/// The playground (`babble::env::Playground`; not in the paper, docs/modules.md):
/// the arm, a toy the hand carries when one of its postures on the way from the
/// rest posture to `m` passes within `toy_radius` of the toy's start
/// (`toy_x`, `toy_y`), a ball that random-walks at every command and one that
/// stays still; s = (hand, toy, distractor 1, distractor 2), 8 numbers.
#[pyclass(name = "Playground", module = "babble", frozen, extends = PyEnvironment)]
pub struct PyPlayground {
    pub playground: Playground,
}

#[pymethods]
impl PyPlayground {
    /// The documented playground with the toy given (the configuration keys
    /// `toy_radius`, `toy_x`, `toy_y`; checked by the core).
    /// (Every argument defaults to the core's `PlaygroundOptions::default()`, `defaults()`.)
    #[new]
    #[pyo3(signature = (toy_radius = PlaygroundOptions::default().toy_radius, toy_x = PlaygroundOptions::default().toy_x, toy_y = PlaygroundOptions::default().toy_y))]
    fn new(toy_radius: f64, toy_x: f64, toy_y: f64) -> PyResult<PyClassInitializer<Self>> {
        let options = PlaygroundOptions {
            toy_radius,
            toy_x,
            toy_y,
        };
        let playground =
            Playground::new(options.apply(PlaygroundConfig::default())).map_err(value_error)?;
        Ok(with_base(playground.clone(), PyPlayground { playground }))
    }

    /// The arguments' defaults, the core's.
    #[staticmethod]
    fn defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        defaults_of(py, serde_json::to_value(PlaygroundOptions::default()))
    }

    /// Whether each command carries the toy: a bool for one command, a bool
    /// array for an (n, n_joints) array.
    fn carries<'py>(&self, py: Python<'py>, m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let md = self.playground.motor_dim();
        let (data, _, one) = points(m, "m", md)?;
        let p = &self.playground;
        let out: Vec<bool> =
            py.detach(|| data.chunks_exact(md).map(|m| p.hand_and_toy(m).2).collect());
        if one {
            return Ok(out[0].into_pyobject(py)?.to_owned().into_any());
        }
        Ok(PyArray1::from_vec(py, out).into_any())
    }

    /// The modules of S: a list of dicts with `name`, `dims` (indices into s)
    /// and `controllable` (the hand and the toy).
    #[getter]
    fn modules<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for m in self.playground.modules() {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("name", m.name)?;
            d.set_item("dims", m.dims)?;
            d.set_item("controllable", m.controllable)?;
            out.append(d)?;
        }
        Ok(out)
    }

    #[getter]
    fn toy_radius(&self) -> f64 {
        self.playground.config().toy_radius
    }

    #[getter]
    fn toy_x(&self) -> f64 {
        self.playground.config().toy[0]
    }

    #[getter]
    fn toy_y(&self) -> f64 {
        self.playground.config().toy[1]
    }

    fn __repr__(&self) -> String {
        let c = self.playground.config();
        format!(
            "Playground(toy_radius={}, toy_x={}, toy_y={})",
            c.toy_radius, c.toy[0], c.toy[1]
        )
    }
}

/// Why a Python-defined environment's `execute` failed (kept by the adapter
/// until the session reports it).
pub enum Failure {
    /// It raised this exception.
    Raised(PyErr),
    /// It returned something that is not `sensory_dim` finite numbers.
    Bad(String),
}

/// A Python object as an environment of the core: `motor_bounds` and
/// `sensory_bounds` (read once, (d, 2) arrays or lists of pairs) and
/// `execute(m) -> s`, called with a fresh float64 array of the motor
/// dimension and expected to return the sensory dimension's finite numbers.
///
/// The core's `Environment::execute` cannot fail, so the adapter implements
/// `try_execute`: on an exception or a bad `s` it keeps the [`Failure`] and
/// returns an error, which stops the explorer's iteration before anything of
/// it is recorded; the session then takes the failure back
/// ([`take_failure`](Self::take_failure)) and raises it. The noise generator the
/// explorer hands to `execute` is not passed on: a Python environment draws
/// its own noise, if any.
pub struct PyEnv {
    pub object: Py<PyAny>,
    execute: Py<PyAny>,
    motor: Vec<(f64, f64)>,
    sensory: Vec<(f64, f64)>,
    failure: Mutex<Option<Failure>>,
}

fn read_bounds(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<(f64, f64)>> {
    let mut v = obj
        .getattr(name)
        .map_err(|_| bad(format!("the environment has no `{name}`: give it a (d, 2) array of (low, high) per dimension, with `execute(m) -> s`")))?;
    if v.is_callable() {
        v = v.call0()?;
    }
    let a = crate::convert::array(&v, name)?;
    let shape = a.shape().to_vec();
    if shape.len() != 2 || shape[1] != 2 || shape[0] == 0 {
        return Err(bad(format!(
            "the environment's `{name}` has shape {shape:?}: give a (d, 2) array, one (low, high) per dimension"
        )));
    }
    let values: Vec<f64> = flat(&a);
    let pairs: Vec<(f64, f64)> = values.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    for (i, &(lo, hi)) in pairs.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(bad(format!(
                "the environment's `{name}[{i}]` is ({lo}, {hi}): give finite low < high"
            )));
        }
    }
    Ok(pairs)
}

impl PyEnv {
    /// The adapter of `obj`; an error names what is missing or malformed.
    pub fn new(obj: &Bound<'_, PyAny>) -> PyResult<Self> {
        let motor = read_bounds(obj, "motor_bounds")?;
        let sensory = read_bounds(obj, "sensory_bounds")?;
        let execute = obj.getattr("execute").map_err(|_| {
            bad(format!(
                "{} has no `execute`: an environment needs `motor_bounds`, `sensory_bounds` and `execute(m) -> s`",
                short_repr(obj)
            ))
        })?;
        if !execute.is_callable() {
            return Err(bad(
                "the environment's `execute` is not callable: define `execute(self, m)` returning s",
            ));
        }
        Ok(PyEnv {
            object: obj.clone().unbind(),
            execute: execute.unbind(),
            motor,
            sensory,
            failure: Mutex::new(None),
        })
    }

    /// The failure kept by the last failed `execute` (and forgets it).
    pub fn take_failure(&self) -> Option<Failure> {
        self.failure.lock().ok().and_then(|mut f| f.take())
    }

    fn fail(&self, f: Failure) -> babble::Error {
        if let Ok(mut slot) = self.failure.lock() {
            *slot = Some(f);
        }
        babble::Error::InvalidData("the Python environment's execute failed".into())
    }

    fn call(&self, py: Python<'_>, m: &[f64], s: &mut [f64]) -> Result<(), Failure> {
        let arg = PyArray1::from_slice(py, m);
        let out = self
            .execute
            .bind(py)
            .call1((arg,))
            .map_err(Failure::Raised)?;
        let sd = s.len();
        if let Ok(a) = out.extract::<PyReadonlyArray1<'_, f64>>() {
            if a.len() == sd {
                match a.as_slice() {
                    Ok(v) => s.copy_from_slice(v),
                    Err(_) => {
                        for (o, v) in s.iter_mut().zip(a.as_array().iter()) {
                            *o = *v;
                        }
                    }
                }
            } else {
                return Err(Failure::Bad(format!(
                    "returned {} values: give the {sd} values of s (the length of sensory_bounds)",
                    a.len()
                )));
            }
        } else if out.is_instance_of::<PyList>() || out.is_instance_of::<PyTuple>() {
            // A list or a tuple of numbers, read as it is (no NumPy call).
            let n = out.len().unwrap_or(0);
            if n != sd {
                return Err(Failure::Bad(format!(
                    "returned {n} values: give the {sd} values of s (the length of sensory_bounds)"
                )));
            }
            for (i, o) in s.iter_mut().enumerate() {
                let v = out
                    .get_item(i)
                    .and_then(|v| v.extract::<f64>())
                    .map_err(|_| {
                        Failure::Bad(format!(
                            "returned {}: s[{i}] is not a number; give s as {sd} numbers",
                            short_repr(&out)
                        ))
                    })?;
                *o = v;
            }
        } else {
            let a = crate::convert::array(&out, "s").map_err(|_| {
                Failure::Bad(format!(
                    "returned {}: give s as {sd} numbers (a list or a NumPy array)",
                    short_repr(&out)
                ))
            })?;
            if a.ndim() != 1 || a.len() != sd {
                return Err(Failure::Bad(format!(
                    "returned shape {:?}: give the {sd} values of s (the length of sensory_bounds)",
                    a.shape()
                )));
            }
            s.copy_from_slice(&flat(&a));
        }
        if let Some(i) = s.iter().position(|v| !v.is_finite()) {
            return Err(Failure::Bad(format!(
                "returned s[{i}] = {}: every value of s must be finite",
                s[i]
            )));
        }
        Ok(())
    }
}

impl Environment for PyEnv {
    fn motor_dim(&self) -> usize {
        self.motor.len()
    }
    fn sensory_dim(&self) -> usize {
        self.sensory.len()
    }
    fn motor_bounds(&self) -> &[(f64, f64)] {
        &self.motor
    }
    fn sensory_bounds(&self) -> &[(f64, f64)] {
        &self.sensory
    }
    fn execute(&self, m: &[f64], s: &mut [f64], noise: Option<&mut Prng>) {
        if self.try_execute(m, s, noise).is_err() {
            s.fill(f64::NAN);
        }
    }
    fn try_execute(
        &self,
        m: &[f64],
        s: &mut [f64],
        _noise: Option<&mut Prng>,
    ) -> Result<(), babble::Error> {
        Python::attach(|py| self.call(py, m, s)).map_err(|f| self.fail(f))
    }
}
