//! `babble`: the native command line on the `babble` core.
//!
//! Each environment subcommand prints one JSON object on stdout; the
//! exploration subcommands (`run`, `compare`, `merge`, `figure`) write JSON or
//! SVG to `--out`; `sweep` writes Slurm batch scripts. Bad input prints one line on stderr naming the argument,
//! nothing on stdout, and exits with code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod env_cmds;
mod error;
mod explore_cmd;
mod say_cmd;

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
    /// Vocal tract: the sound of an articulation or a reference vowel, as WAV.
    Say(say_cmd::SayArgs),
    /// Formants of an area function given glottis → lips in equal sections.
    Formants(env_cmds::FormantsArgs),
    /// Planar 7-joint arm: joint angles → hand and joint positions.
    Arm(env_cmds::ArmArgs),
    /// One exploration run (Algorithm 1) and its learning curve, as JSON.
    Run(explore_cmd::RunArgs),
    /// The four strategies × seeds (Fig. 4), in parallel, optionally sharded.
    Compare(explore_cmd::CompareArgs),
    /// Join `compare --shard` files.
    Merge(explore_cmd::MergeArgs),
    /// A comparison as a Slurm job array and a merge job; `--status DIR` finds the shards to redo.
    Sweep(explore_cmd::SweepArgs),
    /// Figs. 1, 2 and 5 as SVG.
    Figure(explore_cmd::FigureArgs),
    /// Model babbling (Forestier et al.) on the Arm-Tool-Toy environment, over seeds, as JSON.
    ModelBabbling(explore_cmd::ModelBabblingArgs),
}

fn main() -> ExitCode {
    // clap's own errors (unknown or malformed arguments) on one line too.
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("bad arguments");
            // "…were not provided:" names the arguments on the lines after it.
            let named: Vec<&str> = if first.ends_with(':') {
                let rest = text.lines().skip(1);
                rest.take_while(|l| !l.trim().is_empty())
                    .map(str::trim)
                    .collect()
            } else {
                Vec::new()
            };
            let line = [first.trim_start_matches("error: ")]
                .into_iter()
                .chain(named)
                .collect::<Vec<_>>()
                .join(" ");
            eprintln!("babble: {line}");
            return ExitCode::from(2);
        }
        Err(e) => e.exit(),
    };
    let result = match &cli.command {
        Command::Synth(a) => env_cmds::synth(a).map(|json| println!("{json}")),
        Command::Say(a) => say_cmd::say(a).map(|json| println!("{json}")),
        Command::Formants(a) => env_cmds::formants(a).map(|json| println!("{json}")),
        Command::Arm(a) => env_cmds::arm(a).map(|json| println!("{json}")),
        Command::Run(a) => explore_cmd::run(a),
        Command::Compare(a) => explore_cmd::compare(a),
        Command::Merge(a) => explore_cmd::merge(a),
        Command::Sweep(a) => explore_cmd::sweep(a),
        Command::Figure(a) => explore_cmd::figure(a),
        Command::ModelBabbling(a) => explore_cmd::model_babbling(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => ExitCode::from(error::report(&e)),
    }
}
