//! A sweep's rows depend on its inputs only: ascending or descending, on one
//! thread or two, every row is the same (the schedule of cold and warm
//! points is fixed by the range, not by `--jobs` or thread timing), and a
//! descending sweep lands on the same pull-off as a cold one.

use tabor_models::tabor::Dimensionless;
use tabor_validation::run::{pull_off, sweep_job, Input, Swept};

fn base() -> Dimensionless {
    Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

fn rows(range: (f64, f64, usize), jobs: usize, name: &str) -> Vec<String> {
    let out = std::env::temp_dir().join(format!(
        "tabor-sweep-threads-{name}-{}.csv",
        std::process::id()
    ));
    sweep_job(base(), Swept::LambdaE, range, &out, jobs, true).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    std::fs::remove_file(&out).unwrap();
    text.lines().skip(1).map(String::from).collect()
}

#[test]
fn direction_and_jobs_do_not_change_the_rows() {
    // Nine points across the disc/split switch at λ = 0.1.
    let up_two = rows((0.01, 1.0, 9), 2, "up2");
    let up_one = rows((0.01, 1.0, 9), 1, "up1");
    let mut down_one = rows((1.0, 0.01, 9), 1, "down1");
    down_one.reverse();
    assert_eq!(up_two.len(), 9);
    assert_eq!(up_two, up_one);
    assert_eq!(up_two, down_one);
}

#[test]
fn a_descending_sweep_finds_the_cold_pull_off() {
    // Regression: from λ_E = 1 straight down to 0.1, the warm fold solve
    // landed on a stationary force of the unstable branch (1.4676).
    let rows = rows((1.0, 0.1, 2), 1, "decade");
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
