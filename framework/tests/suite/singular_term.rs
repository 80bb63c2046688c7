//! scipy's singular term `S` (`y' = S y / x + f`): Emden's equation
//! `y'' + (2/x) y' + y⁵ = 0`, `y'(0) = 0`, `y(1) = √(3/4)`, exact
//! `y = (1 + x²/3)^(−1/2)`, written with `S = [[0, 0], [0, −2]]` and no
//! hand-written limit, against the same equation with the limit by hand.

use approx::assert_relative_eq;
use tabor_framework::error::SolveError;
use tabor_framework::prelude::*;

/// Emden's equation: with `singular`, `f = (y₁, −y₀⁵)` and `S`; otherwise
/// `y₁' = −2y₁/x − y₀⁵` with the limit `−y₀⁵/3` at `x = 0` by hand.
/// `slope_a` is the boundary value `y'(0)` (0 for Emden's problem).
struct Emden {
    singular: bool,
    slope_a: f64,
}

impl Model for Emden {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn singular_term(&self) -> Option<Vec<f64>> {
        self.singular.then(|| vec![0.0, 0.0, 0.0, -2.0])
    }
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        let y5 = y[0] * y[0] * y[0] * y[0] * y[0];
        dy[0] = y[1];
        dy[1] = if self.singular {
            -y5
        } else if x == 0.0 {
            -y5 / 3.0
        } else {
            -y[1] * (2.0 / x) - y5
        };
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[1] - self.slope_a;
        r[1] = yb[0] - 0.75_f64.sqrt();
    }
}

fn exact(x: f64) -> f64 {
    (1.0 + x * x / 3.0).powf(-0.5)
}

const SCHEMES: [Scheme; 3] = [
    Scheme::Collocation,
    Scheme::FiniteDifference,
    Scheme::Gauss { points: 3 },
];

fn problem(singular: bool, scheme: Scheme, intervals: usize) -> BvpProblem<Emden> {
    let mesh = Mesh::uniform(0.0, 1.0, intervals).unwrap();
    let model = Emden {
        singular,
        slope_a: 0.0,
    };
    BvpProblem::new(model, scheme, mesh).unwrap()
}

fn guess(_: f64) -> Vec<f64> {
    vec![0.75_f64.sqrt(), 1e-4]
}

#[test]
fn scipy_tolerance_is_met_without_a_hand_written_limit() {
    // scipy's test: 5 nodes, tol 1e-3, y within rtol 1e-5 of the exact
    // solution at the nodes. The box scheme (order 2) meets the residual
    // tolerance on a mesh where y is 2.8e-4 off at x = 0: it is held to 1e-3.
    for (scheme, rtol) in [(SCHEMES[0], 1e-5), (SCHEMES[1], 1e-3), (SCHEMES[2], 1e-5)] {
        let mut p = problem(true, scheme, 4);
        let refined = p
            .solve_adaptive(
                &Guess::Function(&guess),
                &NewtonOptions::default(),
                1e-3,
                1000,
            )
            .unwrap();
        assert!(refined.worst_estimate <= 1e-3, "{scheme:?}");
        let s = &refined.solution;
        for (&x, y) in s.mesh.nodes().iter().zip(s.state(0)) {
            assert_relative_eq!(y, exact(x), max_relative = rtol);
        }
        assert!((s.at(0.37)[0] - exact(0.37)).abs() < rtol, "{scheme:?}");
    }
}

#[test]
fn the_derived_limit_is_the_hand_written_one() {
    // Same discrete equations: the solutions agree to rounding, on every
    // scheme, and so do their residual estimates (which read f at x = 0).
    for scheme in SCHEMES {
        let (with_s, by_hand) = (problem(true, scheme, 16), problem(false, scheme, 16));
        let options = NewtonOptions::default();
        let a = with_s.solve(&Guess::Function(&guess), &options).unwrap();
        let b = by_hand.solve(&Guess::Function(&guess), &options).unwrap();
        for (u, v) in a.values.iter().zip(&b.values) {
            assert!((u - v).abs() < 1e-13, "{scheme:?}: {u} vs {v}");
        }
        let ea = with_s.residual_estimate(&a).unwrap();
        let eb = by_hand.residual_estimate(&b).unwrap();
        for (u, v) in ea.iter().zip(&eb) {
            assert_relative_eq!(*u, *v, max_relative = 1e-8);
        }
        assert!(ea.iter().all(|e| e.is_finite()));
    }
}

#[test]
fn a_solution_transfers_to_a_new_mesh_through_the_limit() {
    // `Guess::Solution` interpolates with the scheme's slopes, f at x = 0
    // included: the transferred guess is finite and as accurate as the
    // coarse solution.
    for scheme in SCHEMES {
        let coarse = problem(true, scheme, 8);
        let s = coarse
            .solve(&Guess::Function(&guess), &NewtonOptions::default())
            .unwrap();
        let fine = problem(true, scheme, 24);
        let values = fine.nodal_values(&Guess::Solution(&s)).unwrap();
        for (i, &x) in fine.mesh.nodes().iter().enumerate() {
            assert!((values[2 * i] - exact(x)).abs() < 1e-3, "{scheme:?} at {x}");
            assert!(values[2 * i + 1].is_finite());
        }
    }
}

#[test]
fn boundary_rows_that_miss_the_regularity_condition_are_refused() {
    // y'(0) = 0.1 contradicts S y(0) = (0, −2 y'(0)) = 0.
    let mesh = Mesh::uniform(0.0, 1.0, 16).unwrap();
    let model = Emden {
        singular: true,
        slope_a: 0.1,
    };
    let problem = BvpProblem::new(model, Scheme::Collocation, mesh).unwrap();
    match problem.solve(&Guess::Function(&guess), &NewtonOptions::default()) {
        Err(e @ SolveError::Irregular { violation, .. }) => {
            assert!(violation > 0.05, "{violation}");
            assert!(e.to_string().contains("S y(a) = 0"), "{e}");
        }
        other => panic!("an irregular solution was returned: {other:?}"),
    }
}
