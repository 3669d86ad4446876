//! `babble figure reachable|interest|model`: Figs. 1, 2 and 5 of the paper as SVG.
use babble::env::{AnyEnv, Environment};
use babble::eval::{Fig2Panel, GoalWindow, Grid, Reachable, ReachableConfig, ellipses};
use babble::experiment::Schedule;
use babble::explore::{Explorer, Strategy};
use clap::{Args, ValueEnum};

use super::common::{CliError, EnvName, ModelArgs, parallel_map, progress, write_out};
use super::svg::{Panel, Svg, heat};

/// Which figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FigureKind {
    /// Fig. 1: the reachable space from 100,000 random motor commands (and 10 arm poses)
    Reachable,
    /// Fig. 2: reached points and the interest heatmap every `--every` updates
    Interest,
    /// Fig. 5: the sensorimotor mixture's 1-σ ellipses on S and the reached area, one panel per strategy
    Model,
}

/// Arguments of `babble figure`.
#[derive(Args, Debug, Clone)]
pub struct FigureArgs {
    /// Which figure
    #[arg(value_enum)]
    pub kind: FigureKind,
    /// Environment
    #[arg(long, value_parser = EnvName::parser())]
    pub env: EnvName,
    /// Output SVG file (`-` = stdout)
    #[arg(long)]
    pub out: String,
    /// Seed of the run(s) (interest, model)
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sensorimotor updates [interest: 600, model: 500]
    #[arg(long)]
    pub updates: Option<usize>,
    /// Interest figure: one panel every N updates (the paper's: 100)
    #[arg(long, default_value_t = Fig2Panel::PAPER.window)]
    pub every: usize,
    /// Interest figure: the strategy
    #[arg(long, value_parser = super::run::parse_strategy, default_value = "sagg-riac")]
    pub strategy: Strategy,
    /// Random motor commands of the reachable figure
    #[arg(long, default_value_t = ReachableConfig::default().samples)]
    pub samples: usize,
    /// Model figure: threads (one run per strategy)
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Runs `babble figure`.
pub fn figure(args: &FigureArgs) -> Result<(), CliError> {
    if args.every == 0 {
        return Err(CliError::arg("--every", "is 0: use at least 1"));
    }
    if args.updates == Some(0) {
        return Err(CliError::arg("--updates", "is 0: run at least 1 update"));
    }
    if args.samples == 0 {
        return Err(CliError::arg("--samples", "is 0: use at least 1"));
    }
    if args.jobs == 0 {
        return Err(CliError::arg("--jobs", "is 0: use at least 1 thread"));
    }
    let env = args.env.make()?;
    if env.sensory_dim() != 2 {
        return Err(CliError::arg(
            "--env",
            "the figures need a 2-D sensory space",
        ));
    }
    let svg = match args.kind {
        FigureKind::Reachable => reachable(args, &env)?,
        FigureKind::Interest => interest(args, env)?,
        FigureKind::Model => model(args, env)?,
    };
    write_out(&args.out, &svg)
}

/// The labels of the axes of S (the core's [`AnyEnv::sensory_axes`]).
fn sensory_labels(env: &AnyEnv) -> [String; 2] {
    let axes = env.sensory_axes();
    [0, 1].map(|i| axes[i].label(i))
}

fn sensory_box(env: &AnyEnv) -> ((f64, f64), (f64, f64)) {
    let b = env.sensory_bounds();
    (b[0], b[1])
}

/// A panel of width `w` pixels whose height keeps the data's aspect ratio.
fn square_panel(left: f64, top: f64, w: f64, xr: (f64, f64), yr: (f64, f64)) -> Panel {
    let h = w * (yr.1 - yr.0) / (xr.1 - xr.0);
    Panel {
        px: (left, top, w, h),
        xr,
        yr,
    }
}

/// Occupancy of `points` (2-D rows) on an `n × n` grid over the panel's box.
fn occupancy(points: &[f64], panel: &Panel, n: usize) -> Vec<f64> {
    let grid = Grid::new(&[panel.xr, panel.yr], n).expect("a valid box");
    let mut v = vec![0.0; n * n];
    for p in points.chunks_exact(2) {
        if let Some(c) = grid.cell(p) {
            v[c] = 1.0;
        }
    }
    v
}

fn reachable(args: &FigureArgs, env: &AnyEnv) -> Result<String, CliError> {
    let config = ReachableConfig {
        samples: args.samples,
        n_goals: 1,
        ..ReachableConfig::default()
    };
    let r = Reachable::sample(env, &config).map_err(CliError::failed)?;
    let (xr, yr) = sensory_box(env);
    let panel = square_panel(60.0, 40.0, 420.0, xr, yr);
    let mut svg = Svg::new(520.0, panel.px.3 + 90.0);
    panel.raster(
        &mut svg,
        250,
        250,
        &occupancy(r.points(), &panel, 250),
        |v| (v > 0.0).then(|| "#f2d03b".into()),
    );
    let fig1 = env.info().view.fig1;
    if let (true, Some(arm)) = (fig1.poses, env.arm()) {
        let md = arm.motor_dim();
        let mut joints = vec![Default::default(); md + 1];
        // The samples are uniform random commands, so evenly spaced indices are 10 random poses.
        for k in 0..10 {
            let i = k * args.samples / 10;
            arm.forward(&r.motor()[i * md..(i + 1) * md], &mut joints);
            let pts: Vec<(f64, f64)> = joints.iter().map(|j| panel.map(j.x, j.y)).collect();
            svg.polyline(&pts, "#c0392b", 1.5);
            for p in &pts {
                svg.circle(p.0, p.1, 1.8, "#7b241c");
            }
        }
    }
    let [lx, ly] = sensory_labels(env);
    // What S is called, and the poses where the row draws them (the arm's; the
    // playground's is the same arm, shown without them).
    let title = format!(
        "Reachable {} ({} random {}){}",
        fig1.reached,
        args.samples,
        fig1.commands,
        if fig1.poses { " and 10 poses" } else { "" }
    );
    panel.axes(&mut svg, &lx, &ly, &title);
    Ok(svg.finish())
}

fn make_explorer(
    args: &FigureArgs,
    env: AnyEnv,
    strategy: Strategy,
    updates: usize,
) -> Result<Explorer<AnyEnv>, CliError> {
    let (env, config, _) = checked_run(args, env, strategy, updates)?.into_parts();
    Explorer::new(env, config, args.seed).map_err(CliError::config)
}

/// The run of `strategy` for `updates` updates on `env`, checked by the core's
/// recipe as `babble run`'s (an environment without a toy refuses its keys by name).
fn checked_run(
    args: &FigureArgs,
    env: AnyEnv,
    strategy: Strategy,
    updates: usize,
) -> Result<babble::experiment::ValidRun, CliError> {
    let file = args.model.file()?;
    let config = args.model.config_with(file.as_ref(), strategy, updates)?;
    let schedule = super::common::schedule(updates, Schedule::PAPER.every)?;
    super::modules::checked(env, &args.model, file.as_ref(), config, schedule)
}

fn interest(args: &FigureArgs, env: AnyEnv) -> Result<String, CliError> {
    let updates = args.updates.unwrap_or(600);
    let (xr, yr) = sensory_box(&env);
    let md = env.motor_dim();
    let mut agent = make_explorer(args, env, args.strategy, updates)?;
    let n_panels = updates.div_ceil(args.every);
    let cols = 3.min(n_panels);
    let rows = n_panels.div_ceil(cols);
    let pw = 240.0;
    let ph = pw * (yr.1 - yr.0) / (xr.1 - xr.0);
    let mut svg = Svg::new(
        40.0 + cols as f64 * (pw + 60.0),
        50.0 + rows as f64 * (ph + 70.0),
    );
    let bar = progress(updates as u64, args.strategy.name());
    // The core's Fig. 2 panel, in windows of --every updates (the paper's: 100).
    let fig2 = Fig2Panel {
        window: args.every,
        ..Fig2Panel::PAPER
    };
    let mut window = GoalWindow::new(fig2, [xr, yr]).map_err(CliError::failed)?;
    for k in 0..n_panels {
        let end = ((k + 1) * args.every).min(updates);
        while agent.updates() < end {
            let u = agent.updates();
            agent.step().map_err(CliError::failed)?;
            let s = agent.last().expect("a step was made");
            window.observe(u, (!s.bootstrap).then_some(s.expected.as_slice()));
            bar.set_position(agent.updates() as u64);
        }
        let (c, r) = (k % cols, k / cols);
        let panel = Panel {
            px: (
                60.0 + c as f64 * (pw + 60.0),
                40.0 + r as f64 * (ph + 70.0),
                pw,
                ph,
            ),
            xr,
            yr,
        };
        // The iterations just made all led up to this panel's updates: the window is panel k's.
        debug_assert_eq!(window.span().0, k * args.every);
        let h = window.histogram();
        let max = h.values.iter().copied().fold(0.0, f64::max);
        panel.raster(&mut svg, h.bins, h.bins, &h.values, |v| {
            Some(heat(if max > 0.0 {
                (v / max * 16.0).round() / 16.0
            } else {
                0.0
            }))
        });
        let reached: Vec<f64> = agent.reached().to_vec();
        debug_assert_eq!(reached.len() % 2, 0);
        panel.raster(&mut svg, 120, 120, &occupancy(&reached, &panel, 120), |v| {
            (v > 0.0).then(|| "#ffffff".into())
        });
        let start = k * args.every;
        panel.axes(&mut svg, "", "", &format!("updates {start}–{end}"));
    }
    bar.finish_and_clear();
    let _ = md;
    svg.text(
        20.0,
        20.0,
        12.0,
        "start",
        &format!(
            "{} on {} (seed {}): reached points (white) and histogram of S((x, y)) chosen in each window ({} bins, σ = {} bins)",
            args.strategy.paper_name(),
            args.env.name(),
            args.seed,
            fig2.bins,
            fig2.sigma
        ),
    );
    Ok(svg.finish())
}

fn model(args: &FigureArgs, env: AnyEnv) -> Result<String, CliError> {
    let updates = args.updates.unwrap_or(Schedule::PAPER.updates);
    let (xr, yr) = sensory_box(&env);
    let md = env.motor_dim();
    let n = Strategy::ALL.len();
    let bar = progress((n * updates) as u64, &format!("{n} strategies"));
    for s in Strategy::ALL {
        checked_run(args, env.clone(), s, updates)?;
    }
    let agents = parallel_map(4, args.jobs, |j| {
        let mut a = make_explorer(args, env.clone(), Strategy::ALL[j], updates)?;
        while a.updates() < updates {
            a.run_update().map_err(CliError::failed)?;
            bar.inc(1);
        }
        Ok::<_, CliError>(a)
    });
    bar.finish_and_clear();
    let pw = 260.0;
    let ph = pw * (yr.1 - yr.0) / (xr.1 - xr.0);
    let mut svg = Svg::new(40.0 + 4.0 * (pw + 50.0), ph + 110.0);
    let [lx, ly] = sensory_labels(&env);
    for (j, agent) in agents.into_iter().enumerate() {
        let agent = agent?;
        let panel = Panel {
            px: (60.0 + j as f64 * (pw + 50.0), 40.0, pw, ph),
            xr,
            yr,
        };
        panel.raster(
            &mut svg,
            150,
            150,
            &occupancy(agent.reached(), &panel, 150),
            |v| (v > 0.0).then(|| "#f2d03b".into()),
        );
        // A non-parametric sensorimotor model (--sm-model nn, …) has no ellipses to draw.
        let es = match agent.sensorimotor() {
            Some(gmm) => ellipses(gmm, [md, md + 1]).map_err(CliError::failed)?,
            None => Vec::new(),
        };
        let (sx, _) = panel.scale();
        for e in es {
            let (cx, cy) = panel.map(e.centre[0], e.centre[1]);
            svg.ellipse(
                cx,
                cy,
                e.semi_axes[0] * sx,
                e.semi_axes[1] * sx,
                -e.angle.to_degrees(),
                Strategy::ALL[j].colour(),
                1.2,
            );
            svg.circle(cx, cy, 1.5, "#222222");
        }
        panel.axes(
            &mut svg,
            &lx,
            if j == 0 { &ly } else { "" },
            Strategy::ALL[j].paper_name(),
        );
    }
    svg.text(
        20.0,
        ph + 100.0,
        11.0,
        "start",
        &format!(
            "{} after {updates} updates (seed {}): reached area (yellow) and the 1-σ ellipses of p(M S | ω_SM) projected on S",
            args.env.name(),
            args.seed
        ),
    );
    Ok(svg.finish())
}
