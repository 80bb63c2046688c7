//! `tabor`: pull-off forces of elastic membranes on a rigid sphere.
//!
//! With no arguments it runs the built-in graphene example. See the README
//! for the commands.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use tabor_models::error::ParameterError;
use tabor_validation::input::{Naming, RawInput};
use tabor_validation::run::{self, Input, JobError};
use tabor_validation::{exit, interrupt, output, print};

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
        /// Relative tolerance on F_c (the mesh is refined until the error estimate meets it).
        #[arg(long, allow_hyphen_values = true)]
        tol: Option<f64>,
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
        #[arg(long, allow_hyphen_values = true)]
        from: f64,
        /// Last value.
        #[arg(long, allow_hyphen_values = true)]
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
        #[arg(long, allow_hyphen_values = true)]
        gamma: f64,
        /// T_pre/Et.
        #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
        t_pre: f64,
        /// P = p R_s/Et.
        #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
        p: f64,
        /// alpha = R_s/R_f.
        #[arg(long, allow_hyphen_values = true)]
        alpha: f64,
        /// Poisson ratio.
        #[arg(long, allow_hyphen_values = true, default_value_t = 0.165)]
        nu: f64,
        /// Largest contact radius A of the branch (default min(4, 0.9 R_f bar)).
        #[arg(long, allow_hyphen_values = true)]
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
        #[arg(long, allow_hyphen_values = true)]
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
///
/// Every number accepts a leading `-` (`-1`, `-inf`), so that a bad value
/// reaches the range check and its message instead of being read as a flag.
#[derive(Args, Clone)]
struct Params {
    /// λ_E (4.15), dimensionless input.
    #[arg(long, allow_hyphen_values = true)]
    lambda_e: Option<f64>,
    /// λ_T (4.16); omitted: no pretension.
    #[arg(long, allow_hyphen_values = true)]
    lambda_t: Option<f64>,
    /// λ_p (4.17); omitted: no pressure.
    #[arg(long, allow_hyphen_values = true)]
    lambda_p: Option<f64>,
    /// 𝓡_f = R_f/√(z0 R_s).
    #[arg(long, allow_hyphen_values = true)]
    rf_bar: Option<f64>,
    /// In-plane stiffness Et, N/m.
    #[arg(long, allow_hyphen_values = true)]
    et: Option<f64>,
    /// Adhesion energy γ, J/m².
    #[arg(long, allow_hyphen_values = true)]
    gamma: Option<f64>,
    /// Sphere radius, m.
    #[arg(long, allow_hyphen_values = true)]
    rs: Option<f64>,
    /// Membrane (hole) radius, m.
    #[arg(long, allow_hyphen_values = true)]
    rf: Option<f64>,
    /// LJ equilibrium spacing z0, m.
    #[arg(long, allow_hyphen_values = true)]
    z0: Option<f64>,
    /// Pretension, N/m (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    t_pre: Option<f64>,
    /// Pressure, Pa (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    p: Option<f64>,
    /// Poisson ratio (default 0.165, graphene).
    #[arg(long, allow_hyphen_values = true)]
    nu: Option<f64>,
}

impl Params {
    fn raw(&self) -> RawInput {
        RawInput {
            lambda_e: self.lambda_e,
            lambda_t: self.lambda_t,
            lambda_p: self.lambda_p,
            rf_bar: self.rf_bar,
            et: self.et,
            gamma: self.gamma,
            rs: self.rs,
            rf: self.rf,
            z0: self.z0,
            t_pre: self.t_pre,
            p: self.p,
            nu: self.nu,
        }
    }

    fn input(&self, swept: Option<run::Swept>) -> Result<Input, JobError> {
        self.raw().resolve(swept, Naming::Cli)
    }
}

/// The built-in example: the pull-off table, then the branch to
/// `tabor-out/` (both files checked writable before the solve).
fn default_run() -> Result<(), JobError> {
    let si = run::graphene_example();
    let input = Input::from_si(si)?;
    let dir = PathBuf::from("tabor-out");
    output::check_dir(&dir, None)?;
    let csv = dir.join("graphene_force_displacement.csv");
    let svg = dir.join("graphene_force_displacement.svg");
    output::check_writable(&csv, None)?;
    output::check_writable(&svg, None)?;
    println!("tabor: graphene (Et = 340 N/m, nu = 0.165) over a 2 um-radius hole, 400 nm sphere, z0 = 1 nm, gamma = 0.2125 J/m2");
    let report = print::pull_off_table(&input)?;
    let points = run::curve(&input, Some(1.3 * report.h_c + 5.0))?.points;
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

fn execute(cli: Cli) -> Result<(), JobError> {
    let named = |e: JobError| e.named(Naming::Cli);
    match cli.command {
        None => default_run(),
        Some(Command::Pulloff { params, tol, json }) => {
            let input = params.input(None)?;
            let input = match tol {
                Some(tol) => input.with_tolerance("--tol", tol)?,
                None => input,
            };
            print::pull_off_line(&input, json)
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
            let input = params.input(Some(parameter))?;
            tabor_validation::sweep::checked_sweep_job(
                input.dimensionless,
                parameter,
                (from, to, points),
                &out,
                (jobs, json),
                Naming::Cli,
            )
        }
        Some(Command::Reproduce {
            figure,
            out,
            jobs,
            json,
        }) => {
            let jobs = run::jobs(jobs).map_err(named)?;
            output::check_dir(&out, Some("--out"))?;
            run::reproduce_job(figure, &out, jobs, json)
        }
        Some(Command::ExampleConfig) => {
            print!("{}", tabor_validation::config::EXAMPLE);
            Ok(())
        }
        Some(Command::Run { file, json }) => tabor_validation::config::run_file(&file, json),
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
            input.validate().map_err(|p| named(p.into()))?;
            if let Some(out) = &out {
                output::check_writable(out, Some("--out"))?;
            }
            run::macro_job(input, a_max, json, out.as_deref()).map_err(named)
        }
        Some(Command::Curve {
            params,
            h_max,
            out,
            json,
        }) => {
            let input = params.input(None)?;
            if let Some(h) = h_max.filter(|h| !(h.is_finite() && *h > -0.2)) {
                let range = "(-0.2, inf) (the branch starts at H = -0.2)";
                return Err(named(ParameterError::new("h_max", h, range).into()));
            }
            run::curve_job(&input, h_max, &out, json)
        }
    }
}

/// A clap error as one line: its first paragraph (the message, with a list
/// of missing arguments folded in), without the usage that follows.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let first = text.split("\n\n").next().unwrap_or("");
    first.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            eprintln!("{}", one_line(&e));
            return ExitCode::from(exit::BAD_INPUT);
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(exit::SUCCESS);
        }
    };
    interrupt::install();
    match execute(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e @ JobError::Interrupted(_)) => {
            eprintln!("{e}");
            ExitCode::from(exit::INTERRUPTED)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
