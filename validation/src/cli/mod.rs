//! The `tabor` command line: parse, call the job, report the outcome as
//! an exit code (see [`crate::exit`]).

mod args;
mod params;
mod value;

use std::process::ExitCode;

pub use args::{Cli, Command};
use clap::{CommandFactory, Parser};
pub use params::{InferParams, MacroParams, Params};

use crate::exit::{self, JobError};
use crate::jobs::{bradley, curve, example, infer, infer_batch, macro_job, map, pulloff, sweep};
use crate::naming::Naming;
use crate::{config, interrupt, output, reproduce};

/// Run one parsed command line.
///
/// # Errors
/// [`JobError`], parameters named as flags.
pub fn execute(cli: Cli) -> Result<(), JobError> {
    let named = |e: JobError| e.named(Naming::Cli);
    let Some(command) = cli.command else {
        return example::run(cli.bending);
    };
    if cli.bending {
        return Err(JobError::Input(
            "--bending is an option of the built-in example (`tabor --bending`), not of a command; a command takes --bending-stiffness".into(),
        ));
    }
    match command {
        Command::Pulloff { params, tol, json } => {
            let mut input = params.raw().resolve(None, &Naming::Cli)?;
            if let Some(tol) = tol {
                input = input.with_tolerance(tol).map_err(|e| named(e.into()))?;
            }
            pulloff::line(&input, json)
        }
        Command::Sweep {
            parameter,
            from,
            to,
            points,
            params,
            out,
            jobs,
            json,
        } => {
            let spec = params
                .raw()
                .sweep(parameter, (from, to, points), &Naming::Cli)?;
            sweep::checked(&spec, &out, (jobs, json), Naming::Cli)
        }
        Command::Map {
            x,
            x_range,
            y,
            y_range,
            points,
            params,
            out,
            svg,
            html,
            mark,
            jobs,
        } => {
            let args = map::MapArgs {
                x: (x, x_range),
                y: (y, y_range),
                points,
                out,
                svg,
                html,
                mark,
                jobs,
            };
            map::run(&params.raw(), &args)
        }
        Command::Curve {
            params,
            h_max,
            out,
            json,
        } => {
            let input = params.raw().resolve(None, &Naming::Cli)?;
            curve::run(&input, h_max, &out, json).map_err(named)
        }
        Command::Bradley {
            params,
            out,
            h_max,
            points,
            json,
        } => {
            let input = params.raw().resolve(None, &Naming::Cli)?;
            bradley::run(&input, (h_max, points), out.as_deref(), json).map_err(named)
        }
        Command::Macro {
            params,
            a_max,
            json,
            out,
        } => {
            let job = params.raw().resolve(&Naming::Cli)?;
            macro_job::run(&job, a_max, json, out.as_deref()).map_err(named)
        }
        Command::Run { file, json } => config::run_file(&file, json),
        Command::Infer {
            params,
            unknown,
            batch,
            out,
            svg,
            html,
            tol,
            json,
        } => {
            let raw = params.raw(unknown, tol);
            match batch {
                Some(batch) => {
                    let files = infer_batch::Files {
                        batch: &batch,
                        out: out.as_deref(),
                        svg: svg.as_deref(),
                        html: html.as_deref(),
                    };
                    infer_batch::run(&raw, &files, json)
                }
                None if html.is_some() => Err(JobError::Input(
                    "--html needs --batch FILE.csv (a single --force prints its result)".into(),
                )),
                None => infer::run(&raw, (out, svg), json, Naming::Cli),
            }
        }
        Command::ExampleConfig => {
            print!("{}", config::EXAMPLE);
            Ok(())
        }
        Command::Reproduce {
            figure,
            out,
            jobs,
            json,
        } => {
            let jobs = tabor_models::app::jobs(jobs).map_err(|e| named(e.into()))?;
            output::check_dir(&out, Some("--out"))?;
            reproduce::job::run(figure, &out, jobs, json)
        }
        Command::Figure { figure, out, jobs } => {
            let jobs = tabor_models::app::jobs(jobs).map_err(|e| named(e.into()))?;
            output::check_dir(&out, Some("--out"))?;
            crate::figure::plate::run(figure, &out, jobs)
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

/// The whole program: parse the arguments, run, and say how it went.
pub fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            let line =
                value::option_without_value(&Cli::command(), &args).unwrap_or_else(|| one_line(&e));
            eprintln!("{line}");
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
