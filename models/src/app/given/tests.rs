//! The resolution's choices and messages under a test spelling; the
//! shared bad-input corpus checks the wording through both callers.

use super::*;
use crate::app::{Input, MapAxis, Swept};
use crate::traction::{Lj39, TractionLaw};

/// Library names in angle brackets: `<lambda_e>`.
pub(super) struct Brackets;

impl Spelling for Brackets {
    fn key(&self, name: &str) -> String {
        format!("<{name}>")
    }
    fn swept(&self, swept: Swept) -> String {
        format!("sweep <{}>", swept.name())
    }
    fn axis(&self, which: &str, axis: MapAxis) -> String {
        format!("{which} <{}>", axis.name())
    }
}

/// `result` is [`AppError::Named`] `parameter` with a message starting with `start`.
pub(super) fn refused<T: std::fmt::Debug>(
    result: Result<T, AppError>,
    parameter: &str,
    start: &str,
) {
    match result {
        Err(AppError::Named {
            parameter: p,
            message,
        }) => {
            assert_eq!(p, parameter);
            assert!(message.starts_with(start), "{message}");
        }
        other => panic!("not refused naming {parameter}: {other:?}"),
    }
}

pub(super) fn graphene() -> RawInput {
    RawInput {
        et: Some(340.0),
        gamma: Some(0.2125),
        rs: Some(400e-9),
        rf: Some(2e-6),
        z0: Some(1e-9),
        ..RawInput::default()
    }
}

#[test]
fn conflicts_and_missing_values_name_the_parameter() {
    let both = RawInput {
        lambda_e: Some(1.0),
        rf_bar: Some(100.0),
        ..graphene()
    };
    refused(
        both.resolve(None, &Brackets),
        "et",
        "<et> and <lambda_e> cannot be combined",
    );
    let missing = RawInput {
        lambda_e: Some(1.0),
        ..RawInput::default()
    };
    let e = missing.resolve(None, &Brackets).unwrap_err();
    assert_eq!(
        e,
        AppError::Named {
            parameter: "rf_bar".into(),
            message: "<rf_bar> is required with <lambda_e>".into()
        }
    );
    let swept = RawInput {
        lambda_t: Some(1.0),
        lambda_e: Some(1.0),
        rf_bar: Some(100.0),
        ..RawInput::default()
    };
    let e = swept.sweep(Swept::LambdaT, (1.0, 10.0, 3), &Brackets);
    assert!(matches!(e, Err(AppError::Named { parameter, .. }) if parameter == "lambda_t"));
    let e = swept.with_axis(("x", MapAxis::LambdaE), 2.0, &Brackets);
    assert!(matches!(e, Err(AppError::Named { parameter, .. }) if parameter == "lambda_e"));
}

#[test]
fn out_of_range_values_are_spelled() {
    let bad = RawInput {
        lambda_e: Some(0.0),
        rf_bar: Some(100.0),
        ..RawInput::default()
    };
    match bad.resolve(None, &Brackets) {
        Err(AppError::Parameter(p)) => assert_eq!(p.name, "<lambda_e>"),
        other => panic!("{other:?}"),
    }
}

/// A `g_m,traction_Pa` file sampling LJ 3–9 with `z0` and `gamma`.
fn si_table(name: &str, z0: f64, gamma: f64) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("tabor-given-{name}-{}.csv", std::process::id()));
    let mut text = String::from("g_m,traction_Pa\n");
    for i in 0..600 {
        let g = 0.7 * (30.0_f64 / 0.7).powf(f64::from(i) / 599.0);
        text += &format!("{:e},{:e}\n", g * z0, Lj39.traction(g) * gamma / z0);
    }
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn an_si_table_gives_z0_and_gamma_and_refuses_them_given() {
    let path = si_table("scales", 0.3e-9, 0.05);
    let law = Some(format!("table:{}", path.display()));
    let raw = RawInput {
        gamma: None,
        z0: None,
        law: law.clone(),
        ..graphene()
    };
    let input: Input = raw.resolve(None, &Brackets).unwrap();
    let si = input.si.unwrap();
    approx::assert_relative_eq!(si.z0, 0.3e-9, max_relative = 1e-10);
    approx::assert_relative_eq!(si.gamma, 0.05, max_relative = 1e-6);
    for (given, key) in [
        (
            RawInput {
                z0: None,
                law: law.clone(),
                ..graphene()
            },
            "gamma",
        ),
        (
            RawInput {
                gamma: None,
                law: law.clone(),
                ..graphene()
            },
            "z0",
        ),
    ] {
        let start = format!(
            "<{key}> and <law> table:{} cannot be combined: the table's own",
            path.display()
        );
        refused(given.resolve(None, &Brackets), key, &start);
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn an_inversion_takes_z0_and_gamma_from_an_si_table() {
    use crate::app::infer::Field;
    use crate::app::Unknown;
    let path = si_table("infer", 0.3e-9, 0.05);
    let exact = |value| Uncertain { value, sigma: 0.0 };
    let raw = RawInfer {
        force: Some(exact(1e-8)),
        values: vec![(Field::Rs, exact(4e-7)), (Field::Rf, exact(2e-6))],
        unknown: Some(Unknown::Et),
        law: Some(format!("table:{}", path.display())),
        tol: None,
        bending_stiffness: None,
    };
    let spec = raw.resolve(&Brackets, true).unwrap();
    approx::assert_relative_eq!(spec.known.z0, 0.3e-9, max_relative = 1e-10);
    approx::assert_relative_eq!(spec.known.gamma, 0.05, max_relative = 1e-6);
    let inferring_gamma = RawInfer {
        unknown: Some(Unknown::Gamma),
        values: [vec![(Field::Et, exact(340.0))], raw.values.clone()].concat(),
        ..raw.clone()
    };
    refused(
        inferring_gamma.resolve(&Brackets, true),
        "unknown",
        "<unknown> gamma and <law> table:",
    );
    let z0_given = RawInfer {
        values: [vec![(Field::Z0, exact(1e-9))], raw.values.clone()].concat(),
        ..raw
    };
    let e = z0_given.resolve(&Brackets, true);
    assert!(matches!(e, Err(AppError::Named { parameter, .. }) if parameter == "z0"));
    let _ = std::fs::remove_file(path);
}
