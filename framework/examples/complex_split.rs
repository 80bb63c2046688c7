//! A complex-valued problem split into real and imaginary parts: the
//! Helmholtz equation with a complex wavenumber (an absorbing medium),
//! `u'' + k² u = 0`, `u(0) = 0`, `u(1) = 1`, `k = k_re + i k_im`, whose
//! solution is `u = sin(kx) / sin(k)`.
//!
//! The pattern: each complex state `u = a + ib` becomes two real states, each
//! complex parameter two real parameters, and each complex equation its real
//! and imaginary parts (here `k² = (k_re² − k_im²) + i 2 k_re k_im`, so
//! `a'' = −(Re k² a − Im k² b)`, `b'' = −(Re k² b + Im k² a)`); a complex
//! boundary condition gives two rows. Dual numbers differentiate the split
//! equations as they do any others.
//!
//! `cargo run --release -p tabor-framework --example complex_split`

use tabor_framework::prelude::*;

/// States `(a, a', b, b')` with `u = a + ib`.
#[derive(Clone, Copy)]
struct Helmholtz;

impl Model for Helmholtz {
    fn states(&self) -> usize {
        4
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("k_re", 4.0), Parameter::new("k_im", 0.5)]
    }
    fn state_names(&self) -> Vec<String> {
        ["re_u", "re_du", "im_u", "im_du"]
            .map(String::from)
            .to_vec()
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let (k2_re, k2_im) = (p[0] * p[0] - p[1] * p[1], p[0] * p[1] * 2.0);
        let (a, b) = (y[0], y[2]);
        dy[0] = y[1];
        dy[1] = -(k2_re * a - k2_im * b);
        dy[2] = y[3];
        dy[3] = -(k2_re * b + k2_im * a);
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        // u(0) = 0 and u(1) = 1 + 0i: two rows each.
        r[0] = ya[0];
        r[1] = ya[2];
        r[2] = yb[0] - 1.0;
        r[3] = yb[2];
    }
}

/// `sin(kx) / sin(k)` as (real, imaginary) parts, from
/// `sin(α + iβ) = sin α cosh β + i cos α sinh β`.
fn exact(x: f64, k: (f64, f64)) -> (f64, f64) {
    let sin = |a: f64, b: f64| (a.sin() * b.cosh(), a.cos() * b.sinh());
    let (n, d) = (sin(k.0 * x, k.1 * x), sin(k.0, k.1));
    let norm = d.0 * d.0 + d.1 * d.1;
    (
        (n.0 * d.0 + n.1 * d.1) / norm,
        (n.1 * d.0 - n.0 * d.1) / norm,
    )
}

/// The solution on `intervals` Lobatto intervals and its largest error in `|u|`.
fn solve(intervals: usize) -> Result<(Solution, f64), Box<dyn std::error::Error>> {
    let mesh = Mesh::uniform(0.0, 1.0, intervals)?;
    let problem = BvpProblem::new(Helmholtz, Scheme::Collocation, mesh)?;
    let solution = problem.solve(
        &Guess::Function(&|x| vec![x, 1.0, 0.0, 0.0]),
        &NewtonOptions::default(),
    )?;
    let k = (problem.get("k_re")?, problem.get("k_im")?);
    let error = solution
        .mesh
        .nodes()
        .iter()
        .map(|&x| {
            let (re, im) = exact(x, k);
            let u = solution.at(x);
            (u[0] - re).hypot(u[2] - im)
        })
        .fold(0.0, f64::max);
    Ok((solution, error))
}

fn main() {
    match solve(100) {
        Ok((solution, error)) => {
            let u = solution.at(0.5);
            println!(
                "u(1/2) = {:.9} {:+.9} i; max |u - sin(kx)/sin(k)| = {error:.2e}",
                u[0], u[2]
            );
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The split problem converges to the complex solution at the scheme's
    /// fourth order.
    #[test]
    fn the_split_problem_is_the_complex_one() {
        let (_, coarse) = solve(40).unwrap();
        let (_, fine) = solve(80).unwrap();
        assert!(fine < 1e-6, "{fine}");
        let order = (coarse / fine).log2();
        assert!((3.7..4.3).contains(&order), "order {order}");
    }
}
