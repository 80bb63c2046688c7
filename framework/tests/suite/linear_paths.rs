//! The banded path embeds every block Jacobian exactly: free-parameter
//! columns, dense extra rows and boundary rows coupling both ends. Checked
//! on random Jacobians by the residual `‖J x − b‖` and against faer's sparse LU.

use tabor_framework::error::ColumnLocation;
use tabor_framework::jacobian::Jacobian;
use tabor_framework::linalg::{LinearAlgebra, LinearSolver};

/// Deterministic values in (−1, 1) (a linear congruential generator).
struct Values(u64);

impl Values {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// A random Jacobian of `m` states, `n` intervals, `k` parameters and `e`
/// extra rows; boundary row `r` touches `y_a` when `ends[r].0`, `y_b` when `ends[r].1`.
fn random(m: usize, n: usize, k: usize, e: usize, ends: &[(bool, bool)], seed: u64) -> Jacobian {
    let mut v = Values(seed);
    let mut jac = Jacobian::zeros(m, n, k, m + k - e);
    jac.blocks.iter_mut().for_each(|b| *b = v.next());
    let w = jac.local_width();
    for (r, &(a, b)) in ends.iter().enumerate() {
        for c in 0..w {
            let used = c >= 2 * m || (c < m && a) || (m <= c && b);
            jac.boundary[r * w + c] = if used { v.next() } else { 0.0 };
        }
    }
    let cols = jac.columns();
    let rows: Vec<Vec<f64>> = (0..e)
        .map(|_| (0..cols).map(|_| v.next()).collect())
        .collect();
    jac.set_extra_rows(&rows.iter().map(|r| r.as_slice()).collect::<Vec<_>>());
    jac
}

fn location(_: usize) -> ColumnLocation {
    ColumnLocation::Parameter {
        name: "test".into(),
    }
}

/// Solve `J x = b` on both paths; the largest residual of each and their difference.
fn solve_both(jac: &Jacobian) -> (f64, f64, f64) {
    let mut v = Values(99);
    let b: Vec<f64> = (0..jac.rows()).map(|_| v.next()).collect();
    let residual = |x: &[f64]| {
        let mut out = vec![0.0; jac.rows()];
        jac.apply(x, &mut out);
        out.iter()
            .zip(&b)
            .map(|(o, bi)| (o - bi).abs())
            .fold(0.0, f64::max)
    };
    let mut results = Vec::new();
    for policy in [LinearAlgebra::Banded, LinearAlgebra::Sparse] {
        let mut solver = LinearSolver::new(policy);
        solver.factor(jac, location).expect("nonsingular");
        let mut x = b.clone();
        solver.solve(&mut x).expect("finite");
        results.push(x);
    }
    let difference = results[0]
        .iter()
        .zip(&results[1])
        .map(|(a, b)| (a - b).abs() / (1.0 + b.abs()))
        .fold(0.0, f64::max);
    (residual(&results[0]), residual(&results[1]), difference)
}

#[test]
fn separated_boundary_rows() {
    let ends = [(true, false), (true, false), (false, true)];
    let (banded, sparse, difference) = solve_both(&random(3, 40, 0, 0, &ends, 1));
    assert!(banded < 1e-10 && sparse < 1e-10, "{banded:e} {sparse:e}");
    assert!(difference < 1e-9, "{difference:e}");
}

#[test]
fn parameters_extra_rows_and_coupled_boundary_rows() {
    // 3 states, 2 free parameters, one dense row: 4 boundary rows, two of
    // them coupling both ends (a periodic-like row and a mixed one).
    let ends = [(true, false), (true, true), (false, true), (true, true)];
    let (banded, sparse, difference) = solve_both(&random(3, 50, 2, 1, &ends, 7));
    assert!(banded < 1e-9 && sparse < 1e-9, "{banded:e} {sparse:e}");
    assert!(difference < 1e-8, "{difference:e}");
}

#[test]
fn pattern_follows_a_boundary_row_that_starts_coupling() {
    // The same solver first sees a separated Jacobian, then one whose first
    // boundary row also touches y_b: the banded pattern must be rebuilt.
    let mut solver = LinearSolver::new(LinearAlgebra::Banded);
    for ends in [
        [(true, false), (false, true)],
        [(true, true), (false, true)],
    ] {
        let jac = random(2, 30, 0, 0, &ends, 3);
        solver.factor(&jac, location).expect("nonsingular");
        let mut v = Values(5);
        let b: Vec<f64> = (0..jac.rows()).map(|_| v.next()).collect();
        let mut x = b.clone();
        solver.solve(&mut x).expect("finite");
        let mut out = vec![0.0; jac.rows()];
        jac.apply(&x, &mut out);
        let worst = out
            .iter()
            .zip(&b)
            .map(|(o, bi)| (o - bi).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-10, "{ends:?}: {worst:e}");
    }
}

#[test]
fn structural_zeros_in_the_blocks() {
    // Real models leave most of each block zero (`W' = dW` rows, states that
    // feed nothing), so the factors reach much less far than the band; the
    // banded solves stop at each column's last nonzero. The same zero
    // pattern in every interval, as a discretisation gives, with
    // parameters and a dense row so that the band is wide.
    let (m, k) = (4, 2);
    let ends = [
        (true, false),
        (true, false),
        (true, true),
        (false, true),
        (false, true),
    ];
    let mut jac = random(m, 60, k, 1, &ends, 11);
    let w = jac.local_width();
    for (t, value) in jac.blocks.iter_mut().enumerate() {
        let (row, column) = ((t / w) % m, t % w);
        if column < 2 * m && (row + column) % 3 == 0 {
            *value = 0.0;
        }
        if column == m + row {
            *value = 2.0;
        }
    }
    let (banded, sparse, difference) = solve_both(&jac);
    assert!(banded < 1e-9 && sparse < 1e-9, "{banded:e} {sparse:e}");
    assert!(difference < 1e-8, "{difference:e}");
}
