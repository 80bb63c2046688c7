//! The box of `box_grid`: its command line, its points and which of them run.

use std::path::PathBuf;

use clap::Parser;

/// Command line (every axis of the box is a comma-separated list; `inf`
/// means no pretension or no pressure).
#[derive(Parser)]
#[command(
    about = "Run the input box and classify every outcome",
    allow_negative_numbers = true
)]
pub struct Cli {
    /// λ_E values.
    #[arg(long, value_delimiter = ',')]
    lambda_e: Option<Vec<f64>>,
    /// λ_T values.
    #[arg(long, value_delimiter = ',')]
    lambda_t: Option<Vec<f64>>,
    /// λ_p values.
    #[arg(long, value_delimiter = ',')]
    lambda_p: Option<Vec<f64>>,
    /// 𝓡_f values.
    #[arg(long, value_delimiter = ',')]
    rf_bar: Option<Vec<f64>>,
    /// Poisson ratio.
    #[arg(long, default_value_t = 0.165)]
    nu: f64,
    /// A 3×2×2×2 box instead of the full one (axes given explicitly still win).
    #[arg(long)]
    quick: bool,
    /// Only these grid indices.
    #[arg(long, value_delimiter = ',')]
    only: Option<Vec<usize>>,
    /// Only every N-th grid index (0, N, 2N, …).
    #[arg(long)]
    every: Option<usize>,
    /// At most N points (the first N of the selection).
    #[arg(long)]
    limit: Option<usize>,
    /// Threads the points are spread over (rows stay in input order).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// CSV output, one row per point, written as the points finish in order.
    #[arg(long, default_value = "tabor-out/box_grid.csv")]
    pub out: PathBuf,
    /// Also compute F_c from spacings h/2 … h/2^K for every `ok` point.
    #[arg(long, num_args = 0..=1, default_missing_value = "2")]
    pub refine: Option<u32>,
    /// CSV output of the refinement audit.
    #[arg(long, default_value = "tabor-out/box_grid_refine.csv")]
    pub refine_out: PathBuf,
}

/// One input of the box.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    /// Index in the full product grid.
    pub index: usize,
    /// λ_E.
    pub lambda_e: f64,
    /// λ_T (infinite: no pretension).
    pub lambda_t: f64,
    /// λ_p (infinite: no pressure).
    pub lambda_p: f64,
    /// 𝓡_f.
    pub rf_bar: f64,
    /// ν.
    pub nu: f64,
}

/// The box: the given axes, else the quick preset or the documented defaults.
pub fn grid(cli: &Cli) -> Vec<Point> {
    let inf = f64::INFINITY;
    let pick = |given: &Option<Vec<f64>>, quick: &[f64], full: &[f64]| {
        given
            .clone()
            .unwrap_or_else(|| if cli.quick { quick } else { full }.to_vec())
    };
    let le = pick(
        &cli.lambda_e,
        &[1e-2, 1.0, 100.0],
        &[1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3],
    );
    let lt = pick(&cli.lambda_t, &[0.1, inf], &[1e-3, 0.1, 10.0, 1e3, inf]);
    let lp = pick(&cli.lambda_p, &[10.0, inf], &[1e-3, 0.1, 10.0, 1e3, inf]);
    let rf = pick(&cli.rf_bar, &[10.0, 1e3], &[10.0, 1e3, 1e5]);
    let mut points = Vec::new();
    for &lambda_e in &le {
        for &lambda_t in &lt {
            for &lambda_p in &lp {
                for &rf_bar in &rf {
                    points.push(Point {
                        index: points.len(),
                        lambda_e,
                        lambda_t,
                        lambda_p,
                        rf_bar,
                        nu: cli.nu,
                    });
                }
            }
        }
    }
    points
}

/// The selected points: `--only`, then `--every`, then `--limit`.
pub fn select(cli: &Cli, points: Vec<Point>) -> Vec<Point> {
    points
        .into_iter()
        .filter(|p| cli.only.as_ref().is_none_or(|only| only.contains(&p.index)))
        .filter(|p| cli.every.is_none_or(|n| p.index % n.max(1) == 0))
        .take(cli.limit.unwrap_or(usize::MAX))
        .collect()
}
