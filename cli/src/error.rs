//! The command line's one error type: every failure is printed as one line,
//! `babble: …`, with exit code 2 for bad input and 1 for anything else.
use std::fmt;

use babble::Error;

/// A command-line failure: bad input (exit 2) or a failure while running (exit 1).
#[derive(Debug, Clone, PartialEq)]
pub enum CliError {
    /// Bad input: names the argument to change. Exit code 2.
    Usage(String),
    /// Anything else (I/O, a model error during a run). Exit code 1.
    Failed(String),
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Failed(_) => 1,
        }
    }

    /// Bad input on `arg` (as the user typed it, e.g. `--areas`).
    pub fn arg(arg: &str, msg: impl fmt::Display) -> Self {
        CliError::Usage(format!("{arg}: {msg}"))
    }

    /// A core error about a configuration field, as bad input naming its flag
    /// (`k_sm` → `--k-sm`).
    pub fn config(e: Error) -> Self {
        match e {
            Error::InvalidParameter { field, message } => {
                CliError::Usage(format!("--{}: {message}", field.replace('_', "-")))
            }
            other => CliError::Usage(other.to_string()),
        }
    }

    /// A failure during a run.
    pub fn failed(msg: impl fmt::Display) -> Self {
        CliError::Failed(msg.to_string())
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(m) | CliError::Failed(m) => f.write_str(m),
        }
    }
}

/// Prints `babble: …` on one line of stderr and returns the exit code.
pub fn report(e: &CliError) -> u8 {
    eprintln!("babble: {}", e.to_string().replace('\n', " "));
    e.exit_code()
}
