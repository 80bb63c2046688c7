//! The Bradley limit (rigid flat membrane) and the pressurized Bradley model
//! (rigid membrane frozen in its pressure bulge, paper §4c(iii)).
//!
//! For a rigid flat membrane of radius 𝓡_f the gap is `G = Δ + R²/2`, so
//! `dG = R dR` and the force is closed-form,
//! `𝓕(Δ) = 2[U(Δ) − U(Δ + 𝓡_f²/2)]`, maximal at `Δ = 1` where `U(1) = 1`:
//! `F_c → 2` (2πγR_s). With a bulge `W_p(R)` the gap is `Δ + R²/2 − W_p`,
//! the force is integrated by 3-point Gauss–Legendre on the bulge mesh with
//! the cubic Hermite interpolant of `W_p`, and its maximum over `Δ` is found
//! by golden-section search (it is a smooth one-dimensional maximum).

use crate::traction::TractionLaw;

/// Rigid flat membrane force `2[U(Δ) − U(Δ + 𝓡_f²/2)]`.
pub fn rigid_force<L: TractionLaw>(law: &L, delta: f64, rf: f64) -> f64 {
    2.0 * (law.potential(delta) - law.potential(delta + 0.5 * rf * rf))
}

/// Rigid flat pull-off `(F_c, Δ_c)`: the maximum of [`rigid_force`] (at Δ = 1
/// up to the tiny finite-𝓡_f correction).
pub fn rigid_pull_off<L: TractionLaw>(law: &L, rf: f64) -> (f64, f64) {
    maximise(|d| rigid_force(law, d, rf), 0.5, 3.0)
}

/// A rigid pressure bulge: the membrane's height `W(R)` at the nodes of a
/// mesh, stored as `W − reference` (with `reference` near the apex, so
/// that gaps near the apex are differences of O(1) numbers however high
/// the bulge stands).
#[derive(Clone, Debug, PartialEq)]
pub struct Bulge {
    /// Radii of the nodes, increasing from the centre.
    pub radius: Vec<f64>,
    /// `W − reference` at the nodes.
    pub height: Vec<f64>,
    /// Slope `W'` at the nodes.
    pub slope: Vec<f64>,
    /// The reference level.
    pub reference: f64,
}

impl Bulge {
    /// Apex height `W(0)`.
    pub fn apex(&self) -> f64 {
        self.reference + self.height[0]
    }
}

/// Force on the rigid bulge at sphere displacement `Δ = reference + offset`.
pub fn bulged_force<L: TractionLaw>(law: &L, bulge: &Bulge, offset: f64) -> f64 {
    const NODES: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
    const WEIGHTS: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
    let (x, w, s) = (&bulge.radius, &bulge.height, &bulge.slope);
    let mut total = 0.0;
    for i in 0..x.len() - 1 {
        let h = x[i + 1] - x[i];
        for (xi, wq) in NODES.iter().zip(WEIGHTS) {
            let t = 0.5 * (xi + 1.0);
            let height = (2.0 * t.powi(3) - 3.0 * t * t + 1.0) * w[i]
                + (t.powi(3) - 2.0 * t * t + t) * h * s[i]
                + (-2.0 * t.powi(3) + 3.0 * t * t) * w[i + 1]
                + (t.powi(3) - t * t) * h * s[i + 1];
            let r = x[i] + t * h;
            total += 0.5 * h * wq * 2.0 * law.traction(offset + 0.5 * r * r - height) * r;
        }
    }
    total
}

/// Pressurized Bradley pull-off `(F_c, Δ_c)` of the rigid bulge `bulge`.
pub fn pressurized_pull_off<L: TractionLaw>(law: &L, bulge: &Bulge) -> (f64, f64) {
    let apex = bulge.height[0];
    let (f_c, offset) = maximise(|d| bulged_force(law, bulge, d), apex + 0.5, apex + 3.0);
    (f_c, bulge.reference + offset)
}

/// Golden-section maximisation of a unimodal `f` on `[a, b]`, to 1e-12 in the argument.
fn maximise(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    while (b - a).abs() > 1e-12 * (1.0 + a.abs()) {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    let x = 0.5 * (a + b);
    (f(x), x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::traction::Lj39;

    #[test]
    fn rigid_limit_is_two_at_unit_gap() {
        // Closed form (8/3)Δ⁻² − (2/3)Δ⁻⁸ for 𝓡_f → ∞; at 𝓡_f = 100 the edge
        // term 2U(1 + 𝓡_f²/2) ≈ 1.07e-7 lowers the maximum slightly.
        let (fc, dc) = rigid_pull_off(&Lj39, 100.0);
        let expected = 2.0 * (1.0 - Lj39.potential(1.0 + 5000.0));
        assert!((fc - expected).abs() < 1e-12, "{fc} vs {expected}");
        assert!((fc - 2.0).abs() < 2e-7);
        assert!((dc - 1.0).abs() < 1e-6, "{dc}");
        let d: f64 = 1.7;
        let closed = 8.0 / 3.0 * d.powi(-2) - 2.0 / 3.0 * d.powi(-8);
        assert!((rigid_force(&Lj39, d, 1e4) - closed).abs() < 1e-12);
    }
}
