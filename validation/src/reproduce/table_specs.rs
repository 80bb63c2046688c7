//! Which reference files make up each pull-off table figure, the inputs
//! of their points, and the tolerance each is compared to.
//!
//! Tolerances (relative, on F_c), from the authors' grids
//! (`reference/METHOD_NOTES.md` §3, §8–9):
//! * 5e-4 for their uniform n = 6000 runs (Fig 4a, 𝓡_f = 20 and 100), whose
//!   values sit up to 2e-4 above converged ones;
//! * 3e-3 for Fig 4a at 𝓡_f = 500 (dR = 0.05: 1.30364 against the converged
//!   1.30090 at λ_E = 1, 2.1e-3);
//! * 1e-2 for their dR = 0.1 runs (𝓡_f = 500 in Figs 6a and 7), "about
//!   0.5 % off" with a contact radius of ~10 nodes;
//! * 2e-3 (the default 0.2 %) everywhere else (n = 5000 with the
//!   first-order closure of Fig 7), plus, in Fig 8a, the sampling loss of
//!   their H step of 0.02 at the sharp Bradley-side peaks: 2.8e-3 (see
//!   [`FIG8_TOL`]).

use tabor_models::tabor::Dimensionless;

use super::part::TableFigure;
use crate::exit::JobError;
use crate::reference::{reference_dir, Table};

/// Fig 8a tolerance: 0.2 % plus the sampling loss of their H step of 0.02
/// at the sharpest (Bradley) peak, |F''| ΔH²/8 = 32 · 0.02²/8 = 1.6e-3 of
/// F ≈ 2, i.e. 8e-4 relative (F'' = −2 t′(1) = −32 for the rigid membrane).
pub const FIG8_TOL: f64 = 2.8e-3;

/// Poisson ratio of every authors' run (graphene).
const NU: f64 = 0.165;

/// One reference file to reproduce.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The figure.
    pub figure: TableFigure,
    /// Reference file name.
    pub file: String,
    /// Name of the plotted x quantity.
    pub x_name: &'static str,
    /// The plotted x of each point.
    pub x: Vec<f64>,
    /// Inputs of each point.
    pub inputs: Vec<Dimensionless>,
    /// Their F_c (NaN where not to be compared).
    pub theirs: Vec<f64>,
    /// Relative tolerance on F_c.
    pub tolerance: f64,
    /// Membrane radius 𝓡_f.
    pub rf_bar: f64,
    /// The authors' grid spacing dR (METHOD_NOTES §3).
    pub grid: f64,
}

/// The value after `_key_` in a file name, e.g. `Rf` in `..._Rf_100_...`.
fn name_value(file: &str, key: &str) -> Result<f64, JobError> {
    let stem = file.trim_end_matches(".csv");
    let parts: Vec<&str> = stem.split('_').collect();
    parts
        .windows(2)
        .find(|w| w[0] == key)
        .and_then(|w| w[1].parse().ok())
        .ok_or_else(|| JobError::Input(format!("{file}: no `{key}` value in the name")))
}

/// Reference files whose names start with `prefix`, sorted.
fn files(prefix: &str) -> Result<Vec<String>, JobError> {
    let dir = reference_dir();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| JobError::Input(format!("{}: {e}", dir.display())))?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.starts_with(prefix) && n.ends_with(".csv"))
        .collect();
    names.sort();
    Ok(names)
}

fn input(lambda_e: f64, lambda_t: f64, lambda_p: f64, rf_bar: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t,
        lambda_p,
        rf_bar,
        nu: NU,
    }
}

fn read(file: &str) -> Result<Table, JobError> {
    Table::read(file).map_err(JobError::Input)
}

fn column(table: &Table, file: &str, name: &str) -> Result<Vec<f64>, JobError> {
    table
        .column(name)
        .map_err(|e| JobError::Input(format!("{file}: {e}")))
}

/// What a reference file of `figure` gives: the plotted x (and its name),
/// the inputs of its points, and which are valid (1) for comparison.
type Columns = (&'static str, Vec<f64>, Vec<Dimensionless>, Vec<f64>);

/// The columns of `file` (a table of `figure`, membrane radius `rf`).
fn columns(figure: TableFigure, file: &str, table: &Table, rf: f64) -> Result<Columns, JobError> {
    let inf = f64::INFINITY;
    let col = |name: &str| column(table, file, name);
    Ok(match figure {
        TableFigure::Fig4a => {
            let le = col("lambda_E")?;
            let inputs = le.iter().map(|&l| input(l, inf, inf, rf)).collect();
            ("lambda_E", le, inputs, col("valid")?)
        }
        // One sub-parameter varied, λ_E from the file name.
        TableFigure::Fig6a => {
            let le = name_value(file, "lambdaE")?;
            let x = col("lambda_T")?;
            let inputs = x.iter().map(|&v| input(le, v, inf, rf)).collect();
            let n = x.len();
            ("lambda_T", x, inputs, vec![1.0; n])
        }
        TableFigure::Fig7 => {
            let le = name_value(file, "lambdaE")?;
            let x = col("lambda_p")?;
            let inputs = x.iter().map(|&v| input(le, inf, v, rf)).collect();
            let n = x.len();
            ("lambda_p", x, inputs, vec![1.0; n])
        }
        TableFigure::Fig8a => {
            let (le, lt, lp) = (col("lambda_E")?, col("lambda_T")?, col("lambda_p")?);
            let inputs = (0..le.len())
                .map(|k| input(le[k], lt[k], lp[k], rf))
                .collect();
            let n = le.len();
            ("lambda", col("lambda")?, inputs, vec![1.0; n])
        }
    })
}

/// The relative tolerance on F_c of a file of `figure` at 𝓡_f = `rf`
/// (see the module docs).
fn tolerance(figure: TableFigure, rf: f64) -> f64 {
    match (figure, rf >= 500.0) {
        (TableFigure::Fig4a, false) => 5e-4,
        (TableFigure::Fig4a, true) => 3e-3,
        (TableFigure::Fig6a | TableFigure::Fig7, false) => 2e-3,
        (TableFigure::Fig6a | TableFigure::Fig7, true) => 1e-2,
        (TableFigure::Fig8a, _) => FIG8_TOL,
    }
}

/// The authors' number of grid intervals n (METHOD_NOTES §3): 6000
/// (𝓡_f = 20, 100) and 10000 (500) in Fig 4a, the script's 14000 in Fig 6a
/// except 5000 at 𝓡_f = 500, 5000 in Figs 7, 8.
fn intervals(figure: TableFigure, rf: f64) -> f64 {
    match (figure, rf >= 500.0) {
        (TableFigure::Fig4a, false) => 6000.0,
        (TableFigure::Fig4a, true) => 10000.0,
        (TableFigure::Fig6a, false) => 14000.0,
        _ => 5000.0,
    }
}

/// The specs of one figure.
///
/// # Errors
/// [`JobError::Input`] for unreadable or unexpected reference files.
pub fn specs(figure: TableFigure) -> Result<Vec<Spec>, JobError> {
    files(figure.prefix())?
        .into_iter()
        .map(|file| {
            let table = read(&file)?;
            let rf = name_value(&file, "Rf")?;
            let theirs = column(&table, &file, "F_c")?;
            let (x_name, x, inputs, valid) = columns(figure, &file, &table, rf)?;
            let theirs = theirs
                .iter()
                .zip(&valid)
                .map(|(&f, &v)| if v == 1.0 { f } else { f64::NAN })
                .collect();
            Ok(Spec {
                figure,
                file,
                x_name,
                x,
                inputs,
                theirs,
                tolerance: tolerance(figure, rf),
                rf_bar: rf,
                grid: rf / intervals(figure, rf),
            })
        })
        .collect()
}
