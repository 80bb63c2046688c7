//! Hencky's power-series solution of a clamped circular membrane under
//! uniform pressure (Hencky 1915; Fichter 1997), implemented independently
//! of the BVP solver to check it.
//!
//! With `N = κ S(ρ)`, `κ³ = Et q² a²/8`, `ρ = r/a`, the Föppl equations
//! (`N w' = −q r/2` and `r²N'' + 3rN' = −Et w'²/2`) become
//! `S'' + 3S'/ρ + S⁻² = 0`, `S'(0) = 0`, `(1 − ν)S(1) + S'(1) = 0`
//! (no radial displacement at the clamp). With `S = Σ bₙ ρ²ⁿ` the series
//! recursion is `4(k+1)(k+2) b_{k+1} = −c_k` where `S⁻² = Σ c_k ρ^{2k}`;
//! `b₀` is found by bisection on the edge condition. The deflection is
//! `w(ρ) = a (qa/Et)^{1/3} ∫_ρ^1 t/S(t) dt`, so the centre deflection is
//! `w₀ = K(ν) a (qa/Et)^{1/3}`: `K(0.3) = 0.6534` (the often quoted 0.662 is
//! Timoshenko's energy-method approximation, ~1.3 % high; the fit
//! `K ≈ 0.7179 − 0.1706ν − 0.1495ν²` used in bulge tests of graphene gives
//! 0.6533).

use crate::error::ParameterError;
use crate::tabor::check_nu;

/// Terms of the series (it converges geometrically on ρ ≤ 1).
const TERMS: usize = 80;

/// The Hencky solution for one Poisson ratio.
#[derive(Clone, Debug)]
pub struct Hencky {
    /// Series coefficients `bₙ` of `S(ρ) = Σ bₙ ρ²ⁿ`.
    pub b: Vec<f64>,
}

fn coefficients(b0: f64) -> Vec<f64> {
    let mut b = vec![b0];
    let mut t = Vec::new(); // S² coefficients
    let mut c: Vec<f64> = Vec::new(); // S⁻² coefficients
    for k in 0..TERMS {
        let tk: f64 = (0..=k).map(|i| b[i] * b[k - i]).sum();
        t.push(tk);
        let ck = if k == 0 {
            1.0 / t[0]
        } else {
            -(1..=k).map(|i| t[i] * c[k - i]).sum::<f64>() / t[0]
        };
        c.push(ck);
        b.push(-ck / (4.0 * (k + 1) as f64 * (k + 2) as f64));
    }
    b
}

fn eval(b: &[f64], rho: f64) -> (f64, f64) {
    let x = rho * rho;
    let (mut s, mut ds, mut p) = (0.0, 0.0, 1.0);
    for (n, bn) in b.iter().enumerate() {
        s += bn * p;
        if n > 0 {
            ds += 2.0 * n as f64 * bn * p / rho.max(f64::MIN_POSITIVE);
        }
        p *= x;
    }
    (s, ds)
}

impl Hencky {
    /// Solve for `b₀` at Poisson ratio `nu`.
    ///
    /// # Errors
    /// [`ParameterError`] unless `−1 < ν < 0.5`.
    pub fn new(nu: f64) -> Result<Self, ParameterError> {
        check_nu(nu)?;
        let edge = |b0: f64| {
            let b = coefficients(b0);
            let (s, ds) = eval(&b, 1.0);
            (1.0 - nu) * s + ds
        };
        let (mut lo, mut hi) = (0.3, 3.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if (edge(mid) > 0.0) == (edge(hi) > 0.0) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(Self {
            b: coefficients(0.5 * (lo + hi)),
        })
    }

    /// `S(ρ)`, the scaled radial stress resultant.
    pub fn stress(&self, rho: f64) -> f64 {
        eval(&self.b, rho).0
    }

    /// `∫_ρ^1 t/S(t) dt` by 64-point composite Gauss–Legendre (3 points per panel).
    pub fn deflection_factor(&self, rho: f64) -> f64 {
        const X: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
        const W: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let panels = 64;
        let h = (1.0 - rho) / panels as f64;
        let mut total = 0.0;
        for k in 0..panels {
            let mid = rho + (k as f64 + 0.5) * h;
            for (x, w) in X.iter().zip(W) {
                let t = mid + 0.5 * h * x;
                total += 0.5 * h * w * t / self.stress(t);
            }
        }
        total
    }

    /// `K(ν) = w₀ / (a (qa/Et)^{1/3})`.
    pub fn centre_coefficient(&self) -> f64 {
        self.deflection_factor(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_coefficient_matches_the_published_fit() {
        // K(ν) ≈ 0.7179 − 0.1706ν − 0.1495ν²: a quadratic fit to Hencky's series over
        // 0 ≤ ν ≤ 0.5, good to about 1e-3 (a loose check; the tight one is the BVP test).
        for nu in [0.165, 0.3] {
            let k = Hencky::new(nu).unwrap().centre_coefficient();
            let fit = 0.7179 - 0.1706 * nu - 0.1495 * nu * nu;
            assert!((k - fit).abs() < 1e-3, "nu = {nu}: K = {k}, fit {fit}");
        }
        // Timoshenko's energy approximation 0.662 is about 1.3 % above the series.
        let k = Hencky::new(0.3).unwrap().centre_coefficient();
        assert!(0.662 / k - 1.0 > 0.01 && 0.662 / k - 1.0 < 0.015);
    }

    #[test]
    fn series_satisfies_its_equation() {
        let h = Hencky::new(0.165).unwrap();
        // S'' + 3S'/ρ + S⁻² = 0 checked by central differences at ρ = 0.5.
        let (r, d) = (0.5, 1e-4);
        let (s0, s1, s2) = (h.stress(r - d), h.stress(r), h.stress(r + d));
        let residual =
            (s2 - 2.0 * s1 + s0) / (d * d) + 3.0 * (s2 - s0) / (2.0 * d) / r + 1.0 / (s1 * s1);
        assert!(residual.abs() < 1e-5, "{residual}");
    }
}
