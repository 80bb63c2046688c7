//! The dual-number Jacobian equals a central finite-difference Jacobian
//! (relative 1e-6) on random states, for every framework model, including
//! the extended fold system built from them.

use tabor_framework::continuation::fold::extended_problem;
use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::{Eigenvalue, LinearPair, PolarNonlinear};
use tabor_framework::testing::{check_jacobian, Bratu, Gelfand};

const JAC_RTOL: f64 = 1e-6; // issue target

/// Deterministic pseudo-random numbers in [-1, 1] (xorshift).
fn random(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        })
        .collect()
}

fn check<M: Model + Clone>(model: M, free: &[&str], scheme: Scheme) {
    let mesh = Mesh::graded(0.0, 1.0, 12, 0.0, 0.3).unwrap();
    let mut problem = BvpProblem::new(model, scheme, mesh).unwrap();
    for f in free {
        problem.free(f).unwrap();
    }
    let active = problem.free_parameters().to_vec();
    let system = problem.discretised(&active);
    for seed in 1..4 {
        let mut u = random(system.columns(), seed);
        // keep parameters positive and O(1)
        let k = active.len();
        let n = u.len();
        for v in &mut u[n - k..] {
            *v = 1.0 + v.abs();
        }
        let err = check_jacobian(&system, &u);
        assert!(err < JAC_RTOL, "seed {seed}: {err:e}");
    }
}

#[test]
fn every_framework_model() {
    let gauss = (2..=7).map(|points| Scheme::Gauss { points });
    for scheme in [Scheme::Collocation, Scheme::FiniteDifference]
        .into_iter()
        .chain(gauss)
    {
        check(Bratu, &[], scheme);
        check(Gelfand, &[], scheme);
        check(LinearPair, &[], scheme);
        check(PolarNonlinear, &[], scheme);
        check(Eigenvalue, &["mu"], scheme);
    }
}

#[test]
fn extended_fold_system() {
    for scheme in [Scheme::Collocation, Scheme::Gauss { points: 3 }] {
        let mesh = Mesh::uniform(0.0, 1.0, 8).unwrap();
        let problem = BvpProblem::new(Gelfand, scheme, mesh).unwrap();
        let extended = extended_problem(&problem, "lambda").unwrap();
        let active = extended.free_parameters().to_vec();
        let system = extended.discretised(&active);
        let mut u = random(system.columns(), 7);
        let n = u.len();
        u[n - 1] = 2.0;
        assert!(check_jacobian(&system, &u) < JAC_RTOL, "{scheme:?}");
    }
}

/// The product `J v` by one residual in dual numbers (the Gauss stages
/// carried through their chord steps) equals the assembled Jacobian's.
#[test]
fn gauss_jacobian_product() {
    use tabor_framework::newton::NonlinearSystem;
    let mesh = Mesh::graded(0.0, 1.0, 10, 0.0, 0.3).unwrap();
    let mut problem = BvpProblem::new(Eigenvalue, Scheme::Gauss { points: 5 }, mesh).unwrap();
    problem.free("mu").unwrap();
    let active = problem.free_parameters().to_vec();
    let system = problem.discretised(&active);
    let (u, v) = (random(system.columns(), 3), random(system.columns(), 4));
    let mut jac = system.new_jacobian();
    system.jacobian(&u, &mut jac);
    let (mut assembled, mut product) = (vec![0.0; jac.rows()], vec![0.0; jac.rows()]);
    jac.apply(&v, &mut assembled);
    system.jacobian_product(&u, &v, &mut product);
    for (a, b) in assembled.iter().zip(&product) {
        assert!((a - b).abs() <= 1e-12 * (1.0 + a.abs()), "{a} vs {b}");
    }
}
