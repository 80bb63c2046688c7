//! A plate's pull-off on the split geometry (the default from λ = 0.1 on)
//! against the disc's, an independent discretisation.

use tabor_framework::prelude::*;
use tabor_models::micro::{Geometry, MicroProblem, DEFAULT_SPACING};
use tabor_models::structure::Plate;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

use crate::bars::assert_agree;

#[test]
fn a_stiff_plate_whose_first_start_has_no_contact_line_agrees_with_the_disc() {
    // λ_E = 273.9, 𝓡_f = 99, D̄ = 8905: the split start's homotopy at the
    // pressed-in Δ = 0.8 ended on a contact radius of −1.85 (the outer
    // side's map through the centre), the branch closed at once, and the
    // pull-off was refused as lying deeper than the start (exit 2). Started
    // from Δ = 0.9 and brought back, the contact radius is 21.3; the split
    // and disc results were measured 1.9e-8 apart (estimates 4.2e-8 and
    // 4.0e-9).
    let input = Dimensionless {
        lambda_e: 273.9,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 99.0,
        nu: 0.165,
    };
    let split = MicroProblem::rescaled_with(
        Lj39,
        Plate { bending: 8905.0 },
        &input,
        DEFAULT_SPACING,
        Scheme::Collocation,
    )
    .unwrap();
    assert_eq!(split.geometry(), Geometry::Split);
    let start = split.attached(0.8).unwrap();
    let contact = start.params[split.problem.index("contact").unwrap()];
    assert!(contact > 1.0, "contact radius {contact}");
    let on_split = split.pull_off(&mut ()).unwrap();
    let on_disc = split
        .with_geometry(Geometry::Disc, DEFAULT_SPACING)
        .unwrap()
        .pull_off(&mut ())
        .unwrap();
    assert_agree(&on_split, &on_disc);
}
