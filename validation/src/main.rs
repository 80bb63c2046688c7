//! `tabor`: pull-off forces of elastic membranes on a rigid sphere.
//!
//! With no arguments it runs the built-in graphene example. See the README
//! for the commands.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use tabor_models::tabor::SiInput;
use tabor_validation::run::{self, Input, JobError};

#[derive(Parser)]
#[command(
    name = "tabor",
    version,
    about = "Pull-off of elastic membranes from a rigid sphere (generalized Tabor parameter)"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Pull-off force F_c for one parameter set.
    #[command(allow_negative_numbers = true)]
    Pulloff {
        #[command(flatten)]
        params: Params,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// F_c along a log-spaced range of one sub-parameter (warm-started fold solves).
    #[command(allow_negative_numbers = true)]
    Sweep {
        /// The swept parameter.
        #[arg(value_enum)]
        parameter: run::Swept,
        /// First value.
        #[arg(long)]
        from: f64,
        /// Last value.
        #[arg(long)]
        to: f64,
        /// Number of log-spaced points (>= 2).
        #[arg(long, default_value_t = 11)]
        points: usize,
        #[command(flatten)]
        params: Params,
        /// CSV output, written point by point.
        #[arg(long)]
        out: PathBuf,
        /// Parallel jobs (the range swept from both ends, in jobs/2 pieces); default: all cores.
        #[arg(long)]
        jobs: Option<usize>,
        /// Print the summary as one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Run the job described by a TOML file (quantities with units; optional sweep).
    Run {
        /// The configuration file (see `tabor example-config`).
        file: PathBuf,
        /// Print the result as one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Print a commented configuration template.
    ExampleConfig,
    /// Reproduce a figure of the paper against the authors' data (CSV, SVG, report.md).
    Reproduce {
        /// The figure.
        #[arg(value_enum)]
        figure: run::Figure,
        /// Output directory.
        #[arg(long, default_value = "tabor-out/reproduce")]
        out: PathBuf,
        /// Parallel jobs (independent sweeps); default: all cores.
        #[arg(long)]
        jobs: Option<usize>,
        /// Print the summary as one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// The macroscopic (JKR-type) model: F-Delta and F-A branch and pull-off.
    #[command(name = "macro", allow_negative_numbers = true)]
    Macro {
        /// Gamma = gamma/Et.
        #[arg(long)]
        gamma: f64,
        /// T_pre/Et.
        #[arg(long, default_value_t = 0.0)]
        t_pre: f64,
        /// P = p R_s/Et.
        #[arg(long, default_value_t = 0.0)]
        p: f64,
        /// alpha = R_s/R_f.
        #[arg(long)]
        alpha: f64,
        /// Poisson ratio.
        #[arg(long, default_value_t = 0.165)]
        nu: f64,
        /// Largest contact radius A of the branch (default min(4, 0.9 R_f bar)).
        #[arg(long)]
        a_max: Option<f64>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
        /// CSV output of the branch (columns A,Delta,F,stable).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The whole force-displacement branch F(H) with stability flags.
    #[command(allow_negative_numbers = true)]
    Curve {
        #[command(flatten)]
        params: Params,
        /// Largest H (default: a little past pull-off).
        #[arg(long)]
        h_max: Option<f64>,
        /// CSV output (columns H,F,stable).
        #[arg(long)]
        out: PathBuf,
        /// Print the summary as one JSON object.
        #[arg(long)]
        json: bool,
    },
}

/// Dimensionless (`--lambda-e … --rf-bar …`) or SI (`--et … --gamma … --rs … --rf … --z0 …`) input.
#[derive(Args, Clone)]
struct Params {
    /// λ_E (4.15), dimensionless input.
    #[arg(long)]
    lambda_e: Option<f64>,
    /// λ_T (4.16); omitted: no pretension.
    #[arg(long)]
    lambda_t: Option<f64>,
    /// λ_p (4.17); omitted: no pressure.
    #[arg(long)]
    lambda_p: Option<f64>,
    /// 𝓡_f = R_f/√(z0 R_s).
    #[arg(long)]
    rf_bar: Option<f64>,
    /// In-plane stiffness Et, N/m.
    #[arg(long)]
    et: Option<f64>,
    /// Adhesion energy γ, J/m².
    #[arg(long)]
    gamma: Option<f64>,
    /// Sphere radius, m.
    #[arg(long)]
    rs: Option<f64>,
    /// Membrane (hole) radius, m.
    #[arg(long)]
    rf: Option<f64>,
    /// LJ equilibrium spacing z0, m.
    #[arg(long)]
    z0: Option<f64>,
    /// Pretension, N/m.
    #[arg(long, default_value_t = 0.0)]
    t_pre: f64,
    /// Pressure, Pa.
    #[arg(long, default_value_t = 0.0)]
    p: f64,
    /// Poisson ratio (graphene: 0.165).
    #[arg(long, default_value_t = 0.165)]
    nu: f64,
}

impl Params {
    fn input(&self) -> Result<Input, JobError> {
        if let Some(lambda_e) = self.lambda_e {
            let si = [self.et, self.gamma, self.rs, self.rf, self.z0];
            return Input::from_lambdas(
                lambda_e,
                self.lambda_t,
                self.lambda_p,
                self.rf_bar,
                self.nu,
                ("--rf-bar", "--lambda-e"),
                si.iter().any(Option::is_some),
            );
        }
        let need = |v: Option<f64>, name: &str| {
            v.ok_or_else(|| {
                JobError::Input(format!(
                    "--{name} is required (or give --lambda-e and --rf-bar)"
                ))
            })
        };
        Input::from_si(SiInput {
            et: need(self.et, "et")?,
            gamma: need(self.gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            z0: need(self.z0, "z0")?,
            t_pre: self.t_pre,
            p: self.p,
            nu: self.nu,
        })
    }
}

/// Print the pull-off table for `input` and return the report.
fn pull_off_table(input: &Input) -> Result<run::PullOffReport, JobError> {
    let (report, _) = run::pull_off(input)?;
    let show = |v: Option<f64>| v.map_or("inf".to_string(), |v| format!("{v:.6}"));
    println!();
    println!("  Tabor parameter lambda     {:>14.6}", report.lambda);
    println!("  lambda_E                   {:>14.6}", report.lambda_e);
    println!("  lambda_T                   {:>14}", show(report.lambda_t));
    println!("  lambda_p                   {:>14}", show(report.lambda_p));
    println!("  regime                     {:>14}", report.regime);
    println!(
        "  F_c / (pi gamma R_s)       {:>14.8} +- {:.1e}",
        report.f_c, report.f_c_error
    );
    println!(
        "  pull-off force             {:>11.3} nN",
        report.pull_off_force_n.unwrap_or(f64::NAN) * 1e9
    );
    println!(
        "  displacement at pull-off   {:>11.3} nm",
        report.pull_off_displacement_m.unwrap_or(f64::NAN) * 1e9
    );
    println!("  mesh points                {:>14}", report.mesh_points);
    Ok(report)
}

fn print_pull_off(input: &Input) -> Result<(), JobError> {
    pull_off_table(input).map(|_| ())
}

fn default_run() -> Result<(), JobError> {
    let si = run::graphene_example();
    let input = Input::from_si(si)?;
    println!("tabor: graphene (Et = 340 N/m, nu = 0.165) over a 2 um-radius hole, 400 nm sphere, z0 = 1 nm, gamma = 0.2125 J/m2");
    let report = pull_off_table(&input)?;
    let dir = PathBuf::from("tabor-out");
    std::fs::create_dir_all(&dir)
        .map_err(|e| JobError::Output(format!("{}: {e}", dir.display())))?;
    let points = run::curve(&input, Some(1.3 * report.h_c + 5.0))?;
    let csv = dir.join("graphene_force_displacement.csv");
    let svg = dir.join("graphene_force_displacement.svg");
    run::write_curve_csv(&csv, &points)?;
    run::write_curve_svg(
        &svg,
        "Graphene, lambda_E = 10: retraction",
        "H = delta/z0 - 1 (nm)",
        si.z0 / 1e-9,
        &points,
    )?;
    println!();
    println!("wrote {} and {}", csv.display(), svg.display());
    Ok(())
}

/// The pull-off report of `input` as one JSON object.
fn print_json(input: &Input) -> Result<(), JobError> {
    let (report, _) = run::pull_off(input)?;
    let text = serde_json::to_string(&report).map_err(|e| JobError::Output(e.to_string()))?;
    println!("{text}");
    Ok(())
}

fn execute(cli: Cli) -> Result<(), JobError> {
    match cli.command {
        None => default_run(),
        Some(Command::Pulloff { params, json }) => {
            let input = params.input()?;
            if json {
                return print_json(&input);
            }
            let (report, _) = run::pull_off(&input)?;
            {
                println!(
                    "F_c = {:.9} +- {:.1e} (lambda = {:.6}, {}), H_c = {:.4}",
                    report.f_c, report.f_c_error, report.lambda, report.regime, report.h_c
                );
            }
            Ok(())
        }
        Some(Command::Sweep {
            parameter,
            from,
            to,
            points,
            params,
            out,
            jobs,
            json,
        }) => {
            let mut base = params.clone();
            if base.lambda_e.is_none() {
                base.lambda_e = Some(from);
            }
            let input = base.input()?;
            run::sweep_job(
                input.dimensionless,
                parameter,
                (from, to, points),
                &out,
                run::jobs(jobs)?,
                json,
            )
        }
        Some(Command::Reproduce {
            figure,
            out,
            jobs,
            json,
        }) => run::reproduce_job(figure, &out, run::jobs(jobs)?, json),
        Some(Command::ExampleConfig) => {
            print!("{}", tabor_validation::config::EXAMPLE);
            Ok(())
        }
        Some(Command::Run { file, json }) => {
            let config = tabor_validation::config::Config::read(&file)?;
            let input = config.input()?;
            match &config.sweep {
                Some(sweep) => run::sweep_job(
                    input.dimensionless,
                    sweep.swept()?,
                    (sweep.from, sweep.to, sweep.points),
                    std::path::Path::new(&sweep.out),
                    run::jobs(sweep.jobs)?,
                    json,
                ),
                None if json => print_json(&input),
                None => print_pull_off(&input),
            }
        }
        Some(Command::Macro {
            gamma,
            t_pre,
            p,
            alpha,
            nu,
            a_max,
            json,
            out,
        }) => {
            let input = tabor_models::jkr::MacroInput {
                gamma,
                t_pre,
                pressure: p,
                alpha,
                nu,
            };
            run::macro_job(input, a_max, json, out.as_deref())
        }
        Some(Command::Curve {
            params,
            h_max,
            out,
            json,
        }) => {
            if let Some(h) = h_max.filter(|h| !(h.is_finite() && *h > -0.2)) {
                return Err(JobError::Input(format!(
                    "h_max = {h} is outside (-0.2, inf) (the branch starts at H = -0.2)"
                )));
            }
            let points = run::curve(&params.input()?, h_max)?;
            run::write_curve_csv(&out, &points)?;
            if json {
                println!(
                    "{}",
                    serde_json::json!({"out": out.display().to_string(), "points": points.len()})
                );
            } else {
                println!("wrote {} ({} points)", out.display(), points.len());
            }
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match execute(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
