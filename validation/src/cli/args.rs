//! The command line as clap parses it. One name means one quantity in
//! every command: `--et --gamma --rs --rf --z0 --t-pre --p --nu` are SI
//! quantities, the dimensionless ones have their own names (`--lambda-e`,
//! `--rf-bar`, …; for the macro model the barred groups `--gamma-bar`,
//! `--t-pre-bar`, `--p-bar` and `--alpha` of paper (3.13), (3.25)).

use std::path::PathBuf;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand};
use tabor_models::app::infer::Field;
use tabor_models::app::{MapAxis, Swept, Unknown};

use crate::infer_input::RawInfer;
use crate::reproduce::job::Figure;
use tabor_models::app::given::{RawInput, RawMacro};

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

/// Dimensionless (`--lambda-e … --rf-bar …`) or SI (`--et … --gamma … --rs … --rf … --z0 …`)
/// input of the micro model, and its traction law.
///
/// Every number accepts a leading `-` (`-1`, `-inf`), so that a bad value
/// reaches the range check and its message instead of being read as a flag.
#[derive(Args, Clone)]
pub struct Params {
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
    #[command(flatten)]
    si: Si,
    /// LJ equilibrium spacing z0, m.
    #[arg(long, allow_hyphen_values = true)]
    z0: Option<f64>,
    /// Traction law: lj-3-9 (default), lj:N,M (Lennard-Jones N-M), morse:RANGE, rydberg:RANGE or table:FILE.csv (columns G,t or g_m,traction_Pa).
    #[arg(long)]
    law: Option<String>,
    #[command(flatten)]
    bending: Bending,
}

/// A plate's bending (at most one of these; none: the membrane).
#[derive(Args, Clone, Copy)]
struct Bending {
    /// Plate: bending stiffness D, N·m (SI input; graphene 2.24e-19 = 1.4 eV).
    #[arg(long, allow_hyphen_values = true)]
    bending_stiffness: Option<f64>,
    /// Plate: thickness t, m, with --young (D = E t³/12(1-ν²), Et = E t).
    #[arg(long, allow_hyphen_values = true)]
    thickness: Option<f64>,
    /// Plate: Young's modulus E, Pa, with --thickness.
    #[arg(long, allow_hyphen_values = true)]
    young: Option<f64>,
    /// Plate: rescaled bending stiffness D̄ = D/(Et z0²).
    #[arg(long, allow_hyphen_values = true)]
    d_bar: Option<f64>,
    /// Plate: bending Tabor parameter λ_D = γR_s²/D (D̄ = λ_E²/λ_D).
    #[arg(long, allow_hyphen_values = true)]
    lambda_d: Option<f64>,
}

/// The SI quantities every model takes (all but z0).
#[derive(Args, Clone, Copy)]
struct Si {
    /// In-plane stiffness Et, N/m.
    #[arg(long, allow_hyphen_values = true)]
    et: Option<f64>,
    /// Adhesion energy γ, J/m².
    #[arg(long, allow_hyphen_values = true)]
    gamma: Option<f64>,
    /// Sphere radius R_s, m.
    #[arg(long, allow_hyphen_values = true)]
    rs: Option<f64>,
    /// Membrane (hole) radius R_f, m.
    #[arg(long, allow_hyphen_values = true)]
    rf: Option<f64>,
    /// Pretension T_pre, N/m (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    t_pre: Option<f64>,
    /// Pressure p, Pa (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    p: Option<f64>,
    /// Poisson ratio (default 0.165, graphene).
    #[arg(long, allow_hyphen_values = true)]
    nu: Option<f64>,
}

impl Params {
    /// The parameters as given.
    pub fn raw(&self) -> RawInput {
        let si = self.si;
        RawInput {
            lambda_e: self.lambda_e,
            lambda_t: self.lambda_t,
            lambda_p: self.lambda_p,
            rf_bar: self.rf_bar,
            et: si.et,
            gamma: si.gamma,
            rs: si.rs,
            rf: si.rf,
            z0: self.z0,
            t_pre: si.t_pre,
            p: si.p,
            nu: si.nu,
            law: self.law.clone(),
            bending_stiffness: self.bending.bending_stiffness,
            thickness: self.bending.thickness,
            young: self.bending.young,
            d_bar: self.bending.d_bar,
            lambda_d: self.bending.lambda_d,
        }
    }
}

/// Dimensionless (`--gamma-bar … --alpha …`) or SI (`--et … --gamma … --rs … --rf …`)
/// input of the macro model.
#[derive(Args, Clone, Copy)]
pub struct MacroParams {
    /// Γ = γ/Et, dimensionless input.
    #[arg(long, allow_hyphen_values = true)]
    gamma_bar: Option<f64>,
    /// 𝒯_pre = T_pre/Et; omitted: no pretension.
    #[arg(long, allow_hyphen_values = true)]
    t_pre_bar: Option<f64>,
    /// P = p R_s/Et; omitted: no pressure.
    #[arg(long, allow_hyphen_values = true)]
    p_bar: Option<f64>,
    /// α = R_s/R_f.
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<f64>,
    #[command(flatten)]
    si: Si,
}

impl MacroParams {
    /// The parameters as given.
    pub fn raw(&self) -> RawMacro {
        let si = self.si;
        RawMacro {
            gamma_bar: self.gamma_bar,
            t_pre_bar: self.t_pre_bar,
            p_bar: self.p_bar,
            alpha: self.alpha,
            et: si.et,
            gamma: si.gamma,
            rs: si.rs,
            rf: si.rf,
            t_pre: si.t_pre,
            p: si.p,
            nu: si.nu,
        }
    }
}

/// The measured force and the known inputs of `tabor infer`: numbers in SI
/// units or with a unit, each optionally with an uncertainty
/// (`--et "340 ± 20"`, `"340+-20 N/m"`, `"340 ± 5%"`).
#[derive(Args, Clone)]
pub struct InferParams {
    /// Measured pull-off force, tensile magnitude (N, or with a unit: "279.6 nN").
    #[arg(long, allow_hyphen_values = true)]
    force: Option<String>,
    /// In-plane stiffness Et (N/m).
    #[arg(long, allow_hyphen_values = true)]
    et: Option<String>,
    /// Adhesion energy γ (J/m²), when Et or T_pre is the unknown.
    #[arg(long, allow_hyphen_values = true)]
    gamma: Option<String>,
    /// Sphere radius R_s (m).
    #[arg(long, allow_hyphen_values = true)]
    rs: Option<String>,
    /// Membrane (hole) radius R_f (m).
    #[arg(long, allow_hyphen_values = true)]
    rf: Option<String>,
    /// LJ equilibrium spacing z0 (m).
    #[arg(long, allow_hyphen_values = true)]
    z0: Option<String>,
    /// Pretension T_pre (N/m; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    t_pre: Option<String>,
    /// Pressure p (Pa; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    p: Option<String>,
    /// Poisson ratio (default 0.165).
    #[arg(long, allow_hyphen_values = true)]
    nu: Option<String>,
    /// Traction law: lj-3-9 (default), lj:N,M or morse:RANGE.
    #[arg(long)]
    law: Option<String>,
    /// A plate's bending stiffness D (N·m, or with a unit: "1.4 eV"; exact); omitted: the membrane.
    #[arg(long, allow_hyphen_values = true)]
    bending_stiffness: Option<String>,
}

impl InferParams {
    /// The inputs as given.
    pub fn raw(&self, unknown: Option<Unknown>, tol: Option<f64>) -> RawInfer {
        let values = [
            (Field::Et, &self.et),
            (Field::Gamma, &self.gamma),
            (Field::Rs, &self.rs),
            (Field::Rf, &self.rf),
            (Field::Z0, &self.z0),
            (Field::TPre, &self.t_pre),
            (Field::P, &self.p),
            (Field::Nu, &self.nu),
        ]
        .into_iter()
        .filter_map(|(f, v)| v.clone().map(|v| (f, v)))
        .collect();
        RawInfer {
            force: self.force.clone(),
            values,
            unknown,
            law: self.law.clone(),
            tol,
            unit_optional: true,
            bending_stiffness: self.bending_stiffness.clone(),
        }
    }
}
