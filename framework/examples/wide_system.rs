//! A wide system: scipy's `test_big_problem_with_parameters`, `n / 4` pairs
//! of eigenproblems `u'' = −p₀² u` and `v'' = −p₁² v` on `[0, π]` with
//! `u(0) = u(π) = v(0) = v(π) = 0` and `u'(0) = v'(0) = 1` for the first
//! pair: `n` states, two unknown parameters, exact solution `sin x`,
//! `p = (1, 1)`.
//!
//! `cargo run --release -p tabor-framework --example wide_system -- [--states N]
//! [--intervals N] [--solves K]` times `K` solves of the same problem (a
//! sweep of repeated solves, as a user writes one) with the banded and the
//! sparse linear solver, and prints milliseconds per solve. Defaults: 60
//! states, 100 intervals, 20 solves.

use std::time::Instant;

use tabor_framework::linalg::LinearAlgebra;
use tabor_framework::prelude::*;

/// The system with `states` states (a multiple of 4).
#[derive(Clone, Copy)]
struct Wide {
    states: usize,
}

impl Model for Wide {
    fn states(&self) -> usize {
        self.states
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, std::f64::consts::PI)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("p0", 1.2), Parameter::new("p1", 0.8)]
    }
    fn boundary_conditions(&self) -> usize {
        self.states + 2
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        for k in 0..self.states / 2 {
            dy[2 * k] = y[2 * k + 1];
            let w = if k % 2 == 0 { p[0] } else { p[1] };
            dy[2 * k + 1] = -(w * w) * y[2 * k];
        }
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        for k in 0..self.states / 2 {
            r[2 * k] = ya[2 * k];
            r[2 * k + 1] = yb[2 * k];
        }
        r[self.states] = ya[1] - 1.0;
        r[self.states + 1] = ya[3] - 1.0;
    }
}

/// The command line: `--states`, `--intervals`, `--solves`.
fn parse(mut words: impl Iterator<Item = String>) -> (usize, usize, usize) {
    let (mut states, mut intervals, mut solves) = (60, 100, 20);
    while let Some(flag) = words.next() {
        let value = words.next().and_then(|v| v.parse::<usize>().ok());
        let (slot, min) = match flag.as_str() {
            "--states" => (&mut states, 4),
            "--intervals" => (&mut intervals, 1),
            "--solves" => (&mut solves, 1),
            _ => {
                eprintln!("error: unknown flag {flag} (known: --states, --intervals, --solves)");
                std::process::exit(2);
            }
        };
        match value {
            Some(v) if v >= min && (flag != "--states" || v % 4 == 0) => *slot = v,
            _ => {
                eprintln!("error: {flag} needs an integer ≥ {min} (a multiple of 4 for --states)");
                std::process::exit(2);
            }
        }
    }
    (states, intervals, solves)
}

/// A problem of `states` states on `intervals` intervals with both
/// parameters free.
fn problem(states: usize, intervals: usize) -> Result<BvpProblem<Wide>, SetupError> {
    let mesh = Mesh::uniform(0.0, std::f64::consts::PI, intervals)?;
    let mut problem = BvpProblem::new(Wide { states }, Scheme::Collocation, mesh)?;
    problem.free("p0")?;
    problem.free("p1")?;
    Ok(problem)
}

/// The guess of scipy's test: `y₀ = 1` for every even state... here the
/// slopes `cos x` and values `x (π − x) / π`, far enough from `sin x` to
/// take several Newton iterations.
fn guess(states: usize) -> impl Fn(f64) -> Vec<f64> {
    move |x| {
        (0..states)
            .map(|j| {
                if j % 2 == 0 {
                    x * (std::f64::consts::PI - x) / std::f64::consts::PI
                } else {
                    x.cos()
                }
            })
            .collect()
    }
}

/// Milliseconds per solve over `solves` solves and the worst error against `sin x`.
fn time(
    problem: &BvpProblem<Wide>,
    policy: LinearAlgebra,
    solves: usize,
) -> Result<(f64, f64), SolveError> {
    let options = NewtonOptions {
        linear_algebra: policy,
        ..NewtonOptions::default()
    };
    let start = guess(problem.model().states());
    let clock = Instant::now();
    let mut solution = None;
    for _ in 0..solves {
        solution = Some(problem.solve(&Guess::Function(&start), &options)?);
    }
    let ms = clock.elapsed().as_secs_f64() * 1e3 / solves as f64;
    let error = solution.map_or(f64::NAN, |s| {
        s.mesh
            .nodes()
            .iter()
            .enumerate()
            .map(|(i, &x)| (s.values[i * s.states] - x.sin()).abs())
            .fold(0.0, f64::max)
    });
    Ok((ms, error))
}

fn main() {
    let (states, intervals, solves) = parse(std::env::args().skip(1));
    let problem = problem(states, intervals).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    });
    for (name, policy) in [
        ("banded", LinearAlgebra::Banded),
        ("sparse", LinearAlgebra::Sparse),
    ] {
        match time(&problem, policy, solves) {
            Ok((ms, error)) => println!(
                "{name}: {states} states, {intervals} intervals: {ms:.3} ms per solve \
                 ({solves} solves), max |y0 - sin x| = {error:.2e}"
            ),
            Err(e) => {
                eprintln!("error: {name}: {e}");
                std::process::exit(1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both paths find `sin x` and `p = (1, 1)` to the scheme's accuracy.
    #[test]
    fn both_paths_find_the_eigenfunctions() {
        let problem = problem(16, 40).unwrap();
        for policy in [LinearAlgebra::Banded, LinearAlgebra::Sparse] {
            let (_, error) = time(&problem, policy, 2).unwrap();
            assert!(error < 1e-5, "{policy:?}: {error}");
        }
        let s = problem
            .solve(&Guess::Function(&guess(16)), &NewtonOptions::default())
            .unwrap();
        assert!((s.params[0] - 1.0).abs() < 1e-6 && (s.params[1] - 1.0).abs() < 1e-6);
    }
}
