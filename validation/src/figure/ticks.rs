//! Tick labels of log axes: decades as `10⁻³`, and on short axes the
//! `2·10^k` and `5·10^k` between them as plain numbers.

/// `10^k` with a superscript exponent (`10⁻³`, `10⁰`, `10²`).
pub fn decade_label(k: i32) -> String {
    let digits: String = k
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d as usize - '0' as usize],
        })
        .collect();
    format!("10{digits}")
}

/// The label of the tick at `v = log10 x` on a log axis: a decade as `10⁻³`;
/// with `between` also `2·10^k` and `5·10^k` (their ticks, a tenth of a
/// decade apart, sit within 0.3 % of them), written as plain numbers
/// (`0.2`, `5`, `20`); nothing elsewhere.
pub fn log_tick_label(v: f64, between: bool) -> String {
    let k = v.floor();
    let fraction = v - k;
    if (v - v.round()).abs() < 1e-9 {
        return decade_label(v.round() as i32);
    }
    if !between {
        return String::new();
    }
    let mantissa = if (fraction - 0.3).abs() < 1e-6 {
        2.0
    } else if (fraction - 0.7).abs() < 1e-6 {
        5.0
    } else {
        return String::new();
    };
    let value = mantissa * 10f64.powi(k as i32);
    // Rounded to the digits the power of ten needs, so `0.2`, not `0.2000000001`.
    let digits = (-(k as i32)).max(0) as usize;
    format!("{value:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_log_axes_label_two_and_five() {
        let labels: Vec<String> = [-1.0, -0.7, -0.3, -0.2, 0.0, 0.30000000000000004, 0.7, 1.3]
            .iter()
            .map(|&v| log_tick_label(v, true))
            .collect();
        assert_eq!(labels, ["10⁻¹", "0.2", "0.5", "", "10⁰", "2", "5", "20"]);
        assert_eq!(log_tick_label(0.3, false), "");
    }
}
