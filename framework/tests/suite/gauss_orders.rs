//! Measured orders of Gauss–Legendre collocation with s = 2 … 7 points:
//! `2s` at the mesh points and `s + 1` between them (the collocation
//! polynomial, `Solution::at`) on a smooth manufactured solution; and what
//! remains next to a singularity of the first kind and for a right-hand
//! side that is only C² (docs/notes.md has the tables).

use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::Oscillator;
use tabor_framework::Scalar;

/// Newton to rounding, so that the discretisation error is what is measured.
fn tight() -> NewtonOptions {
    NewtonOptions {
        residual_tolerance: 1e-14,
        ..NewtonOptions::default()
    }
}

/// Largest nodal error and largest error of the dense output at 7 points
/// inside every interval, on `intervals` uniform intervals.
fn errors<M: Model + Clone>(
    model: &M,
    exact: &dyn Fn(f64) -> Vec<f64>,
    points: usize,
    intervals: usize,
) -> (f64, f64) {
    let mesh = Mesh::uniform(0.0, 1.0, intervals).unwrap();
    let problem = BvpProblem::new(model.clone(), Scheme::Gauss { points }, mesh).unwrap();
    let guess = |x: f64| exact(x).iter().map(|v| v * 0.9 + 0.05).collect();
    let solution = problem.solve(&Guess::Function(&guess), &tight()).unwrap();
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

/// Orders `(at nodes, between)` from `intervals` and twice as many.
fn orders<M: Model + Clone>(
    model: &M,
    exact: &dyn Fn(f64) -> Vec<f64>,
    points: usize,
    intervals: usize,
) -> (f64, f64) {
    let (a1, b1) = errors(model, exact, points, intervals);
    let (a2, b2) = errors(model, exact, points, 2 * intervals);
    let p = ((a1 / a2).log2(), (b1 / b2).log2());
    eprintln!(
        "s={points} N={intervals}->{}: nodes {a1:.2e}->{a2:.2e} (order {:.2}), between {b1:.2e}->{b2:.2e} (order {:.2})",
        2 * intervals, p.0, p.1
    );
    p
}

/// Both orders within half an order of `2s` and `s + 1`, for every `s`.
/// Meshes are chosen so that both errors stay well above rounding
/// (ω = 12 for s ≤ 5, ω = 30 above).
#[test]
fn superconvergence_for_every_number_of_points() {
    for (points, omega, intervals) in [
        (2, 12.0, 32),
        (3, 12.0, 32),
        (4, 12.0, 16),
        (5, 12.0, 8),
        (6, 30.0, 12),
        (7, 30.0, 8),
    ] {
        let model = Oscillator { omega };
        let (nodes, between) = orders(&model, &|x| model.exact(x).to_vec(), points, intervals);
        let (want_nodes, want_between) = ((2 * points) as f64, (points + 1) as f64);
        assert!(
            (nodes - want_nodes).abs() < 0.5,
            "s = {points}: nodal order {nodes}"
        );
        assert!(
            (between - want_between).abs() < 0.5,
            "s = {points}: order between nodes {between}"
        );
    }
}

/// `u'' + u'/x + u³ = s(x)` on `[0, 1]`, `u'(0) = 0`, exact `u = cos ωx`
/// (ω = 6): a singularity of the first kind at the centre, whose regular
/// limit `u''(0) = (s(0) − u³)/2` the model supplies at `x = 0`.
#[derive(Clone, Copy, Debug)]
struct PolarOscillator;

const OMEGA: f64 = 6.0;

impl PolarOscillator {
    fn exact(x: f64) -> Vec<f64> {
        vec![(OMEGA * x).cos(), -OMEGA * (OMEGA * x).sin()]
    }

    fn source(x: f64) -> f64 {
        let sinc = if x == 0.0 {
            OMEGA
        } else {
            (OMEGA * x).sin() / x
        };
        let u = (OMEGA * x).cos();
        -OMEGA * OMEGA * u - OMEGA * sinc + u * u * u
    }
}

impl Model for PolarOscillator {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        let forcing = -y[0].powi(3) + Self::source(x);
        dy[1] = if x == 0.0 {
            forcing * 0.5
        } else {
            -y[1] / x + forcing
        };
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[1];
        r[1] = yb[0] - OMEGA.cos();
    }
}

/// Gauss needs no limit at `x = 0` in its equations (its points never sit
/// there). Measured nodal orders: 3.8, 5.8, 6.0, 8.0, 8.0, ≈ 10 for
/// s = 2 … 7 — about `s + 2` (even `s`) or `s + 3` (odd `s`), not `2s` from
/// s = 4 on (de Hoog & Weiss 1978); between the nodes `s + 1` still holds.
#[test]
fn orders_next_to_a_singularity_of_the_first_kind() {
    for (points, intervals) in [(2, 16), (3, 16), (4, 16), (5, 8), (6, 4), (7, 4)] {
        let (nodes, between) = orders(&PolarOscillator, &PolarOscillator::exact, points, intervals);
        let s = points as f64;
        assert!(nodes > s + 2.0 - 0.4, "s = {points}: nodal order {nodes}");
        assert!(
            between > s + 1.0 - 0.4,
            "s = {points}: order between {between}"
        );
        if points % 2 == 0 && points >= 4 {
            assert!(
                nodes < 2.0 * s - 1.0,
                "s = {points}: superconvergent {nodes}"
            );
        }
    }
}

/// A law only C²: the orders scatter with the position of the kinks
/// relative to the collocation points (from 1 to 9 between successive
/// halvings); over 4 → 64 intervals they average 3.8 for s = 2 and
/// 4.6 – 5.3 for s = 3 … 7 — fourth order, not `2s`, is what such a law
/// gives, so a higher `s` buys little there.
///
/// `u'' = k(u) − 10` with `k(u) = 50 ((u − ½)₊)³`, only C² in `u`,
/// `u(0) = u(1) = 0`: the solution crosses `u = ½` (near `x = 0.17` and
/// `0.83`, not nodes of the meshes used), so `u''` is only C² there and
/// `u⁽⁵⁾` jumps. No closed form: the reference is the dense output of
/// Gauss with 7 points on 512 intervals.
#[derive(Clone, Copy, Debug)]
struct OnlyC2;

impl Model for OnlyC2 {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        let excess = y[0] - 0.5;
        let k = if excess.re() > 0.0 {
            excess.powi(3) * 50.0
        } else {
            D::from(0.0)
        };
        dy[0] = y[1];
        dy[1] = k - 10.0;
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0];
    }
}

#[test]
fn orders_for_a_law_only_c2() {
    let mesh = Mesh::uniform(0.0, 1.0, 512).unwrap();
    let reference = BvpProblem::new(OnlyC2, Scheme::Gauss { points: 7 }, mesh)
        .unwrap()
        .solve(
            &Guess::Function(&|x| vec![5.0 * x * (1.0 - x), 5.0 - 10.0 * x]),
            &tight(),
        )
        .unwrap();
    let exact = |x: f64| reference.at(x);
    for points in 2..=7 {
        let (coarse, _) = errors(&OnlyC2, &exact, points, 4);
        let (fine, _) = errors(&OnlyC2, &exact, points, 64);
        let order = (coarse / fine).log2() / 4.0;
        eprintln!(
            "s={points}: nodes {coarse:.2e} (N=4) -> {fine:.2e} (N=64), mean order {order:.2}"
        );
        assert!(order > 3.5, "s = {points}: mean nodal order {order}");
        if points >= 4 {
            assert!(order < 2.0 * points as f64 - 2.0, "s = {points}: {order}");
        }
    }
}
