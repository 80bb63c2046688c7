//! The command line's successful runs: JSON output, SI and dimensionless
//! input on every command, configuration files.

use crate::common::{scratch, tabor, write};

#[test]
fn pulloff_json_has_the_documented_fields() {
    let (code, out, err) = tabor(&["pulloff", "--lambda-e", "0.1", "--rf-bar", "20", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    for key in [
        "F_c",
        "F_c_error",
        "H_c",
        "lambda",
        "lambda_E",
        "lambda_T",
        "lambda_p",
        "mesh_points",
    ] {
        assert!(v.get(key).is_some(), "missing {key} in {out}");
    }
    let fc = v["F_c"].as_f64().unwrap();
    assert!(fc > 1.7 && fc < 1.8, "F_c = {fc}");
}

#[test]
fn si_pulloff_reports_the_force_and_displacement_in_json_and_in_its_line() {
    // The built-in graphene case (Fig 5 middle): λ_E = 10, F_c ≈ 1.047.
    let (code, out, err) = tabor(&[
        "pulloff", "--et", "340", "--gamma", "0.2125", "--rs", "4e-7", "--rf", "2e-6", "--z0",
        "1e-9", "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    let fc = v["F_c"].as_f64().unwrap();
    let force = v["pull_off_force_N"].as_f64().unwrap();
    let expected = fc * std::f64::consts::PI * 0.2125 * 4e-7;
    assert!(
        (force / expected - 1.0).abs() < 1e-12,
        "{force} vs {expected}"
    );
    assert!((fc - 1.047).abs() < 1e-3, "{fc}");
    assert_eq!(v["geometry"], "split");
    assert_eq!(v["kind"], "force_maximum");
    // The human line carries the same force and displacement (nN, nm).
    let (code, line, err) = tabor(&[
        "pulloff", "--et", "340", "--gamma", "0.2125", "--rs", "4e-7", "--rf", "2e-6", "--z0",
        "1e-9",
    ]);
    assert_eq!(code, 0, "{err}");
    let after = |key: &str| -> f64 {
        let rest = &line[line.find(key).unwrap_or_else(|| panic!("{key} in {line}")) + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let displacement = v["pull_off_displacement_m"].as_f64().unwrap();
    assert!(
        (after("pull-off force ") / (force * 1e9) - 1.0).abs() < 1e-6,
        "{line}"
    );
    assert!(
        (after("at displacement ") / (displacement * 1e9) - 1.0).abs() < 1e-6,
        "{line}"
    );
}

/// `--json` on every command that computes: one JSON object on stdout.
#[test]
fn every_command_prints_json() {
    let dir = std::env::temp_dir().join(format!("tabor-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = |name: &str| dir.join(name).display().to_string();
    let (sweep_out, curve_out, reproduce_out) = (csv("s.csv"), csv("c.csv"), csv("r"));
    let config = dir.join("c.toml");
    std::fs::write(&config, "lambda_e = 0.1\nrf_bar = 20\n").unwrap();
    let config = config.display().to_string();
    let runs: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["pulloff", "--lambda-e", "0.1", "--rf-bar", "20", "--json"],
            "F_c",
        ),
        (
            vec![
                "sweep", "lambda-e", "--from", "0.1", "--to", "0.2", "--points", "2", "--rf-bar",
                "20", "--out", &sweep_out, "--json",
            ],
            "points",
        ),
        (
            vec![
                "curve",
                "--lambda-e",
                "0.1",
                "--rf-bar",
                "20",
                "--out",
                &curve_out,
                "--json",
            ],
            "points",
        ),
        (
            vec![
                "macro",
                "--gamma-bar",
                "0.05",
                "--t-pre-bar",
                "0.01",
                "--alpha",
                "0.1",
                "--json",
            ],
            "F_c",
        ),
        (vec!["run", &config, "--json"], "F_c"),
        (
            vec!["reproduce", "fig5", "--out", &reproduce_out, "--json"],
            "failing",
        ),
    ];
    for (args, key) in &runs {
        let (code, out, err) = tabor(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let v: serde_json::Value = serde_json::from_str(out.trim())
            .unwrap_or_else(|e| panic!("{args:?}: not one JSON object ({e}): {out}"));
        assert!(!v[key].is_null(), "{args:?}: no `{key}` in {out}");
    }
}

/// The template of `example-config` runs; a dimensionless file prints no
/// SI force or displacement (they are not defined without SI input).
#[test]
fn config_files_run_and_print_only_defined_lines() {
    let dir = scratch("cli-run");
    let (code, template, _) = tabor(&["example-config"]);
    assert_eq!(code, 0);
    let path = write(&dir, "template.toml", &template);
    let (code, out, err) = tabor(&["run", &path]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("F_c / (pi gamma R_s)"), "{out}");
    assert!(
        out.contains("pull-off force") && out.contains(" nN"),
        "{out}"
    );
    let path = write(&dir, "d.toml", "lambda_e = 1.0\nrf_bar = 100\n");
    let (code, out, err) = tabor(&["run", &path]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("F_c / (pi gamma R_s)"), "{out}");
    assert!(!out.contains("NaN"), "{out}");
    assert!(
        !out.contains("pull-off force") && !out.contains("displacement"),
        "{out}"
    );
}

/// Rows of a sweep CSV, the header dropped.
fn rows(path: &std::path::Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// A sweep from SI input on the command line: the swept λ replaces the one
/// derived from the SI input, as in a configuration file, and gives the
/// rows of the equivalent dimensionless sweep (𝓡_f = 2 µm/√(1 nm · 400 nm) = 100).
#[test]
fn si_sweeps_run_on_the_command_line_as_in_files() {
    let dir = scratch("cli-si-sweep");
    let out = |name: &str| dir.join(name).display().to_string();
    let sweep = [
        "sweep", "lambda-e", "--from", "1", "--to", "2", "--points", "2", "--jobs", "1",
    ];
    let si = [
        "--et", "340", "--gamma", "0.2125", "--rs", "4e-7", "--rf", "2e-6", "--z0", "1e-9",
    ];
    let run = |extra: &[&str], name: &str| {
        let target = out(name);
        let args: Vec<&str> = sweep
            .iter()
            .chain(extra)
            .copied()
            .chain(["--out", &target])
            .collect();
        let (code, _, err) = tabor(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        rows(&dir.join(name))
    };
    let from_si = run(&si, "si.csv");
    let dimensionless = run(&["--rf-bar", "100"], "d.csv");
    let config = write(
        &dir,
        "si.toml",
        &format!(
            "et = \"340 N/m\"\ngamma = \"0.2125 J/m2\"\nrs = \"400 nm\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n\
             [sweep]\nparameter = \"lambda-e\"\nfrom = 1\nto = 2\npoints = 2\njobs = 1\nout = \"{}\"\n",
            out("file.csv")
        ),
    );
    let (code, _, err) = tabor(&["run", &config]);
    assert_eq!(code, 0, "{err}");
    let from_file = rows(&dir.join("file.csv"));
    assert_eq!(from_si.len(), 2);
    for ((a, b), c) in from_si.iter().zip(&dimensionless).zip(&from_file) {
        assert_eq!(a[0], b[0]);
        assert!(
            (a[2] - b[2]).abs() < 1e-9 && (a[2] - c[2]).abs() < 1e-9,
            "{a:?} {b:?} {c:?}"
        );
    }
    // λ_T swept with SI input: the pretension comes from the sweep.
    let target = out("t.csv");
    let mut args = vec![
        "sweep", "lambda-t", "--from", "10", "--to", "100", "--points", "2",
    ];
    args.extend(si);
    args.extend(["--jobs", "1", "--out", &target]);
    let (code, _, err) = tabor(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows(&dir.join("t.csv")).len(), 2);
}
