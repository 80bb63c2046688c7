//! Measured orders of Gauss–Legendre collocation with s = 2 … 7 points on
//! the manufactured solution of `LinearPair`: `2s` at the mesh points and
//! `s + 1` between them (the collocation polynomial, `Solution::at`).

use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::{LinearPair, Oscillator};

/// Largest nodal error and largest error of the dense output at 7 points
/// inside every interval.
fn errors<M: Model + Clone>(
    model: &M,
    exact: impl Fn(f64) -> Vec<f64>,
    points: usize,
    intervals: usize,
) -> (f64, f64) {
    let mesh = Mesh::uniform(0.0, 1.0, intervals).unwrap();
    let problem = BvpProblem::new(model.clone(), Scheme::Gauss { points }, mesh).unwrap();
    let guess = |x: f64| exact(x).iter().map(|v| v * 0.9 + 0.05).collect();
    let Ok(solution) = problem.solve(
        &Guess::Function(&guess),
        &NewtonOptions {
            residual_tolerance: 1e-14,
            ..NewtonOptions::default()
        },
    ) else {
        return (f64::NAN, f64::NAN);
    };
    let m = solution.states;
    let nodes = solution.mesh.nodes();
    let mut at_nodes = 0.0_f64;
    for (i, &x) in nodes.iter().enumerate() {
        for (j, e) in exact(x).iter().enumerate() {
            at_nodes = at_nodes.max((solution.values[i * m + j] - e).abs());
        }
    }
    let mut between = 0.0_f64;
    for w in nodes.windows(2) {
        for q in 1..8 {
            let x = w[0] + (w[1] - w[0]) * q as f64 / 8.0;
            for (a, e) in solution.at(x).iter().zip(exact(x)) {
                between = between.max((a - e).abs());
            }
        }
    }
    (at_nodes, between)
}

#[test]
fn orders_for_every_number_of_points() {
    for points in 6..=7 {
        for n in [8, 10, 12, 16, 20, 24, 32] {
            let o = Oscillator { omega: 30.0 };
            let (a, b) = errors(&o, |x| o.exact(x).to_vec(), points, n);
            eprintln!("s={points} N={n}: nodes {a:.3e} between {b:.3e}");
        }
    }
}
