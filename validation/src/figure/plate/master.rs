//! The membrane's master curve F_c(λ): the micro membrane without
//! pretension or pressure on 𝓡_f = 100 (Fig 4a), where λ = λ_E, and the
//! spread of a set of points around it (as the paper tests λ in Fig 8a).

use super::points::{Done, Point};

/// The master curve's λ_E grid: 6 points per decade, 10⁻³ … 10³.
pub fn grid() -> Vec<Point> {
    (0..=36)
        .map(|k| {
            Point::new(
                10f64.powf(-3.0 + k as f64 / 6.0),
                f64::INFINITY,
                100.0,
                None,
            )
        })
        .collect()
}

/// F_c(λ), linear in log λ between the computed points.
pub struct Master {
    /// `(λ, F_c)` in increasing λ.
    pub points: Vec<(f64, f64)>,
}

impl Master {
    /// From the solved [`grid`] (points that failed are left out).
    pub fn new(done: &[Done]) -> Self {
        let mut points: Vec<(f64, f64)> = done
            .iter()
            .filter_map(|d| d.f_c().map(|f| (d.point.input.lambda_e, f)))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        Self { points }
    }

    /// F_c at `lambda`, `None` outside the computed range.
    pub fn at(&self, lambda: f64) -> Option<f64> {
        let p = &self.points;
        let j = p.partition_point(|q| q.0 < lambda);
        if p.is_empty() || lambda < p[0].0 || lambda > p[p.len() - 1].0 {
            return None;
        }
        if j == 0 {
            return Some(p[0].1);
        }
        let (a, b) = (p[j - 1], p[j]);
        let t = (lambda.ln() - a.0.ln()) / (b.0.ln() - a.0.ln());
        Some(a.1 + t * (b.1 - a.1))
    }

    /// The spread of `(λ, F_c)` points around the curve.
    pub fn spread(&self, points: &[(f64, f64)]) -> Spread {
        let d: Vec<f64> = points
            .iter()
            .filter_map(|&(l, f)| self.at(l).map(|m| f - m))
            .collect();
        let n = d.len();
        Spread {
            n,
            outside: points.len() - n,
            max: d.iter().fold(0.0, |a, x| a.max(x.abs())),
            rms: (d.iter().map(|x| x * x).sum::<f64>() / n.max(1) as f64).sqrt(),
            mean: d.iter().sum::<f64>() / n.max(1) as f64,
        }
    }
}

/// Deviations `F_c − F_master(λ)` of a set of points.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Spread {
    /// Points inside the master curve's λ range.
    pub n: usize,
    /// Points outside it (left out).
    pub outside: usize,
    /// Largest |deviation|.
    pub max: f64,
    /// Root mean square deviation.
    pub rms: f64,
    /// Mean deviation (its sign: above or below the curve).
    pub mean: f64,
}

impl Spread {
    /// `max 0.123, rms 0.045, mean −0.01 (n = 40)`.
    pub fn text(&self) -> String {
        format!(
            "max {:.4}, rms {:.4}, mean {:+.4} (n = {}{})",
            self.max,
            self.rms,
            self.mean,
            self.n,
            if self.outside > 0 {
                format!(", {} outside the curve's λ range", self.outside)
            } else {
                String::new()
            }
        )
    }
}

/// The weight `c` in `1/λ_T + c/λ_D` that minimises the rms deviation of
/// `points` (λ computed by `lambda(c)` for each point) from the master
/// curve, scanned on log c ∈ [−2, 2] in steps of 0.005 decade.
pub fn fit_weight(
    master: &Master,
    n: usize,
    lambda: impl Fn(usize, f64) -> f64,
    f_c: impl Fn(usize) -> f64,
) -> (f64, Spread) {
    let spread_at = |c: f64| {
        let pts: Vec<(f64, f64)> = (0..n).map(|i| (lambda(i, c), f_c(i))).collect();
        master.spread(&pts)
    };
    let at_one = spread_at(1.0);
    (0..=800)
        .map(|k| 10f64.powf(-2.0 + k as f64 * 0.005))
        .map(|c| (c, spread_at(c)))
        // Same coverage only: a weight that pushes points off the curve's
        // range would win by leaving them out.
        .filter(|(_, s)| s.outside == at_one.outside)
        .min_by(|a, b| a.1.rms.total_cmp(&b.1.rms))
        .unwrap_or((1.0, at_one))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_recovers_a_known_weight() {
        // A master curve F(λ) = 1 + 1/(1 + λ) sampled finely, and points
        // that lie on it at λ(c = 2.5): the scan finds c within its step.
        let master = Master {
            points: (0..=600)
                .map(|k| 10f64.powf(-3.0 + k as f64 / 100.0))
                .map(|l| (l, 1.0 + 1.0 / (1.0 + l)))
                .collect(),
        };
        let lambda = |i: usize, c: f64| {
            let (le, ld) = (0.5 + i as f64, 0.2 * (i + 1) as f64);
            tabor_models::tabor_plate::PlateLambdas {
                lambda_e: le,
                lambda_t: f64::INFINITY,
                lambda_p: f64::INFINITY,
                lambda_d: ld,
            }
            .lambda(c)
        };
        let f_c = |i: usize| 1.0 + 1.0 / (1.0 + lambda(i, 2.5));
        let (c, spread) = fit_weight(&master, 8, lambda, f_c);
        assert!((c.log10() - 2.5f64.log10()).abs() <= 0.005, "{c}");
        assert!(spread.rms < 1e-3 && spread.outside == 0, "{spread:?}");
        assert!(master.spread(&[(1.0, 1.5)]).max < 1e-12);
    }
}
