//! A fold is not a branch point: with branch points located, Bratu's
//! branch through its fold reports the fold and no bifurcation.

use tabor_framework::prelude::*;
use tabor_framework::testing::{at_zero, Bratu, BRATU_FOLD};

#[test]
fn a_fold_is_not_a_branch_point() {
    let (problem, start) = at_zero(Bratu, Scheme::Collocation, 40, "lambda").unwrap();
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.1,
            max: 0.5,
            ..Default::default()
        },
        bounds: Bounds {
            outputs: vec![("slope_a".into(), -1.0, 12.0)],
            ..Default::default()
        },
        ..Default::default()
    };
    let palc = Palc {
        branch_points: BranchPoints {
            mode: BranchPointMode::Locate,
            ..Default::default()
        },
        ..Palc::default()
    };
    let branch = palc
        .run(&problem, &start, "lambda", &options, &mut ())
        .unwrap();
    let fold = branch.specials_of(&SpecialKind::Fold).next().unwrap();
    assert!(
        (fold.parameter - BRATU_FOLD).abs() < 1e-6,
        "{}",
        fold.parameter
    );
    assert_eq!(
        branch.specials_of(&SpecialKind::Bifurcation).count(),
        0,
        "{:?}",
        branch.specials
    );
}
