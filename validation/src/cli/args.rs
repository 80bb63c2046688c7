//! The command line as clap parses it. One name means one quantity in
//! every command: `--et --gamma --rs --rf --z0 --t-pre --p --nu` are SI
//! quantities, the dimensionless ones have their own names (`--lambda-e`,
//! `--rf-bar`, …; for the macro model the barred groups `--gamma-bar`,
//! `--t-pre-bar`, `--p-bar` and `--alpha` of paper (3.13), (3.25)).

use std::path::PathBuf;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Parser, Subcommand};
use tabor_models::app::{MapAxis, Swept, Unknown};

use super::params::{InferParams, MacroParams, Params};
use crate::reproduce::job::Figure;

/// `tabor`.
#[derive(Parser)]
#[command(
    name = "tabor",
    version,
    about = "Pull-off of elastic membranes from a rigid sphere (generalized Tabor parameter)"
)]
pub struct Cli {
    /// The command (none: the built-in example).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// The built-in example also as a plate with graphene's measured bending stiffness (1.4 eV).
    #[arg(long)]
    pub bending: bool,
}

/// The unknown of `tabor infer`, read by [`Unknown`]'s own spelling.
fn unknown() -> impl TypedValueParser<Value = Unknown> {
    PossibleValuesParser::new(Unknown::ALL.map(Unknown::flag)).try_map(|s| s.parse::<Unknown>())
}

/// The swept parameter, read by [`Swept`]'s own spelling.
fn swept() -> impl TypedValueParser<Value = Swept> {
    PossibleValuesParser::new(Swept::ALL.map(Swept::flag)).try_map(|s| s.parse::<Swept>())
}

/// A map axis, read by [`MapAxis`]'s own spelling.
fn map_axis() -> impl TypedValueParser<Value = MapAxis> {
    PossibleValuesParser::new(MapAxis::ALL.map(MapAxis::flag)).try_map(|s| s.parse::<MapAxis>())
}

/// The commands.
#[derive(Subcommand)]
pub enum Command {
    /// Pull-off force F_c for one parameter set.
    #[command(allow_negative_numbers = true)]
    Pulloff {
        /// The parameters.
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
        #[arg(value_parser = swept())]
        parameter: Swept,
        /// First value.
        #[arg(long, allow_hyphen_values = true)]
        from: f64,
        /// Last value.
        #[arg(long, allow_hyphen_values = true)]
        to: f64,
        /// Number of log-spaced points (>= 2).
        #[arg(long, default_value_t = 11)]
        points: usize,
        /// The parameters, without the swept one.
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
    /// F_c over a log grid of two parameters (CSV, SVG heatmap, HTML report).
    #[command(allow_negative_numbers = true)]
    Map {
        /// The parameter along x (a row).
        #[arg(long, value_parser = map_axis())]
        x: MapAxis,
        /// Its range, FROM:TO (log-spaced).
        #[arg(long, allow_hyphen_values = true)]
        x_range: String,
        /// The parameter along y (one row per value).
        #[arg(long, value_parser = map_axis())]
        y: MapAxis,
        /// Its range, FROM:TO.
        #[arg(long, allow_hyphen_values = true)]
        y_range: String,
        /// Grid points, NXxNY.
        #[arg(long, default_value = "21x21")]
        points: String,
        /// The fixed parameters (without the two mapped ones).
        #[command(flatten)]
        params: Params,
        /// CSV output.
        #[arg(long)]
        out: PathBuf,
        /// SVG heatmap.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// HTML report (default: --out with the extension .html).
        #[arg(long)]
        html: Option<PathBuf>,
        /// A point to mark on the heatmap, X,Y.
        #[arg(long, allow_hyphen_values = true)]
        mark: Option<String>,
        /// Parallel jobs (rows at once); default: all cores.
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// The whole force-displacement branch F(H) with stability flags.
    #[command(allow_negative_numbers = true)]
    Curve {
        /// The parameters.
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
    /// Rigid and pressurized Bradley F_c (the rigid membrane flat, and frozen in its pressure bulge).
    #[command(allow_negative_numbers = true)]
    Bradley {
        /// The parameters.
        #[command(flatten)]
        params: Params,
        /// CSV output of the force-displacement curves (columns H,F_rigid,F_pressurized).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Largest H of the curves (they start at H = -0.2).
        #[arg(long, allow_hyphen_values = true, default_value_t = 5.0)]
        h_max: f64,
        /// Points of the curves.
        #[arg(long, default_value_t = 521)]
        points: usize,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// The macroscopic (JKR-type) model: F-Delta and F-A branch and pull-off.
    #[command(name = "macro", allow_negative_numbers = true)]
    Macro {
        /// The parameters.
        #[command(flatten)]
        params: MacroParams,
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
    /// Infer γ (or Et, T_pre) from a measured pull-off force (N), or from a CSV of them.
    #[command(allow_negative_numbers = true)]
    Infer {
        /// The force and the known inputs.
        #[command(flatten)]
        params: InferParams,
        /// What to infer: gamma (default), et or t-pre.
        #[arg(long, value_parser = unknown())]
        unknown: Option<Unknown>,
        /// A CSV of measurements (one force per row; see the README), instead of --force.
        #[arg(long)]
        batch: Option<PathBuf>,
        /// The batch's CSV output, one row per measurement.
        #[arg(long)]
        out: Option<PathBuf>,
        /// The batch's SVG of the inferred value against lambda.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// The batch's HTML report (default: --out with the extension .html).
        #[arg(long)]
        html: Option<PathBuf>,
        /// Relative tolerance on every F_c (default 1e-6, as pulloff).
        #[arg(long, allow_hyphen_values = true)]
        tol: Option<f64>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Reproduce a figure of the paper against the authors' data (CSV, SVG, report.md).
    Reproduce {
        /// The figure.
        #[arg(value_enum)]
        figure: Figure,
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
    /// Draw a study figure of tabor's own (CSV, SVG, report.md): `plate`.
    Figure {
        /// The figure.
        #[arg(value_enum)]
        figure: crate::figure::plate::Which,
        /// Output directory.
        #[arg(long, default_value = "tabor-out/figure")]
        out: PathBuf,
        /// Parallel jobs; default: all cores.
        #[arg(long)]
        jobs: Option<usize>,
    },
}
