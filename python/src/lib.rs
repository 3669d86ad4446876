//! babble's Python package, `babble._babble` (re-exported by `babble/__init__.py`):
//! a thin PyO3 boundary over the core. Every rule is the core's; this crate
//! converts arguments (naming each in a `ValueError`), releases the GIL for
//! native work and adapts Python objects to the core's `Environment`.
//!
//! - [`env`]: `Arm`, `VocalTract`, `Playground` and the adapter of a Python-defined environment;
//! - [`session`]: `Session` (one `babble::experiment::Session`);
//! - [`model_babbling`]: `ModelBabbling` (Forestier et al.'s loop on the Arm-Tool-Toy environment);
//! - [`compare`]: `compare` (`babble compare`'s record) and `fields` (the core's table), `presets` (its named configurations);
//! - [`gmm`]: `Gmm` and `fit_em`;
//! - [`convert`]: arrays, configurations from dictionaries, errors.
use pyo3::prelude::*;

mod compare;
mod convert;
mod env;
mod gmm;
mod model_babbling;
mod session;

pyo3::create_exception!(
    _babble,
    EnvironmentFailed,
    pyo3::exceptions::PyRuntimeError,
    "A Python-defined environment raised in `execute`: the message names the iteration (or the evaluation) and the original exception is the `__cause__`. The failed iteration is not recorded; the session can go on."
);

#[pymodule]
fn _babble(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<env::PyEnvironment>()?;
    m.add_class::<env::PyArm>()?;
    m.add_class::<env::PyVocalTract>()?;
    m.add_class::<env::PyPlayground>()?;
    m.add_class::<session::PySession>()?;
    m.add_class::<model_babbling::PyModelBabbling>()?;
    m.add_class::<gmm::PyGmm>()?;
    m.add_function(wrap_pyfunction!(gmm::fit_em, m)?)?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    m.add_function(wrap_pyfunction!(compare::fields, m)?)?;
    m.add_function(wrap_pyfunction!(compare::presets, m)?)?;
    m.add_function(wrap_pyfunction!(compare::paired, m)?)?;
    m.add_function(wrap_pyfunction!(compare::envs, m)?)?;
    m.add("EnvironmentFailed", m.py().get_type::<EnvironmentFailed>())?;
    m.add(
        "STRATEGIES",
        babble::explore::Strategy::EVERY.map(|s| s.name()).to_vec(),
    )?;
    // The environments model babbling runs on (the core's table, `AnyEnv::ALL`,
    // the rows of `Runner::ModelBabbling`): `Session(name, …)` is a `ModelBabbling` on them.
    m.add(
        "MODEL_BABBLING_ENVS",
        babble::env::AnyEnv::names(babble::env::Runner::ModelBabbling),
    )?;
    Ok(())
}
