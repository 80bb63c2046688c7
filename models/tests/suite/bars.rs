//! Two pull-offs of one input (other meshes, geometries, starts or
//! tolerances) agree within their summed error bars.

use tabor_models::micro::PullOff;

/// Assert `|F_a − F_b| ≤ err_a + err_b`.
pub fn assert_agree(a: &PullOff, b: &PullOff) {
    assert!(
        (a.f_c - b.f_c).abs() <= a.f_c_error + b.f_c_error,
        "{} ± {:.1e} against {} ± {:.1e}",
        a.f_c,
        a.f_c_error,
        b.f_c,
        b.f_c_error
    );
}
