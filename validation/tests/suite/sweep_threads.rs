//! A sweep's rows depend on its inputs only: ascending or descending, on one
//! thread or two, every row is the same (the schedule of cold and warm
//! points is fixed by the range, not by `--jobs` or thread timing), and a
//! descending sweep lands on the same pull-off as a cold one.

use tabor_models::app::{pull_off, sweep, Cancel, Input, SweepSpec, Swept};
use tabor_models::tabor::Dimensionless;

fn base() -> Dimensionless {
    Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

/// The CSV lines of the rows of a λ_E sweep over `range` on `jobs` threads.
fn rows((from, to, points): (f64, f64, usize), jobs: usize) -> Vec<String> {
    let spec = SweepSpec {
        base: base(),
        structure: Default::default(),
        law: Default::default(),
        parameter: Swept::LambdaE,
        from,
        to,
        points,
    };
    let outcome = sweep(&spec, jobs, &Cancel::new(), &mut |_| true).unwrap();
    assert!(outcome.failure.is_none() && !outcome.cancelled);
    let mut csv = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(vec![]);
    for row in &outcome.rows {
        csv.serialize(row).unwrap();
    }
    let text = String::from_utf8(csv.into_inner().unwrap()).unwrap();
    text.lines().map(String::from).collect()
}

#[test]
fn direction_and_jobs_do_not_change_the_rows() {
    // Nine points across the disc/split switch at λ = 0.1.
    let up_two = rows((0.01, 1.0, 9), 2);
    let up_one = rows((0.01, 1.0, 9), 1);
    let mut down_one = rows((1.0, 0.01, 9), 1);
    down_one.reverse();
    assert_eq!(up_two.len(), 9);
    assert_eq!(up_two, up_one);
    assert_eq!(up_two, down_one);
}

#[test]
fn a_descending_sweep_finds_the_cold_pull_off() {
    // Regression: from λ_E = 1 straight down to 0.1, the warm fold solve
    // landed on a stationary force of the unstable branch (1.4676).
    let rows = rows((1.0, 0.1, 2), 1);
    let last: Vec<f64> = rows[1].split(',').map(|v| v.parse().unwrap()).collect();
    let cold = pull_off(
        &Input::from_dimensionless(Dimensionless {
            lambda_e: 0.1,
            ..base()
        })
        .unwrap(),
    )
    .unwrap()
    .0;
    approx::assert_relative_eq!(last[2], cold.f_c, max_relative = 1e-6);
}
