//! `babble`: the native command line on the `babble` core.
mod explore_cmd;

use clap::{Parser, Subcommand};

/// babble: curiosity-driven exploration (Moulin-Frier & Oudeyer 2013).
#[derive(Parser, Debug)]
#[command(name = "babble", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// One exploration run and its learning curve (JSON)
    Run(explore_cmd::RunArgs),
    /// The four strategies × seeds (Fig. 4), in parallel, optionally sharded
    Compare(explore_cmd::CompareArgs),
    /// Join `compare --shard` files
    Merge(explore_cmd::MergeArgs),
    /// Figs. 1, 2, 5 as SVG
    Figure(explore_cmd::FigureArgs),
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if e.use_stderr() => {
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            std::process::exit(2);
        }
        Err(e) => e.exit(),
    };
    let r = match &cli.command {
        Command::Run(a) => explore_cmd::run(a),
        Command::Compare(a) => explore_cmd::compare(a),
        Command::Merge(a) => explore_cmd::merge(a),
        Command::Figure(a) => explore_cmd::figure(a),
    };
    if let Err(e) = r {
        std::process::exit(explore_cmd::report(&e));
    }
}
