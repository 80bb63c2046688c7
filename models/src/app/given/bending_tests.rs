//! A plate's bending as given: each route to `D̄`, against its closed form,
//! and each refusal with the parameter it names.

use super::tests::{graphene, refused, Brackets};
use super::*;
use crate::app::{plate_bending, AppError, MapAxis, StructureChoice, Swept, GRAPHENE_BENDING};
use crate::error::ParameterError;

/// Relative agreement of values computed in two orders of rounding.
const ROUNDING: f64 = 1e-13;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= ROUNDING * b.abs()
}

fn dimensionless() -> RawInput {
    RawInput {
        lambda_e: Some(2.0),
        rf_bar: Some(100.0),
        ..RawInput::default()
    }
}

fn d_bar(raw: &RawInput) -> f64 {
    let input = raw.resolve(None, &Brackets).unwrap();
    assert_eq!(input.structure.name(), "plate");
    input.structure.d_bar().unwrap()
}

#[test]
fn each_bending_input_gives_its_d_bar() {
    // None: the membrane.
    let input = graphene().resolve(None, &Brackets).unwrap();
    assert_eq!(input.structure, StructureChoice::Membrane);
    // D̄ as given, and from λ_D = λ_E²/D̄.
    let given = |f: fn(&mut RawInput)| {
        let mut raw = dimensionless();
        f(&mut raw);
        d_bar(&raw)
    };
    assert_eq!(given(|r| r.d_bar = Some(0.1)), 0.1);
    assert!(close(given(|r| r.lambda_d = Some(8.0)), 4.0 / 8.0));
    // SI D: D̄ = D/(Et z0²); back to λ_D = γR_s²/D through λ_E.
    let si = RawInput {
        bending_stiffness: Some(GRAPHENE_BENDING),
        ..graphene()
    };
    let input = si.resolve(None, &Brackets).unwrap();
    let d_bar = input.structure.d_bar().unwrap();
    assert!(close(d_bar, GRAPHENE_BENDING / (340.0 * 1e-18)));
    let lambda_d = input
        .structure
        .lambda_d(input.dimensionless.lambda_e)
        .unwrap();
    assert!(close(lambda_d, 0.2125 * 400e-9 * 400e-9 / GRAPHENE_BENDING));
    // ... and that λ_D as input gives the same D̄.
    let back = RawInput {
        lambda_d: Some(lambda_d),
        lambda_e: Some(input.dimensionless.lambda_e),
        rf_bar: Some(input.dimensionless.rf_bar),
        ..RawInput::default()
    };
    assert!(close(self::d_bar(&back), d_bar));
}

#[test]
fn thickness_and_young_give_d_and_et() {
    // t = 2 nm, E = 50 GPa, ν = 0.3: Et = 100 N/m, D = E t³/12(1 − ν²).
    let (t, e, nu) = (2e-9, 5e10, 0.3);
    let raw = RawInput {
        et: None,
        thickness: Some(t),
        young: Some(e),
        nu: Some(nu),
        ..graphene()
    };
    let input = raw.resolve(None, &Brackets).unwrap();
    let si = input.si.unwrap();
    assert!(close(si.et, e * t));
    assert!(close(
        plate_bending(e, t, nu),
        e * t * t * t / (12.0 * 0.91)
    ));
    // D̄ = D/(Et z0²) = t²/(12(1 − ν²) z0²).
    let expected = t * t / (12.0 * (1.0 - nu * nu) * si.z0 * si.z0);
    assert!(close(input.structure.d_bar().unwrap(), expected));
    // Et given as well: accepted when it is E t, refused when not.
    let consistent = RawInput {
        et: Some(100.0),
        ..raw.clone()
    };
    assert!(consistent.resolve(None, &Brackets).is_ok());
    let inconsistent = RawInput {
        et: Some(340.0),
        ..raw
    };
    refused(
        inconsistent.resolve(None, &Brackets),
        "et",
        "<et> = 340 and <young> × <thickness> = 100 N/m cannot be combined",
    );
}

/// `raw` is refused as [`AppError::Parameter`] named `name` with value `value`.
fn out_of_range(raw: RawInput, name: &str, value: &str) {
    match raw.resolve(None, &Brackets) {
        Err(AppError::Parameter(ParameterError {
            name: n,
            value: v,
            range,
        })) => {
            assert_eq!((n.as_str(), range.as_str()), (name, "(0, inf)"));
            assert_eq!(crate::error::readable(v), value);
        }
        other => panic!("{name} = {value} not refused: {other:?}"),
    }
}

#[test]
fn bad_bending_is_refused_naming_it() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let shown = crate::error::readable(bad);
        let si = RawInput {
            bending_stiffness: Some(bad),
            ..graphene()
        };
        out_of_range(si, "<bending_stiffness>", &shown);
        out_of_range(
            RawInput {
                d_bar: Some(bad),
                ..dimensionless()
            },
            "<d_bar>",
            &shown,
        );
        out_of_range(
            RawInput {
                lambda_d: Some(bad),
                ..dimensionless()
            },
            "<lambda_d>",
            &shown,
        );
        let plate = RawInput {
            thickness: Some(1e-9),
            young: Some(bad),
            ..graphene()
        };
        out_of_range(RawInput { et: None, ..plate }, "<young>", &shown);
    }
    let two = RawInput {
        d_bar: Some(0.1),
        lambda_d: Some(3.0),
        ..dimensionless()
    };
    refused(
        two.resolve(None, &Brackets),
        "lambda_d",
        "<d_bar> and <lambda_d> cannot be combined: give one bending input (<bending_stiffness>, <thickness>, <d_bar>, <lambda_d>)",
    );
    let alone = RawInput {
        thickness: Some(1e-9),
        ..graphene()
    };
    refused(
        alone.resolve(None, &Brackets),
        "young",
        "<young> is required with <thickness>",
    );
    let alone = RawInput {
        young: Some(1e12),
        ..graphene()
    };
    refused(
        alone.resolve(None, &Brackets),
        "thickness",
        "<thickness> is required with <young>",
    );
    let no_si = RawInput {
        bending_stiffness: Some(2e-19),
        ..dimensionless()
    };
    refused(
        no_si.resolve(None, &Brackets),
        "bending_stiffness",
        "<bending_stiffness> needs the SI input",
    );
}

#[test]
fn a_bending_that_would_change_along_a_sweep_or_map_is_refused() {
    let lambda_d = RawInput {
        lambda_d: Some(3.0),
        ..dimensionless()
    };
    let swept = RawInput {
        lambda_e: None,
        ..lambda_d.clone()
    };
    let e = swept.sweep(Swept::LambdaE, (1.0, 10.0, 3), &Brackets);
    refused(
        e,
        "lambda_d",
        "<lambda_d> and sweep <lambda_e> cannot be combined",
    );
    // Along λ_T, λ_D (so D̄) is held.
    let along_t = lambda_d
        .sweep(Swept::LambdaT, (1.0, 10.0, 3), &Brackets)
        .unwrap();
    assert!(close(along_t.structure.d_bar().unwrap(), 4.0 / 3.0));
    let si = RawInput {
        bending_stiffness: Some(2e-19),
        et: None,
        ..graphene()
    };
    let e = si.with_axis(("x", MapAxis::Et), 340.0, &Brackets);
    refused(
        e,
        "bending_stiffness",
        "x <et> and <bending_stiffness> cannot be combined",
    );
    assert!(si.with_axis(("y", MapAxis::Gamma), 0.2, &Brackets).is_err());
    let held = RawInput {
        gamma: None,
        ..si.clone()
    };
    assert!(held
        .with_axis(("y", MapAxis::Gamma), 0.2, &Brackets)
        .is_ok());
    let d_bar = RawInput {
        d_bar: Some(0.1),
        lambda_e: None,
        ..dimensionless()
    };
    let e = d_bar.with_axis(("x", MapAxis::Lambda), 1.0, &Brackets);
    refused(
        e,
        "d_bar",
        "x <lambda_e> and <d_bar> cannot be combined: the λ axis",
    );
    assert!(d_bar
        .with_axis(("x", MapAxis::LambdaE), 1.0, &Brackets)
        .is_ok());
}
