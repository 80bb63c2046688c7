//! The command line: JSON output and exit codes for bad input (2), without panics.

use std::process::Command;

fn tabor(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tabor"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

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
fn si_pulloff_json_has_the_force_in_newtons() {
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
}

#[test]
fn bad_inputs_exit_2_with_a_named_parameter() {
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "pulloff",
                "--lambda-e",
                "1",
                "--rf-bar",
                "100",
                "--nu",
                "0.7",
            ],
            "nu = 0.7 is outside (-1, 0.5)",
        ),
        (
            &[
                "pulloff",
                "--lambda-e",
                "1",
                "--rf-bar",
                "100",
                "--nu",
                "0.5",
            ],
            "nu = 0.5 is outside",
        ),
        (
            &["pulloff", "--lambda-e", "-1", "--rf-bar", "100"],
            "lambda_e = -1",
        ),
        (
            &["pulloff", "--lambda-e", "NaN", "--rf-bar", "100"],
            "lambda_e = NaN",
        ),
        (
            &["pulloff", "--lambda-e", "1e12", "--rf-bar", "100"],
            "lambda_e = 1000000000000",
        ),
        (
            &["pulloff", "--lambda-e", "1", "--rf-bar", "0"],
            "rf_bar = 0",
        ),
        (
            &["pulloff", "--lambda-e", "1", "--rf-bar", "inf"],
            "rf_bar = inf",
        ),
        (&["pulloff", "--lambda-e", "1"], "--rf-bar is required"),
        (
            &[
                "pulloff",
                "--et",
                "340",
                "--gamma",
                "0.2",
                "--rs=-4e-7",
                "--rf",
                "2e-6",
                "--z0",
                "1e-9",
            ],
            "rs = -0.0000004",
        ),
        (
            &[
                "pulloff", "--et", "0", "--gamma", "0.2", "--rs", "4e-7", "--rf", "2e-6", "--z0",
                "1e-9",
            ],
            "et = 0",
        ),
        (
            &[
                "pulloff", "--et", "340", "--gamma", "0.2", "--rs", "4e-7", "--rf", "2e-6",
            ],
            "--z0 is required",
        ),
        (
            &[
                "pulloff", "--et", "340", "--gamma", "0.2", "--rs", "4e-7", "--rf", "2e-6", "--z0",
                "1e-9", "--t-pre", "-1",
            ],
            "t_pre = -1",
        ),
        (
            &["pulloff", "--lambda-e", "abc", "--rf-bar", "100"],
            "invalid value",
        ),
        (&["frobnicate"], "unrecognized subcommand"),
    ];
    for (args, message) in cases {
        assert_rejected(args, message);
    }
}

/// `tabor args` exits 2 with `message` on stderr, and does not panic.
fn assert_rejected(args: &[&str], message: &str) {
    let (code, _, err) = tabor(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(
        err.contains(message),
        "{args:?}: expected `{message}` in `{err}`"
    );
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
}

#[test]
fn config_files_errors_exit_2_and_the_template_runs() {
    let dir = std::env::temp_dir().join(format!("tabor-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let cases: Vec<(String, &str)> = vec![
        (write("unit.toml", "et = \"340 N/m\"\ngamma = \"0.2 J/m2\"\nrs = \"4 furlong\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n"), "unknown unit `furlong`"),
        (write("number.toml", "et = \"abc N/m\"\n"), "`abc` is not a number"),
        (write("malformed.toml", "et = [1,\n"), "malformed.toml"),
        (write("field.toml", "lambda_e = 1.0\nrf_bar = 100\ncolour = 3\n"), "unknown field `colour`"),
        (write("missing.toml", "et = \"340 N/m\"\n"), "gamma is required"),
        (write("nu.toml", "lambda_e = 1.0\nrf_bar = 100\nnu = 0.5\n"), "nu = 0.5 is outside (-1, 0.5)"),
        (write("sweep.toml", "lambda_e = 1.0\nrf_bar = 100\n[sweep]\nparameter = \"gamma\"\nfrom = 1\nto = 2\npoints = 3\nout = \"x.csv\"\n"), "sweep.parameter"),
        (dir.join("absent.toml").display().to_string(), "absent.toml"),
    ];
    for (path, message) in &cases {
        assert_rejected(&["run", path], message);
    }
    let (code, template, _) = tabor(&["example-config"]);
    assert_eq!(code, 0);
    let path = write("template.toml", &template);
    let (code, out, err) = tabor(&["run", &path]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("F_c / (pi gamma R_s)"), "{out}");
}

/// Every flag of every command with a bad value: exit 2 and the parameter
/// named (or clap's message for a malformed one), never a panic.
#[test]
fn every_flag_rejects_bad_values() {
    let si = [
        "--et", "340", "--gamma", "0.2", "--rs", "4e-7", "--rf", "2e-6", "--z0", "1e-9",
    ];
    // SI input with one flag replaced (or added) by `extra = [flag, value]`
    // or `[flag=value]`.
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let flag = extra[0].split('=').next().unwrap_or(extra[0]);
        let mut v = vec!["pulloff"];
        let mut k = 0;
        while k < si.len() {
            if si[k] == flag {
                k += 2;
                continue;
            }
            v.push(si[k]);
            k += 1;
        }
        v.extend(extra);
        v
    };
    let dimensionless = |cmd: &'static str, extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = vec![cmd, "--lambda-e", "1", "--rf-bar", "100"];
        v.extend(extra);
        v
    };
    let sweep = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = vec![
            "sweep",
            "lambda-e",
            "--rf-bar",
            "100",
            "--out",
            "/tmp/tabor-never.csv",
        ];
        v.extend(extra);
        v
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            dimensionless("pulloff", &["--lambda-t", "0"]),
            "lambda_t = 0 is outside",
        ),
        (
            dimensionless("pulloff", &["--lambda-p", "-2"]),
            "lambda_p = -2 is outside",
        ),
        (dimensionless("pulloff", &["--et", "340"]), "not both"),
        (
            dimensionless("pulloff", &["--json", "--nu", "nan"]),
            "nu = NaN is outside",
        ),
        (
            with(&["--gamma", "-0.2"]),
            "gamma = -0.2 is outside (0, inf)",
        ),
        (with(&["--rf", "0"]), "rf = 0 is outside (0, inf)"),
        (with(&["--z0=-1e-9"]), "z0 = -0.000000001 is outside"),
        (with(&["--p", "-5"]), "p = -5 is outside [0, inf)"),
        (with(&["--t-pre", "nan"]), "t_pre = NaN"),
        (with(&["--nu", "-1"]), "nu = -1 is outside (-1, 0.5)"),
        (
            sweep(&["--from", "-1", "--to", "1"]),
            "lambda_e = -1 is outside",
        ),
        (
            sweep(&["--from", "0.1", "--to", "inf"]),
            "to = inf is outside (0, inf)",
        ),
        (
            sweep(&["--from", "0.1", "--to", "1", "--points", "1"]),
            "points = 1 is outside [2, inf)",
        ),
        (
            sweep(&["--from", "0.1", "--to", "1", "--jobs", "0"]),
            "jobs = 0 is outside [1, inf)",
        ),
        (
            vec![
                "sweep", "lambda-q", "--from", "0.1", "--to", "1", "--rf-bar", "100", "--out",
                "x.csv",
            ],
            "invalid value 'lambda-q'",
        ),
        (
            vec![
                "sweep", "lambda-e", "--from", "0.1", "--to", "1", "--rf-bar", "100",
            ],
            "--out <OUT>",
        ),
        (
            dimensionless(
                "curve",
                &["--out", "/tmp/tabor-never.csv", "--h-max", "nan"],
            ),
            "h_max = NaN is outside (-0.2, inf)",
        ),
        (
            dimensionless("curve", &["--out", "/tmp/tabor-never.csv", "--h-max", "-1"]),
            "h_max = -1 is outside",
        ),
        (dimensionless("curve", &[]), "--out <OUT>"),
        (
            vec!["macro", "--gamma", "-1", "--alpha", "0.1"],
            "gamma = -1 is outside (0, inf)",
        ),
        (
            vec!["macro", "--gamma", "0.05", "--alpha", "0"],
            "alpha = 0 is outside",
        ),
        (
            vec![
                "macro", "--gamma", "0.05", "--alpha", "0.1", "--t-pre", "-1",
            ],
            "t_pre = -1 is outside [0, inf)",
        ),
        (
            vec!["macro", "--gamma", "0.05", "--alpha", "0.1", "--p", "-1"],
            "p = -1 is outside [0, inf)",
        ),
        (
            vec!["macro", "--gamma", "0.05", "--alpha", "0.1", "--nu", "0.6"],
            "nu = 0.6 is outside (-1, 0.5)",
        ),
        (
            vec![
                "macro", "--gamma", "0.05", "--alpha", "0.1", "--a-max", "-1",
            ],
            "a_max = -1 is outside",
        ),
        (vec!["macro", "--alpha", "0.1"], "--gamma <GAMMA>"),
        (vec!["reproduce", "fig9"], "invalid value 'fig9'"),
        (
            vec!["reproduce", "fig3", "--jobs", "0"],
            "jobs = 0 is outside [1, inf)",
        ),
        (vec!["run"], "<FILE>"),
    ];
    for (args, message) in &cases {
        assert_rejected(args, message);
    }
}

/// Every config key with a bad value: exit 2, the key named.
#[test]
fn every_config_key_rejects_bad_values() {
    let dir = std::env::temp_dir().join(format!("tabor-keys-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let si =
        "et = \"340 N/m\"\ngamma = \"0.2 J/m2\"\nrs = \"400 nm\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n";
    let dimensionless = "lambda_e = 1.0\nrf_bar = 100\n";
    let sweep = "[sweep]\nparameter = \"lambda-e\"\nfrom = 0.1\nto = 1\npoints = 3\nout = \"/tmp/tabor-never.csv\"\n";
    let cases: Vec<(String, &str)> = vec![
        (si.replace("340 N/m", "-340 N/m"), "et = -340"),
        (si.replace("0.2 J/m2", "0 J/m2"), "gamma = 0"),
        (si.replace("400 nm", "0 nm"), "rs = 0"),
        (si.replace("2 um", "-2 um"), "rf = -0.000002"),
        (si.replace("1 nm", "1 kPa"), "unknown unit `kPa`"),
        (format!("{si}t_pre = \"-1 N/m\"\n"), "t_pre = -1"),
        (format!("{si}p = \"-2 kPa\"\n"), "p = -2000"),
        (format!("{si}nu = 0.5\n"), "nu = 0.5 is outside"),
        (
            dimensionless.replace("1.0", "1e12"),
            "lambda_e = 1000000000000",
        ),
        (dimensionless.replace("100", "0"), "rf_bar = 0"),
        (format!("{dimensionless}lambda_t = 0\n"), "lambda_t = 0"),
        (format!("{dimensionless}{si}"), "not both"),
        (format!("{dimensionless}lambda_p = -1\n"), "lambda_p = -1"),
        (
            format!(
                "{dimensionless}{}",
                sweep.replace("from = 0.1", "from = -1")
            ),
            "from = -1 is outside (0, inf)",
        ),
        (
            format!("{dimensionless}{}", sweep.replace("to = 1", "to = 0")),
            "to = 0",
        ),
        (
            format!(
                "{dimensionless}{}",
                sweep.replace("points = 3", "points = 1")
            ),
            "points = 1",
        ),
        (format!("{dimensionless}{}jobs = 0\n", sweep), "jobs = 0"),
        (
            format!(
                "{dimensionless}{}",
                sweep.replace("out = \"/tmp/tabor-never.csv\"\n", "")
            ),
            "missing field `out`",
        ),
    ];
    for (k, (text, message)) in cases.iter().enumerate() {
        let path = dir.join(format!("case{k}.toml"));
        std::fs::write(&path, text).unwrap();
        assert_rejected(&["run", &path.display().to_string()], message);
    }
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
                "macro", "--gamma", "0.05", "--t-pre", "0.01", "--alpha", "0.1", "--json",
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

/// An unwritable output is not bad input: exit 1, the path named.
#[test]
fn unwritable_outputs_exit_1_naming_the_path() {
    let bad = "/nonexistent-dir/tabor/x.csv";
    for args in [
        vec![
            "sweep", "lambda-e", "--from", "0.1", "--to", "0.2", "--points", "2", "--rf-bar", "20",
            "--out", bad,
        ],
        vec!["curve", "--lambda-e", "0.1", "--rf-bar", "20", "--out", bad],
        vec![
            "macro", "--gamma", "0.05", "--t-pre", "0.01", "--alpha", "0.1", "--out", bad,
        ],
        vec!["reproduce", "fig5", "--out", "/proc/tabor-cannot-create"],
    ] {
        let (code, _, err) = tabor(&args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(
            err.contains("nonexistent-dir") || err.contains("/proc/tabor-cannot-create"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"));
    }
}
