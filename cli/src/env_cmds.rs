//! The environment subcommands: `synth`, `formants`, `arm`.
//!
//! Each returns the one JSON line to print, or a [`CliError`] naming the
//! argument to fix; `main` prints either and sets the exit code.

use babble::env::acoustics::{self, Acoustic};
use babble::env::{Arm, ArmConfig, VocalConfig, VocalTract};
use clap::Args;
use serde::Serialize;

use crate::error::CliError;

/// Parses a comma-separated list of finite numbers given to `arg`.
pub fn parse_list(arg: &'static str, text: &str) -> Result<Vec<f64>, CliError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(CliError::arg(
            arg,
            "no values given: give comma-separated numbers, e.g. 0,0.5,-1",
        ));
    }
    text.split(',')
        .enumerate()
        .map(|(i, t)| {
            let t = t.trim();
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(CliError::arg(
                    arg,
                    format!("value {} ({t:?}) is not a finite number", i + 1),
                )),
            }
        })
        .collect()
}

/// Parses one finite number given to `arg`.
pub fn parse_number(arg: &'static str, text: &str) -> Result<f64, CliError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(CliError::arg(
            arg,
            format!("{text:?} is not a finite number"),
        )),
    }
}

fn serialize(value: &impl Serialize) -> Result<String, CliError> {
    serde_json::to_string(value).map_err(|e| CliError::arg("output", e.to_string()))
}

/// `babble synth`: one articulation of the vocal tract.
#[derive(Debug, Args)]
pub struct SynthArgs {
    /// The 7 articulatory parameters in [-1, 1], comma-separated: jaw opening,
    /// tongue-body position (front -1 .. back +1), tongue-body height, tongue
    /// tip, lip aperture, lip protrusion, larynx height.
    #[arg(long = "m", value_name = "m1,...,m7", allow_hyphen_values = true)]
    pub m: String,
}

/// Prints `{"m", "formants_hz": [F1, F2, F3], "s": [s1, s2], "areas_cm2", "section_length_cm"}`.
pub fn synth(args: &SynthArgs) -> Result<String, CliError> {
    let m = parse_list("--m", &args.m)?;
    if m.len() != 7 {
        return Err(CliError::arg(
            "--m",
            format!("{} values given: give 7 articulatory parameters", m.len()),
        ));
    }
    if let Some((i, v)) = m
        .iter()
        .enumerate()
        .find(|(_, v)| !(-1.0..=1.0).contains(*v))
    {
        return Err(CliError::arg(
            "--m",
            format!("parameter {} is {v}: each must lie in [-1, 1]", i + 1),
        ));
    }
    let vt =
        VocalTract::new(VocalConfig::default()).map_err(|e| CliError::arg("--m", e.to_string()))?;
    let syn = vt
        .synthesize(&m)
        .map_err(|e| CliError::arg("--m", e.to_string()))?;
    serialize(&syn)
}

/// `babble formants`: the formants of a given area function.
#[derive(Debug, Args)]
pub struct FormantsArgs {
    /// Total tract length (cm), > 0.
    #[arg(long = "tract-length-cm", value_name = "L", allow_hyphen_values = true)]
    pub tract_length_cm: String,
    /// Areas (cm², each > 0), glottis to lips, in equal sections, comma-separated.
    #[arg(long, value_name = "a1,...,aN", allow_hyphen_values = true)]
    pub areas: String,
    /// Lossless, rigid walls, ideal open end (no end correction, no wall
    /// vibration). Without it: the synthesizer's own model.
    #[arg(long)]
    pub ideal: bool,
}

#[derive(Serialize)]
struct FormantsOut {
    formants_hz: [f64; 3],
}

/// Prints `{"formants_hz": [F1, F2, F3]}`.
pub fn formants(args: &FormantsArgs) -> Result<String, CliError> {
    let len = parse_number("--tract-length-cm", &args.tract_length_cm)?;
    if len <= 0.0 {
        return Err(CliError::arg(
            "--tract-length-cm",
            format!("{len}: the tract length must be > 0 (cm)"),
        ));
    }
    let areas = parse_list("--areas", &args.areas)?;
    if let Some((i, a)) = areas.iter().enumerate().find(|(_, a)| **a <= 0.0) {
        return Err(CliError::arg(
            "--areas",
            format!("area {} is {a}: every area must be > 0 (cm²)", i + 1),
        ));
    }
    let model = if args.ideal {
        Acoustic::Ideal
    } else {
        Acoustic::Full
    };
    let f = acoustics::formants(&areas, len / areas.len() as f64, model)
        .map_err(|e| CliError::arg("--areas", e.to_string()))?;
    serialize(&FormantsOut { formants_hz: f })
}

/// `babble arm`: forward kinematics of the paper's 7-joint arm.
#[derive(Debug, Args)]
pub struct ArmArgs {
    /// The 7 joint angles (radians), each in [-π/3, π/3], comma-separated.
    #[arg(long = "m", value_name = "θ1,...,θ7", allow_hyphen_values = true)]
    pub m: String,
}

#[derive(Serialize)]
struct ArmOut {
    hand: [f64; 2],
    joints: Vec<[f64; 2]>,
}

/// Prints `{"hand": [x, y], "joints": [[x, y], …]}` (base first, hand last).
pub fn arm(args: &ArmArgs) -> Result<String, CliError> {
    let m = parse_list("--m", &args.m)?;
    let arm = Arm::new(ArmConfig::default()).map_err(|e| CliError::arg("--m", e.to_string()))?;
    if m.len() != 7 {
        return Err(CliError::arg(
            "--m",
            format!("{} angles given: the arm has 7 joints", m.len()),
        ));
    }
    let joints = arm.try_forward(&m).map_err(|e| match e {
        babble::Error::InvalidParameter { message, .. } => CliError::arg("--m", message),
        other => CliError::arg("--m", other.to_string()),
    })?;
    let hand = joints[joints.len() - 1];
    serialize(&ArmOut {
        hand: [hand.x, hand.y],
        joints: joints.iter().map(|p| [p.x, p.y]).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_parse_and_name_the_argument() {
        assert_eq!(
            parse_list("--m", "1, -2.5,3e-1").unwrap(),
            vec![1.0, -2.5, 0.3]
        );
        let e = parse_list("--m", "1,x").unwrap_err();
        assert!(
            matches!(&e, CliError::Usage(m) if m.starts_with("--m: ")),
            "{e}"
        );
        assert!(e.to_string().contains("value 2"));
        assert!(parse_list("--m", "1,nan").is_err());
        assert!(parse_list("--m", "").is_err());
        assert!(parse_list("--m", "1,,2").is_err());
        assert!(parse_number("--tract-length-cm", "inf").is_err());
    }
}
