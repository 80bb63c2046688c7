//! The traction maximum of a law from its derivative alone.

use num_dual::Dual64;

use super::TractionLaw;

/// Largest gap scanned for the first maximum of the traction.
const SCAN_END: f64 = 1e3;
/// Growth of the scanning step per sample.
const SCAN_GROWTH: f64 = 1.01;

/// Gap of the first maximum of `law`'s traction beyond `G = 1`: where its
/// dual-number derivative `t'` first turns non-positive, found by a
/// geometric scan from `G = 1` and bisection to adjacent floats;
/// `NaN` if it has none below `G = 1000`. The default
/// [`TractionLaw::contact_gap`].
pub fn numerical_contact_gap<L: TractionLaw>(law: &L) -> f64 {
    first_maximum(|g| law.traction(Dual64::from_re(g).derivative()).eps)
}

/// First gap `G > 1` where `slope(G) = t'(G)` turns from positive to
/// non-positive, found by scanning geometrically from `G = 1` and then
/// bisecting to adjacent floating-point numbers; `NaN` if the slope never
/// turns below `G = 1000` (a law without a maximum).
fn first_maximum(slope: impl Fn(f64) -> f64) -> f64 {
    let mut lo = 1.0;
    let mut step = 1e-3;
    while lo < SCAN_END {
        let hi = lo + step;
        if slope(hi) <= 0.0 && slope(lo) > 0.0 {
            return bisect(&slope, lo, hi);
        }
        lo = hi;
        step *= SCAN_GROWTH;
    }
    f64::NAN
}

fn bisect(slope: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if slope(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
