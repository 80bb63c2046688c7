//! A plate through the command line and TOML: the JSON keys, agreement
//! with the models-level `MicroProblem` on `Plate`, and the bending inputs'
//! units and refusals (the out-of-range values are in the shared corpus).

use crate::common::{assert_rejected, scratch, tabor, write};
use serde_json::Value;
use tabor_framework::prelude::Scheme;
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::structure::Plate;
use tabor_models::tabor::Dimensionless;
use tabor_models::tabor_plate::combined_lambda_with_bending;
use tabor_models::traction::Lj39;

/// The JSON object `tabor args` prints (exit 0).
fn json(args: &[&str]) -> Value {
    let (code, out, err) = tabor(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(out.trim()).unwrap()
}

#[test]
fn plate_pull_off_is_the_models_one_and_names_its_structure() {
    let v = json(&[
        "pulloff",
        "--lambda-e",
        "1",
        "--rf-bar",
        "100",
        "--d-bar",
        "0.1",
        "--json",
    ]);
    assert_eq!(v["structure"], "plate");
    assert_eq!(v["D_bar"], 0.1);
    // λ_D = λ_E²/D̄, and λ the combination with bending.
    let lambda_d = v["lambda_D"].as_f64().unwrap();
    assert!((lambda_d - 10.0).abs() < 1e-12);
    let combined = combined_lambda_with_bending(1.0, f64::INFINITY, f64::INFINITY, 10.0);
    assert!((v["lambda"].as_f64().unwrap() - combined).abs() < 1e-12);
    // The same F_c as the plate's own problem, within the error bars.
    let d = Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let plate = Plate::new(0.1).unwrap();
    let problem =
        MicroProblem::rescaled_with(Lj39, plate, &d, DEFAULT_SPACING, Scheme::Collocation).unwrap();
    let direct = problem.pull_off(&mut ()).unwrap();
    let (f_c, error) = (v["F_c"].as_f64().unwrap(), v["F_c_error"].as_f64().unwrap());
    assert!(
        (f_c - direct.f_c).abs() <= error + direct.f_c_error,
        "{f_c} ± {error} against {} ± {}",
        direct.f_c,
        direct.f_c_error
    );
    // The membrane's keys are there, null.
    let m = json(&[
        "pulloff",
        "--lambda-e",
        "1",
        "--rf-bar",
        "100",
        "--json",
        "--tol",
        "1e-4",
    ]);
    assert_eq!(m["structure"], "membrane");
    assert!(m["lambda_D"].is_null() && m["D_bar"].is_null());
}

#[test]
fn toml_bending_takes_units_and_the_text_names_the_plate() {
    let dir = scratch("cli_plate_toml");
    // λ_E = 1, 𝓡_f = 31.6 (a small case), D = 1.4 eV: D̄ = 2.243e-19/(340 · 1e-18).
    let si = "et = \"340 N/m\"\ngamma = \"0.2125 J/m2\"\nrs = \"40 nm\"\nrf = \"200 nm\"\nz0 = \"1 nm\"\ntol = 1e-4\n";
    let ev = write(
        &dir,
        "ev.toml",
        &format!("{si}bending_stiffness = \"1.4 eV\"\n"),
    );
    let v = json(&["run", &ev, "--json"]);
    let d_bar = v["D_bar"].as_f64().unwrap();
    assert!(
        (d_bar - 1.4 * 1.602_176_634e-19 / 340e-18).abs() < 1e-15,
        "{d_bar}"
    );
    assert!((v["bending_stiffness_N_m"].as_f64().unwrap() - 2.243_047_287_6e-19).abs() < 1e-28);
    let (code, out, _) = tabor(&["run", &ev]);
    assert_eq!(code, 0);
    let named =
        |l: &str| l.trim_start().starts_with("structure") && l.trim_end().ends_with("plate");
    assert!(out.lines().any(named), "{out}");
    // The same D in N m, and a unit that is not one.
    let nm = write(
        &dir,
        "nm.toml",
        &format!("{si}bending_stiffness = \"2.2430472876e-19 N m\"\n"),
    );
    let w = json(&["run", &nm, "--json"]);
    assert!((w["D_bar"].as_f64().unwrap() - d_bar).abs() < 1e-12 * d_bar);
    let bad = write(
        &dir,
        "bad.toml",
        &format!("{si}bending_stiffness = \"1.4 kcal\"\n"),
    );
    assert_rejected(
        &["run", &bad],
        "bending_stiffness = \"1.4 kcal\": unknown unit `kcal`",
    );
}

#[test]
fn bending_flags_are_refused_where_they_do_not_apply() {
    assert_rejected(
        &[
            "sweep",
            "lambda-e",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "2",
            "--rf-bar",
            "100",
            "--lambda-d",
            "3",
            "--out",
            "x.csv",
        ],
        "--lambda-d and sweep lambda-e cannot be combined",
    );
    assert_rejected(
        &["--bending", "pulloff", "--lambda-e", "1", "--rf-bar", "100"],
        "--bending is an option of the built-in example",
    );
    assert_rejected(
        &[
            "infer",
            "--force",
            "1e-7",
            "--et",
            "340",
            "--rs",
            "4e-7",
            "--rf",
            "2e-6",
            "--z0",
            "1e-9",
            "--bending-stiffness",
            "-1 eV",
        ],
        "--bending-stiffness = -1.602176634e-19 is outside (0, inf)",
    );
}
