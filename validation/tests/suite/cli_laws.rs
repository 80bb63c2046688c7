//! The command line's law selection and its newer commands: `--law` on the
//! micro jobs (TOML `law`, JSON `"law"`), `macro` from SI input, and
//! `tabor bradley`.

use crate::common::{assert_rejected, scratch, tabor, write};
use approx::assert_relative_eq;
use tabor_framework::prelude::Scheme;
use tabor_models::bradley::pressurized_pull_off;
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// The JSON object `tabor args` printed (exit 0).
fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = tabor(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(out.trim()).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

const GRAPHENE: [&str; 10] = [
    "--et", "340", "--gamma", "0.2125", "--rs", "4e-7", "--rf", "2e-6", "--z0", "1e-9",
];

#[test]
fn lj_3_9_by_exponents_is_the_default_law() {
    let pulloff = |extra: &[&str]| {
        let args: Vec<&str> = ["pulloff", "--json"]
            .into_iter()
            .chain(GRAPHENE)
            .chain(extra.iter().copied())
            .collect();
        json(&args)
    };
    let default = pulloff(&[]);
    let by_exponents = pulloff(&["--law", "lj:3,9"]);
    assert_eq!(default["law"], "lj-3-9");
    assert_eq!(by_exponents["law"], "lj:3,9");
    let f = |v: &serde_json::Value| v["F_c"].as_f64().unwrap();
    assert_relative_eq!(f(&by_exponents), f(&default), max_relative = 1e-12);
    // The same from a file's `law` key.
    let dir = scratch("cli-laws-toml");
    let si = "et = \"340 N/m\"\ngamma = \"0.2125 J/m2\"\nrs = \"400 nm\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n";
    let file = write(&dir, "lj.toml", &format!("{si}law = \"lj:3,9\"\n"));
    let from_file = json(&["run", &file, "--json"]);
    assert_eq!(from_file["law"], "lj:3,9");
    assert_relative_eq!(f(&from_file), f(&default), max_relative = 1e-12);
}

#[test]
fn morse_runs_the_pull_off() {
    let v = json(&[
        "pulloff",
        "--lambda-e",
        "1",
        "--rf-bar",
        "100",
        "--law",
        "morse:0.5",
        "--json",
    ]);
    assert_eq!(v["law"], "morse:0.5");
    let (f_c, error) = (v["F_c"].as_f64().unwrap(), v["F_c_error"].as_f64().unwrap());
    assert!(f_c > 1.0 && f_c < 2.0, "{f_c}");
    assert!(error < 1e-6 * f_c, "{error}");
}

#[test]
fn a_bad_law_is_one_line_naming_it() {
    // A bad spelling lists the accepted ones; an exponent out of range
    // names the other's value as the bound.
    for (law, message) in [
        (
            "lj-4-10",
            "error: --law = \"lj-4-10\" is not one of lj-3-9, lj:N,M, morse:RANGE",
        ),
        (
            "lj:9,3",
            "error: --law = \"lj:9,3\": m = 3 is outside (9, inf)",
        ),
        (
            "lj:1,3",
            "error: --law = \"lj:1,3\": n = 1 is outside [2, 3)",
        ),
    ] {
        assert_rejected(
            &[
                "pulloff",
                "--lambda-e",
                "1",
                "--rf-bar",
                "100",
                "--law",
                law,
            ],
            message,
        );
    }
}

#[test]
fn macro_si_input_equals_its_dimensionless_groups() {
    // Γ = γ/Et = 0.05, 𝒯_pre = 0.01, P = p R_s/Et = 5e-5, α = R_s/R_f = 0.05.
    let si = json(&[
        "macro", "--et", "340", "--gamma", "17", "--t-pre", "3.4", "--p", "42500", "--rs", "4e-7",
        "--rf", "8e-6", "--json",
    ]);
    let groups = json(&[
        "macro",
        "--gamma-bar",
        "0.05",
        "--t-pre-bar",
        "0.01",
        "--p-bar",
        "5e-5",
        "--alpha",
        "0.05",
        "--json",
    ]);
    for key in ["F_c", "A_c", "Delta_c", "rs_bar"] {
        let (a, b) = (si[key].as_f64().unwrap(), groups[key].as_f64().unwrap());
        assert_relative_eq!(a, b, max_relative = 1e-8);
    }
    let force = si["pull_off_force_N"].as_f64().unwrap();
    let expected = groups["F_c"].as_f64().unwrap() * std::f64::consts::PI * 17.0 * 4e-7;
    assert_relative_eq!(force, expected, max_relative = 1e-8);
    assert_rejected(
        &[
            "macro",
            "--gamma",
            "17",
            "--gamma-bar",
            "0.05",
            "--alpha",
            "0.05",
        ],
        "--gamma and --gamma-bar cannot be combined",
    );
}

#[test]
fn bradley_gives_two_and_the_pressurized_value() {
    let rigid = json(&["bradley", "--lambda-e", "1", "--rf-bar", "1e5", "--json"]);
    assert_eq!(rigid["rigid"]["F_c"].as_f64().unwrap(), 2.0);
    assert_eq!(rigid["pressurized"], rigid["rigid"]);
    let dir = scratch("cli-bradley");
    let out = dir.join("b.csv");
    let args = [
        "bradley",
        "--lambda-e",
        "1",
        "--lambda-p",
        "1",
        "--rf-bar",
        "100",
        "--json",
        "--out",
    ];
    let v = json(&[&args[..], &[out.to_str().unwrap()]].concat());
    let d = Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: 1.0,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let problem = MicroProblem::rescaled(Lj39, &d, DEFAULT_SPACING, Scheme::Collocation).unwrap();
    let (f_c, _) = pressurized_pull_off(&Lj39, &problem.bulge.unwrap().shape);
    // The command evaluates the law as the app's `AnyLaw`, this test as
    // `Lj39`: the same formula, apart by rounding.
    assert_relative_eq!(
        v["pressurized"]["F_c"].as_f64().unwrap(),
        f_c,
        max_relative = 1e-14
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().next(), Some("H,F_rigid,F_pressurized"));
    assert_eq!(text.lines().count(), 522);
}

/// `curve` with a law other than LJ runs its branch through the pull-off
/// (H_c = 33.7): the largest force on the stable points is the pull-off's,
/// from below, to the spacing of the branch's points. Past it the
/// short-ranged Rydberg law lets go of the film within a few z0: the branch
/// ends there, exit 0, as `detached`, its last force below 1e-12 of the
/// peak (the continuation cannot go on where the film carries no load).
#[test]
fn rydberg_curve_peaks_at_its_pull_off_and_ends_detached() {
    let law = ["--lambda-e", "1", "--rf-bar", "100", "--law", "rydberg:0.5"];
    let pulloff = json(&[&["pulloff", "--json"][..], &law[..]].concat());
    let f_c = pulloff["F_c"].as_f64().unwrap();
    let error = pulloff["F_c_error"].as_f64().unwrap();
    let dir = scratch("cli-laws-rydberg-curve");
    let out = dir.join("c.csv").display().to_string();
    let (code, stdout, err) = tabor(&[&["curve", "--json", "--out", &out][..], &law].concat());
    assert_eq!(code, 0, "{err}");
    let summary: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(summary["ended"], "detached", "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("H,F,stable"));
    let rows: Vec<(f64, f64, bool)> = lines
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            (v[0].parse().unwrap(), v[1].parse().unwrap(), v[2] == "1")
        })
        .collect();
    let peak = rows
        .iter()
        .filter(|r| r.2)
        .map(|r| r.1)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        peak <= f_c + error,
        "peak {peak} above F_c = {f_c} ± {error}"
    );
    assert!(
        peak > f_c * (1.0 - 1e-3),
        "peak {peak} far below F_c = {f_c}"
    );
    let last = rows.last().unwrap().1;
    assert!(last.abs() <= 1e-12 * peak, "last force {last}");
}

/// A table in SI units (`tests/data/lj_si.csv`: LJ 3–9 with z0 = 0.5 nm,
/// γ = 0.2 J/m²) defines z0 and γ: giving either as well is refused, on
/// the command line and in a TOML file, naming both; without them the
/// pull-off runs on the table's values.
#[test]
fn an_si_table_defines_z0_and_gamma() {
    let table = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/lj_si.csv");
    let law = format!("table:{table}");
    let base = ["pulloff", "--et", "340", "--rs", "4e-7", "--rf", "2e-6"];
    let with = |extra: &[&str]| -> Vec<String> {
        base.iter()
            .chain(extra)
            .map(|s| s.to_string())
            .chain(["--law".to_string(), law.clone()])
            .collect()
    };
    let args = with(&["--gamma", "0.2"]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_rejected(
        &args,
        &format!("--gamma and --law {law} cannot be combined: the table's own work of separation is γ = 0.2 J/m²"),
    );
    let args = with(&["--z0", "1e-9"]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_rejected(
        &args,
        &format!("--z0 and --law {law} cannot be combined: the table's own zero crossing is z0 = 5e-10 m"),
    );
    let dir = scratch("si-table");
    let file = write(
        &dir,
        "job.toml",
        &format!("et = \"340 N/m\"\nrs = \"400 nm\"\nrf = \"2 um\"\ngamma = \"0.2 J/m^2\"\nlaw = \"{law}\"\n"),
    );
    assert_rejected(
        &["run", &file],
        &format!("gamma and law {law} cannot be combined"),
    );
    let args = with(&["--json"]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let report = json(&args);
    // λ_E = √(γ/Et) R_s/z0 with the table's γ and z0.
    let lambda_e = (0.2_f64 / 340.0).sqrt() * 4e-7 / 0.5e-9;
    assert_relative_eq!(
        report["lambda_E"].as_f64().unwrap(),
        lambda_e,
        max_relative = 1e-6
    );
}
