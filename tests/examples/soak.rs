//! `make soak`: each strategy on each environment for N iterations (default
//! 10⁷), every output checked (the loop of `tests/src/soak.rs`), with the
//! peak resident memory of each run (Linux: `VmHWM`). Each run is a process
//! of its own (the example calls itself with `--one`), so that its peak is
//! not hidden by memory an earlier run left to the allocator.
//!
//! ```text
//! cargo run --release -p babble-tests --example soak -- [ITERATIONS] [ENV,…] [STRATEGY,…]
//! ```
//! Exits with 1 if a run panicked, failed, produced a non-finite value, or
//! held more memory than its reached points explain (3 × their bytes — a
//! growing buffer briefly holds its old and new copies — plus 64 MiB).
#[path = "../src/soak.rs"]
#[allow(dead_code)]
mod soak;

use babble::env::AnyEnv;
use babble::explore::Strategy;

fn status_kib(key: &str) -> Option<usize> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(key))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// One run in this process: prints its table row; exits with 1 on a failure.
fn one(env: &str, strategy: Strategy, n: usize) -> ! {
    let env: &'static str = AnyEnv::NAMES
        .into_iter()
        .find(|e| *e == env)
        .expect("ENV: arm or vocal");
    let t = std::time::Instant::now();
    let r = soak::soak(env, strategy, n, 1);
    let secs = t.elapsed().as_secs_f64();
    let peak = status_kib("VmHWM:").map(|p| p * 1024);
    let c = r.counters;
    let mib = |b: usize| b as f64 / (1024.0 * 1024.0);
    println!(
        "| {env} | {} | {} | {secs:.0} | {} | {} | {} | {} / {} | {} / {} | {} | {} | {} | {:.1} | {} |",
        strategy.paper_name(),
        r.iterations,
        usize::from(r.panic.is_some()),
        usize::from(r.error.is_some()),
        r.non_finite + r.bad_competence,
        c.reseeds,
        c.interest.reseeds,
        c.interest.uniform_fallbacks,
        c.interest.fit_failures,
        c.interest.clipped_draws,
        c.interest.redraws,
        c.clipped_motor,
        mib(r.reached_bytes),
        peak.map_or("unknown".into(), |p| format!("{:.1}", mib(p))),
    );
    for m in [&r.panic, &r.error].into_iter().flatten() {
        eprintln!("{env} {strategy}: {m}");
    }
    let too_big = peak.is_some_and(|p| p > 3 * r.reached_bytes + (64 << 20));
    if too_big {
        eprintln!("{env} {strategy}: the peak memory is not explained by the reached points");
    }
    let failed = r.panic.is_some()
        || r.error.is_some()
        || r.non_finite + r.bad_competence > 0
        || r.iterations != n
        || too_big;
    std::process::exit(i32::from(failed));
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "--one") {
        let strategy = args[2].parse().expect("a strategy");
        one(&args[1], strategy, args[3].parse().expect("ITERATIONS"));
    }
    let n: usize = args.first().map_or(10_000_000, |a| {
        a.replace('_', "")
            .parse()
            .expect("ITERATIONS: a whole number")
    });
    let envs: Vec<&'static str> = match args.get(1) {
        Some(a) => AnyEnv::NAMES
            .into_iter()
            .filter(|e| a.split(',').any(|x| x == *e))
            .collect(),
        None => AnyEnv::NAMES.to_vec(),
    };
    let strategies: Vec<Strategy> = match args.get(2) {
        Some(a) => a
            .split(',')
            .map(|s| s.parse().expect("a strategy"))
            .collect(),
        None => Strategy::ALL.to_vec(),
    };
    let me = std::env::current_exe().expect("the example's own path");
    let mut failed = false;
    println!(
        "| env | strategy | iterations | s | panics | errors | non-finite | re-seeds (SM / interest) | fallbacks (uniform / failed fits) | clipped draws | redraws | clipped motor | reached points MiB | peak RSS MiB |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for env in &envs {
        for &strategy in &strategies {
            let status = std::process::Command::new(&me)
                .args(["--one", env, strategy.name(), &n.to_string()])
                .status()
                .expect("the example runs itself");
            failed |= !status.success();
        }
    }
    std::process::exit(i32::from(failed));
}
