//! `babble`: the native command line on the `babble` core.
//!
//! Each subcommand prints one JSON object on stdout. Bad input prints one line
//! on stderr naming the argument (`babble: --areas: …`), nothing on stdout,
//! and exits with code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod env_cmds;

/// Curiosity-driven exploration (Moulin-Frier & Oudeyer 2013): environments,
/// exploration runs and figures.
#[derive(Debug, Parser)]
#[command(name = "babble", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Vocal tract: articulation → formants, normalised sound, area function.
    Synth(env_cmds::SynthArgs),
    /// Formants of an area function given glottis → lips in equal sections.
    Formants(env_cmds::FormantsArgs),
    /// Planar 7-joint arm: joint angles → hand and joint positions.
    Arm(env_cmds::ArmArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Synth(a) => env_cmds::synth(a),
        Command::Formants(a) => env_cmds::formants(a),
        Command::Arm(a) => env_cmds::arm(a),
    };
    match result {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("babble: {e}");
            ExitCode::from(2)
        }
    }
}
