//! Measured orders of convergence on manufactured solutions, uniform and
//! graded meshes: FD (box) 2 ± 0.15, collocation ≥ 4 − 0.2 (issue targets).

use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::{LinearPair, PolarNonlinear};

const FD_ORDER: (f64, f64) = (1.85, 2.15);
const COLLOCATION_MIN_ORDER: f64 = 3.8;

fn error<M: Model + Clone>(
    model: &M,
    scheme: Scheme,
    mesh: Mesh,
    exact: impl Fn(f64) -> Vec<f64>,
) -> f64 {
    let problem = BvpProblem::new(model.clone(), scheme, mesh).unwrap();
    let guess = |x: f64| exact(x).iter().map(|v| v * 0.9 + 0.05).collect::<Vec<_>>();
    // Newton's own error must lie far below the discretisation error it
    // measures (≈ 5e-11 for collocation on 80 intervals); the default step
    // tolerance, 1e-9 of each state's size, does not.
    let newton = NewtonOptions {
        relative_tolerance: 1e-13,
        ..NewtonOptions::default()
    };
    let solution = problem.solve(&Guess::Function(&guess), &newton).unwrap();
    let m = solution.states;
    let mut worst = 0.0_f64;
    for (i, &x) in solution.mesh.nodes().iter().enumerate() {
        for (j, e) in exact(x).iter().enumerate() {
            worst = worst.max((solution.values[i * m + j] - e).abs());
        }
    }
    worst
}

fn order<M: Model + Clone>(
    model: &M,
    scheme: Scheme,
    graded: bool,
    exact: impl Fn(f64) -> Vec<f64> + Copy,
) -> f64 {
    let mesh = |n: usize| {
        if graded {
            Mesh::graded(0.0, 1.0, n, 0.0, 0.2).unwrap()
        } else {
            Mesh::uniform(0.0, 1.0, n).unwrap()
        }
    };
    let (coarse, fine) = (40, 80);
    let e1 = error(model, scheme, mesh(coarse), exact);
    let e2 = error(model, scheme, mesh(fine), exact);
    let p = (e1 / e2).log2();
    eprintln!("{scheme:?} graded={graded}: errors {e1:.3e} -> {e2:.3e}, order {p:.3}");
    p
}

#[test]
fn linear_pair_orders() {
    let exact = |x: f64| LinearPair::exact(x).to_vec();
    for graded in [false, true] {
        let fd = order(&LinearPair, Scheme::FiniteDifference, graded, exact);
        assert!(
            fd > FD_ORDER.0 && fd < FD_ORDER.1,
            "FD order {fd} (graded {graded})"
        );
        let col = order(&LinearPair, Scheme::Collocation, graded, exact);
        assert!(
            col > COLLOCATION_MIN_ORDER,
            "collocation order {col} (graded {graded})"
        );
    }
}

#[test]
fn singular_nonlinear_orders() {
    let exact = |x: f64| PolarNonlinear::exact(x).to_vec();
    for graded in [false, true] {
        let fd = order(&PolarNonlinear, Scheme::FiniteDifference, graded, exact);
        assert!(
            fd > FD_ORDER.0 && fd < FD_ORDER.1,
            "FD order {fd} (graded {graded})"
        );
        let col = order(&PolarNonlinear, Scheme::Collocation, graded, exact);
        assert!(
            col > COLLOCATION_MIN_ORDER,
            "collocation order {col} (graded {graded})"
        );
    }
}
