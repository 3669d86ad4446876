//! One iteration of a run as a row of its trace: the one type that `babble run
//! --trace` writes (a JSON line per row) and the Python package's
//! `Session.trace()` gathers into columns.
use alloc::vec::Vec;

use crate::Error;
use crate::env::Environment;

use super::Session;

/// What one iteration of Algorithm 1 did, with the sensorimotor updates made
/// before it. The fields are in the order of the trace's JSON keys
/// (alphabetical, as `--trace` has always written them).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TraceRow {
    /// c = exp(−‖S((x, y)) − s‖₂); `None` (JSON `null`) while bootstrapping.
    pub competence: Option<f64>,
    /// The iteration, 0-based.
    pub iteration: usize,
    /// The executed motor command m (line 5).
    pub m: Vec<f64>,
    /// A modular strategy's module of the goal, by name; absent otherwise.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub module: Option<alloc::string::String>,
    /// The observed s = exec(m) (line 6).
    pub s: Vec<f64>,
    /// The sensorimotor updates done before this iteration.
    pub update: usize,
    /// The chosen x ∈ X (line 3): the goal, or the motor command of a motor strategy.
    pub x: Vec<f64>,
    /// The inferred y ∈ Y (line 4).
    pub y: Vec<f64>,
}

impl<E: Environment> Session<E> {
    /// Runs one iteration (and the evaluation it makes due, as
    /// [`step`](Self::step)) and returns its row of the trace.
    pub fn step_traced(&mut self) -> Result<TraceRow, Error> {
        let update = self.explorer().updates();
        self.step(1)?;
        let ex = self.explorer();
        let st = ex.last().expect("an iteration was made");
        let module = st
            .module
            .and_then(|k| ex.modules().map(|m| m.name(k).into()));
        Ok(TraceRow {
            competence: st.competence,
            iteration: st.iteration,
            m: st.m.clone(),
            module,
            s: st.s.clone(),
            update,
            x: st.x.clone(),
            y: st.y.clone(),
        })
    }
}
