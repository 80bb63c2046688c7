//! Every name a continuation run is given (outputs in its options,
//! parameters) is checked before it starts: an unknown one is a typed error
//! that lists the valid names, written without `Debug` output.

use tabor_framework::continuation::{ContinuationError, ContinuationFailure};
use tabor_framework::error::SetupError;
use tabor_framework::prelude::*;
use tabor_framework::testing::{at_zero, Bratu};

fn setup_error(result: Result<Branch, ContinuationError>) -> (SetupError, String) {
    let err = result.unwrap_err();
    let message = err.to_string();
    assert!(err.branch.points.is_empty(), "{message}");
    for debug in ["{", "Some(", "(step", "0.000e0"] {
        assert!(!message.contains(debug), "`{debug}` in: {message}");
    }
    match err.reason {
        ContinuationFailure::Setup(e) => (e, message),
        other => panic!("not a set-up error: {other}"),
    }
}

#[test]
fn every_output_name_in_the_options_is_checked() {
    let (problem, start) = at_zero(Bratu, Scheme::Collocation, 20, "lambda").unwrap();
    let misspelled = [
        (
            "bounds.outputs",
            ContinuationOptions {
                bounds: Bounds {
                    outputs: vec![("slope".into(), 0.0, 1.0)],
                    ..Default::default()
                },
                ..Default::default()
            },
        ),
        (
            "extrema",
            ContinuationOptions {
                extrema: vec!["slope".into()],
                ..Default::default()
            },
        ),
        (
            "step.guarded_outputs",
            ContinuationOptions {
                step: StepControl {
                    guarded_outputs: vec!["slope".into()],
                    ..Default::default()
                },
                ..Default::default()
            },
        ),
    ];
    for (option, options) in misspelled {
        for natural in [false, true] {
            let run = if natural {
                Natural.run(&problem, &start, "lambda", &options, &mut ())
            } else {
                Palc.run(&problem, &start, "lambda", &options, &mut ())
            };
            let (error, message) = setup_error(run);
            assert_eq!(
                error,
                SetupError::UnknownOutputIn {
                    option: option.into(),
                    name: "slope".into(),
                    known: "slope_a, mean".into()
                }
            );
            assert_eq!(
                message,
                format!(
                    "continuation could not start: {option} names `slope`, which is not an \
                     output (the outputs are: slope_a, mean)"
                )
            );
        }
    }
}

#[test]
fn every_parameter_name_is_checked() {
    let (problem, start) = at_zero(Bratu, Scheme::Collocation, 20, "lambda").unwrap();
    let options = ContinuationOptions::default();
    for natural in [false, true] {
        let run = if natural {
            Natural.run(&problem, &start, "lamda", &options, &mut ())
        } else {
            Palc.run(&problem, &start, "lamda", &options, &mut ())
        };
        let (error, message) = setup_error(run);
        assert!(
            matches!(&error, SetupError::UnknownParameter { name, known } if name == "lamda" && known == "lambda"),
            "{message}"
        );
    }
    // The fold curve's two parameters.
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.1,
            max: 2.0,
            ..Default::default()
        },
        max_steps: 60,
        ..Default::default()
    };
    let branch = Palc
        .run(&problem, &start, "lambda", &options, &mut ())
        .unwrap();
    let located = branch.specials[0].located.as_ref().unwrap();
    for (first, second) in [("lamda", "lambda"), ("lambda", "epsilon")] {
        let curve = fold_curve::run(&problem, first, located, second, &options, &mut ());
        let (error, message) = setup_error(curve);
        assert!(
            matches!(&error, SetupError::UnknownParameter { .. }),
            "{message}"
        );
    }
}

#[test]
fn on_point_closures_need_no_argument_types() {
    let (problem, start) = at_zero(Bratu, Scheme::Collocation, 20, "lambda").unwrap();
    let options = ContinuationOptions {
        max_steps: 50,
        ..Default::default()
    };
    let mut seen = 0;
    let mut observer = OnPoint(|point, solution| {
        seen += 1;
        assert_eq!(solution.parameter("lambda"), Some(point.parameter));
        if seen == 3 {
            Flow::Stop
        } else {
            Flow::Continue
        }
    });
    let branch = Palc
        .run(&problem, &start, "lambda", &options, &mut observer)
        .unwrap();
    assert_eq!(branch.stop, Some(StopReason::StoppedByObserver));
    assert_eq!(branch.points.len(), 3);
}
