//! What the page's displays read from a run: bounds and axes, the reached
//! points and their density, the reachable area, the interest heatmap and Fig.
//! 2's panel, the mixture's ellipses, the arm's joints, the last articulation,
//! the inferred motor command and the vocal tract's area function.
use babble::env::{AnyEnv, Environment};
use babble::eval::raster;
use js_sys::{Float32Array, Float64Array, Uint8ClampedArray};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::input::read_point;
use super::{
    Axis, DISPLAY_PADDING, INTEREST_BINS, INTEREST_SIGMA, Lab, REACHABLE_CELLS, js_err, to_js,
};

#[wasm_bindgen]
impl Lab {
    /// The sensory bounds `[lo₀, hi₀, lo₁, hi₁]`.
    #[wasm_bindgen(js_name = sensoryBounds)]
    pub fn sensory_bounds(&self) -> Float64Array {
        let b: Vec<f64> = self
            .session
            .explorer()
            .env()
            .sensory_bounds()
            .iter()
            .flat_map(|&(l, h)| [l, h])
            .collect();
        Float64Array::from(b.as_slice())
    }

    /// The bounds of the displayed part of S, `[lo₀, hi₀, lo₁, hi₁]`: the sensory
    /// bounds widened by 8 % on each side; the density and reachable layers
    /// cover exactly this rectangle (the interest layer covers the sensory bounds).
    #[wasm_bindgen(js_name = displayBounds)]
    pub fn display_bounds(&self) -> Float64Array {
        let b: Vec<f64> = raster::padded(
            self.session.explorer().env().sensory_bounds(),
            DISPLAY_PADDING,
        )
        .iter()
        .flat_map(|&(l, h)| [l, h])
        .collect();
        Float64Array::from(b.as_slice())
    }

    /// The display axes of the sensory dimensions: `[{label, unit, center,
    /// scale}, …]` with displayed value = `center + scale · s` (formants in Hz
    /// for the vocal tract; the hand's coordinates for the arm).
    #[wasm_bindgen(js_name = sensoryAxes)]
    pub fn sensory_axes(&self) -> Result<JsValue, JsError> {
        let axes: Vec<Axis> = self
            .session
            .explorer()
            .env()
            .sensory_axes()
            .into_iter()
            .map(|a| Axis {
                label: a.name,
                unit: a.unit,
                center: a.center,
                scale: a.scale,
            })
            .collect();
        to_js(&axes)
    }

    /// The goals of the evaluation (the paper's test set: one goal drawn in each
    /// of the reachable cells, as `babble run` draws them), row-major in S (2 per
    /// goal): the points the learning curve's error is measured at.
    #[wasm_bindgen(js_name = testGoals)]
    pub fn test_goals(&self) -> Float64Array {
        Float64Array::from(self.data.sets.test().goals.as_slice())
    }

    /// All sensory points reached so far, row-major (2 per point).
    pub fn reached(&self) -> Float64Array {
        Float64Array::from(self.session.explorer().reached())
    }

    /// The reached-point density as RGBA, [`Lab::density_width`] ×
    /// [`Lab::density_height`] cells over [`Lab::display_bounds`], row 0 at the top
    /// (s₀ to the right, s₁ upwards).
    #[wasm_bindgen(js_name = densityRgba)]
    pub fn density_rgba(&self) -> Uint8ClampedArray {
        Uint8ClampedArray::from(self.density.rgba().as_slice())
    }

    /// The density layer's width in cells.
    #[wasm_bindgen(js_name = densityWidth)]
    pub fn density_width(&self) -> u32 {
        self.density.width() as u32
    }

    /// The density layer's height in cells.
    #[wasm_bindgen(js_name = densityHeight)]
    pub fn density_height(&self) -> u32 {
        self.density.height() as u32
    }

    /// The reachable area (estimated from 100,000 uniform motor commands, as
    /// Fig. 1) as RGBA: faint fill and outline, [`Lab::reachable_width`]² cells,
    /// the density layer's orientation.
    #[wasm_bindgen(js_name = reachableRgba)]
    pub fn reachable_rgba(&self) -> Uint8ClampedArray {
        Uint8ClampedArray::from(self.data.region.as_slice())
    }

    /// The reachable layer's cells per side.
    #[wasm_bindgen(js_name = reachableWidth)]
    pub fn reachable_width(&self) -> u32 {
        REACHABLE_CELLS as u32
    }

    fn interest_histogram(&self) -> Result<Option<babble::eval::Histogram2>, JsError> {
        let sd = self.session.explorer().env().sensory_dim();
        let md = self.session.explorer().env().motor_dim();
        // Fig. 2 shows goals: only when the choice space is S.
        let dims = self.session.explorer().choice_dims();
        if sd != 2 || dims.len() != 2 || dims[0] != md || dims[1] != md + 1 {
            return Ok(None);
        }
        let b = self.session.explorer().env().sensory_bounds();
        babble::eval::interest_histogram(
            &self.session.explorer().window_points(),
            2,
            [0, 1],
            [b[0], b[1]],
            INTEREST_BINS,
            INTEREST_SIGMA,
        )
        .map(Some)
        .map_err(js_err)
    }

    /// The interest distribution over the goals, live: the histogram of the
    /// goals chosen in the interest window (the last `im_step` updates' goals,
    /// which the interest model learns from), binned and smoothed as Fig. 2's
    /// panel (100 bins per dimension, Gaussian filter σ = 5 bins), summing to
    /// 1; `values[j·100 + i]`, i along s₀, j along s₁ (upwards). Empty when
    /// the choice space is not S. Fig. 2's own panels, the goals of each window
    /// of 100 updates, are [`Lab::fig2_rgba`].
    #[wasm_bindgen(js_name = interestHeatmap)]
    pub fn interest_heatmap(&self) -> Result<Float32Array, JsError> {
        Ok(match self.interest_histogram()? {
            Some(h) => Float32Array::from(
                h.values
                    .iter()
                    .map(|&v| v as f32)
                    .collect::<Vec<_>>()
                    .as_slice(),
            ),
            None => Float32Array::new_with_length(0),
        })
    }

    /// The interest heatmap as RGBA (heat colours scaled by the maximum), 100 ×
    /// 100 cells, row 0 at the top; empty when the choice space is not S.
    #[wasm_bindgen(js_name = interestRgba)]
    pub fn interest_rgba(&self) -> Result<Uint8ClampedArray, JsError> {
        Ok(match self.interest_histogram()? {
            Some(h) => Uint8ClampedArray::from(raster::histogram_rgba(&h).as_slice()),
            None => Uint8ClampedArray::new_with_length(0),
        })
    }

    /// The updates of the current Fig. 2 window, `[from, to]`: its panel
    /// ([`Lab::fig2_rgba`]) holds the goals chosen on the way from update
    /// `from` to update `to` (so far: read right after update `to`, the whole
    /// window); empty when the choice space is not S.
    #[wasm_bindgen(js_name = fig2Span)]
    pub fn fig2_span(&self) -> Float64Array {
        match self.session.goal_window() {
            Some(w) => {
                let (from, to) = w.span();
                Float64Array::from([from as f64, to as f64].as_slice())
            }
            None => Float64Array::new_with_length(0),
        }
    }

    /// Fig. 2's panel of the current window as RGBA (the core's
    /// [`GoalWindow`](babble::eval::GoalWindow): the histogram of the goals
    /// chosen in the window's updates, 100 bins per dimension, σ = 5 bins;
    /// heat colours scaled by the maximum), [`Lab::interest_width`] ×
    /// [`Lab::interest_height`] cells, row 0 at the top; empty when the choice
    /// space is not S.
    #[wasm_bindgen(js_name = fig2Rgba)]
    pub fn fig2_rgba(&self) -> Uint8ClampedArray {
        match self.session.goal_window() {
            Some(w) => Uint8ClampedArray::from(raster::histogram_rgba(&w.histogram()).as_slice()),
            None => Uint8ClampedArray::new_with_length(0),
        }
    }

    /// The interest layer's width in cells.
    #[wasm_bindgen(js_name = interestWidth)]
    pub fn interest_width(&self) -> u32 {
        INTEREST_BINS as u32
    }

    /// The interest layer's height in cells.
    #[wasm_bindgen(js_name = interestHeight)]
    pub fn interest_height(&self) -> u32 {
        INTEREST_BINS as u32
    }

    /// The sensorimotor mixture's components projected on S at 1 σ (Fig. 5):
    /// `[cx, cy, semi-axis a, semi-axis b, angle (rad, from the s₀ axis), weight]`
    /// per component; empty before the first update.
    pub fn ellipses(&self) -> Result<Float64Array, JsError> {
        let Some(gmm) = self.session.explorer().sensorimotor() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let md = self.session.explorer().env().motor_dim();
        let es = babble::eval::ellipses(gmm, [md, md + 1]).map_err(js_err)?;
        let v: Vec<f64> = es
            .iter()
            .flat_map(|e| {
                [
                    e.centre[0],
                    e.centre[1],
                    e.semi_axes[0],
                    e.semi_axes[1],
                    e.angle,
                    e.weight,
                ]
            })
            .collect();
        Ok(Float64Array::from(v.as_slice()))
    }

    /// The arm's joint positions for the last motor command (the rest
    /// position before the first), `[x₀, y₀, x₁, y₁, …]` from the base to the
    /// hand (the arm's and the playground's); empty for the vocal tract (a
    /// `Lab` runs no other).
    pub fn joints(&self) -> Result<Float64Array, JsError> {
        let Some(arm) = self.session.explorer().env().arm() else {
            return Ok(Float64Array::new_with_length(0));
        };
        let joints = arm.try_forward(&self.last_motor()).map_err(js_err)?;
        let v: Vec<f64> = joints.iter().flat_map(|p| [p.x, p.y]).collect();
        Ok(Float64Array::from(v.as_slice()))
    }

    /// The last motor command (the rest position, all zeros, before the
    /// first): the articulation the speaker button plays.
    pub fn motor(&self) -> Float64Array {
        Float64Array::from(self.last_motor().as_slice())
    }

    /// The motor command the agent's sensorimotor model infers for the sensory
    /// point `s` (`[s₀, s₁]`, an array or a `Float64Array` in the coordinates
    /// of [`Lab::sensory_bounds`]), clamped into the motor bounds, and what it
    /// reaches: `{m, s}`. The model's inverse
    /// ([`Inverse::estimate`](babble::explore::Inverse::estimate)), whichever
    /// model learns: for the mixture the Gaussian mixture regression
    /// `E[m | s, ω_SM]` (Section IV), for `nn`, `wnn` and `lwlr` the inverse
    /// the evaluation measures. `null` before the first sensorimotor update
    /// (no model yet). Throws an `Error` naming `s` for a point of the wrong
    /// length, type or not finite, or one so far from every component of the
    /// mixture that it says nothing.
    #[wasm_bindgen(js_name = inferMotor)]
    pub fn infer_motor(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number[] | Float64Array")] s: JsValue,
    ) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Inferred {
            m: Vec<f64>,
            s: Vec<f64>,
        }
        let explorer = self.session.explorer();
        let env = explorer.env();
        let (md, sd) = (env.motor_dim(), env.sensory_dim());
        let s = read_point(
            &s,
            "s",
            sd,
            &format!("give {sd} finite sensory coordinates, as [s0, s1]"),
        )?;
        let model = explorer.sensorimotor_model();
        if explorer.updates() == 0 || !model.can_invert() {
            return Ok(JsValue::NULL);
        }
        let mut inverse = model.inverse().map_err(js_err)?;
        let mut m = vec![0.0; md];
        inverse.estimate(&s, &mut m).map_err(|e| match e {
            babble::Error::InvalidData(_) => JsError::new(&format!(
                "invalid `s`: {s:?} is so far from every component of the sensorimotor model that it says nothing there: give a point within the sensory bounds"
            )),
            e => js_err(e),
        })?;
        for (v, &(lo, hi)) in m.iter_mut().zip(env.motor_bounds()) {
            *v = v.clamp(lo, hi);
        }
        let mut reached = vec![0.0; sd];
        env.execute(&m, &mut reached, None);
        to_js(&Inferred { m, s: reached })
    }

    /// The vocal tract's area function (cm², glottis to lips) for the last
    /// motor command (the neutral one before the first); empty for the arm.
    #[wasm_bindgen(js_name = areaFunction)]
    pub fn area_function(&self) -> Float64Array {
        let AnyEnv::Vocal(v) = self.session.explorer().env() else {
            return Float64Array::new_with_length(0);
        };
        let mut areas = vec![0.0; v.n_sections()];
        v.area_function(&self.last_motor(), &mut areas);
        Float64Array::from(areas.as_slice())
    }
}

impl Lab {
    /// The last motor command, or the rest (all zeros: the arm stretched, the
    /// vocal tract neutral) before the first.
    fn last_motor(&self) -> Vec<f64> {
        let explorer = self.session.explorer();
        explorer
            .last()
            .map_or_else(|| vec![0.0; explorer.env().motor_dim()], |l| l.m.clone())
    }
}
