//! A sweep on two threads (from both ends, meeting in the middle) writes the
//! same rows as one thread: every point once, in order, with the same F_c.

use tabor_models::tabor::Dimensionless;
use tabor_validation::run::{sweep_job, Swept};

fn rows(jobs: usize, name: &str) -> Vec<Vec<f64>> {
    let base = Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let out = std::env::temp_dir().join(format!(
        "tabor-sweep-threads-{name}-{}.csv",
        std::process::id()
    ));
    // Nine points across the disc/split switch at λ = 0.1, so that both
    // directions change geometry on their way.
    sweep_job(base, Swept::LambdaE, (0.01, 1.0, 9), &out, jobs, true).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    std::fs::remove_file(&out).unwrap();
    text.lines()
        .skip(1)
        .map(|line| line.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn two_ends_give_the_rows_of_one() {
    let (one, two) = (rows(1, "one"), rows(2, "two"));
    assert_eq!(one.len(), 9);
    assert_eq!(two.len(), 9);
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a[0], b[0], "λ_E out of order");
        // F_c from a warm start in either direction, or a cold one, agrees
        // to well within its own error estimate (a few 1e-8).
        assert!(
            (a[2] - b[2]).abs() <= 1e-7 * a[2],
            "λ_E = {}: {} vs {}",
            a[0],
            a[2],
            b[2]
        );
    }
    // The top point came from the downward sweep (a cold start there), not
    // warm from below as on one thread.
    let warm = |rows: &[Vec<f64>]| rows.last().unwrap()[5];
    assert_eq!(warm(&one), 1.0);
    assert_eq!(warm(&two), 0.0);
}
