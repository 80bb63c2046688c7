//! Numbers in the jobs' human lines: a fixed number of decimals, or
//! exponent notation where fixed would lose the significant digits.

/// `v` with `decimals` decimals, or in exponent notation with as many where
/// fixed would show fewer than `decimals − 2` significant digits (below
/// 1e-3) or overflow a column (1e6 and above).
pub fn decimals(v: f64, decimals: usize) -> String {
    if v != 0.0 && v.is_finite() && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:.decimals$e}")
    } else {
        format!("{v:.decimals$}")
    }
}

#[cfg(test)]
mod tests {
    use super::decimals;

    #[test]
    fn small_and_large_values_keep_their_digits() {
        assert_eq!(decimals(3.1064e-7, 6), "3.106400e-7");
        assert_eq!(decimals(2.5e7, 3), "2.500e7");
        assert_eq!(decimals(0.5, 6), "0.500000");
        assert_eq!(decimals(0.0, 2), "0.00");
        assert_eq!(decimals(f64::INFINITY, 2), "inf");
    }
}
