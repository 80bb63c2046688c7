//! How to add a traction law: one small type implementing `TractionLaw`,
//! checked by `traction::testing::law_is_consistent`, then the micro model
//! runs with it unchanged (no Jacobian to write). The law gives no closed
//! form for its contact gap, so the trait's numerical default finds it.
//!
//! `cargo run --release -p tabor-models --example new_traction_law`

use tabor_framework::prelude::*;
use tabor_framework::Scalar;
use tabor_models::micro::MicroProblem;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::testing::law_is_consistent;
use tabor_models::traction::TractionLaw;

/// A Lennard-Jones 4–10 law written out by hand (the library's `LjNm` does
/// the same for any exponents): `t = C(G⁻⁴ − G⁻¹⁰)`, `U = C(G⁻³/3 − G⁻⁹/9)`.
#[derive(Clone, Copy, Debug)]
struct Lj410;

impl TractionLaw for Lj410 {
    fn name(&self) -> String {
        "lj-4-10".into()
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        // C (G⁻⁴ − G⁻¹⁰) with C = 1/(1/3 − 1/9) = 4.5, so that ∫₁^∞ t = 1.
        (gap.powi(-4) - gap.powi(-10)) * 4.5
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        (gap.powi(-3) / 3.0 - gap.powi(-9) / 9.0) * 4.5
    }
}

fn main() {
    let report = match law_is_consistent(&Lj410) {
        Ok(report) => report,
        Err(defect) => {
            eprintln!("{}: {defect}", Lj410.name());
            std::process::exit(2);
        }
    };
    println!(
        "{}: contact gap G* = {:.12} (2.5^(1/6) = {:.12}), intrinsic range {:.6}, work {:.12}",
        report.name,
        report.contact_gap,
        2.5f64.powf(1.0 / 6.0),
        report.intrinsic_range,
        report.work
    );
    let d = Dimensionless {
        lambda_e: 0.5,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 50.0,
        nu: 0.165,
    };
    let problem = match MicroProblem::rescaled(Lj410, &d, 0.05, Scheme::Collocation) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    match problem.pull_off(&mut ()) {
        Ok(p) => println!(
            "{}: F_c = {:.8} ± {:.1e} at H = {:.4}",
            Lj410.name(),
            p.f_c,
            p.f_c_error,
            p.h_c
        ),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tabor_models::traction::LjNm;

    #[test]
    fn is_consistent_and_cut_at_its_own_maximum() {
        let report = law_is_consistent(&Lj410).unwrap();
        let exact = 2.5f64.powf(1.0 / 6.0);
        assert!((report.contact_gap - exact).abs() < 1e-12 * exact);
    }

    #[test]
    fn matches_the_library_law() {
        let library = LjNm::new(4, 10).unwrap();
        for g in [0.9_f64, 1.0, 1.5, 3.0] {
            assert!((Lj410.traction(g) - library.traction(g)).abs() < 1e-12);
            assert!((Lj410.potential(g) - library.potential(g)).abs() < 1e-12);
        }
    }
}
