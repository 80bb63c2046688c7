//! Values equally spaced in the logarithm, as sweeps and map axes use them.

/// `points` values from `from` to `to` (both positive), equally spaced in
/// the logarithm. Each is computed from the lower end, so that a range and
/// its reverse hold the same numbers, and the ends are exactly as given
/// (`lo·(hi/lo)` need not round to `hi`: 0.01 … 1 ended on
/// 0.9999999999999999).
pub(crate) fn log_spaced(from: f64, to: f64, points: usize) -> Vec<f64> {
    let (lo, hi) = (from.min(to), from.max(to));
    let value = |j: usize| match j {
        0 => lo,
        j if j + 1 == points => hi,
        j => lo * (hi / lo).powf(j as f64 / (points - 1) as f64),
    };
    (0..points)
        .map(|k| value(if from <= to { k } else { points - 1 - k }))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::log_spaced;

    #[test]
    fn the_ends_are_exact_and_a_reversed_range_holds_the_same_numbers() {
        for (from, to, points) in [(0.01, 1.0, 7), (0.3, 1e4, 11), (1e-3, 0.7, 2)] {
            let up = log_spaced(from, to, points);
            assert_eq!((up[0], up[points - 1]), (from, to));
            let mut down = log_spaced(to, from, points);
            down.reverse();
            assert_eq!(up, down);
            let ratios: Vec<f64> = up.windows(2).map(|w| w[1] / w[0]).collect();
            for r in &ratios {
                assert!((r / ratios[0] - 1.0).abs() < 1e-12, "{ratios:?}");
            }
        }
        assert_eq!(log_spaced(0.5, 0.5, 1), vec![0.5]);
    }
}
