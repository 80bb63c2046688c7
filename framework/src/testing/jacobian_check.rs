//! The property check that the dual-number Jacobian equals a central
//! finite-difference Jacobian.

use crate::jacobian::Jacobian;
use crate::newton::NonlinearSystem;

/// Largest relative difference between the assembled (dual-number) Jacobian
/// of `system` at `u` and a central finite-difference Jacobian, entry by
/// entry, relative to `max(1, |entry|)` scaled by the row's largest entry.
///
/// The step for unknown `u_j` is `h = 10⁻⁶ max(|u_j|, 1)`: central
/// differences then err by about `h²` (truncation) plus `ε/h ≈ 2·10⁻¹⁰`
/// (rounding), relative. The floor at 1 keeps an unknown that is zero (a
/// flat start) from a step so small that its rounding error looks like a
/// mismatch (`h = 10⁻⁹` gave 10⁻⁷).
///
/// Every model gets this check for free (russell's `System::check_ggu`).
pub fn check_jacobian<S: NonlinearSystem>(system: &S, u: &[f64]) -> f64 {
    let n = system.unknowns();
    let mut jac: Jacobian = system.new_jacobian();
    system.jacobian(u, &mut jac);
    let rows = jac.rows();
    let mut dense = vec![0.0; rows * n];
    jac.for_each(|r, c, v| dense[r * n + c] += v);
    let row_scale: Vec<f64> = (0..rows)
        .map(|r| {
            dense[r * n..(r + 1) * n]
                .iter()
                .fold(1e-300_f64, |a, v| a.max(v.abs()))
        })
        .collect();
    let mut up = u.to_vec();
    let (mut rp, mut rm) = (vec![0.0; rows], vec![0.0; rows]);
    let mut worst = 0.0_f64;
    for c in 0..n {
        let h = 1e-6 * u[c].abs().max(1.0);
        up[c] = u[c] + h;
        system.residual(&up, &mut rp);
        up[c] = u[c] - h;
        system.residual(&up, &mut rm);
        up[c] = u[c];
        for r in 0..rows {
            let fd = (rp[r] - rm[r]) / (2.0 * h);
            let err = (fd - dense[r * n + c]).abs() / row_scale[r];
            worst = worst.max(err);
        }
    }
    worst
}
