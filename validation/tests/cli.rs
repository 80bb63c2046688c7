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
        let (code, _, err) = tabor(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains(message),
            "{args:?}: expected `{message}` in `{err}`"
        );
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    }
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
        let (code, _, err) = tabor(&["run", path]);
        assert_eq!(code, 2, "{path}: {err}");
        assert!(
            err.contains(message),
            "{path}: expected `{message}` in `{err}`"
        );
        assert!(!err.contains("panicked"));
    }
    let (code, template, _) = tabor(&["example-config"]);
    assert_eq!(code, 0);
    let path = write("template.toml", &template);
    let (code, out, err) = tabor(&["run", &path]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("F_c / (pi gamma R_s)"), "{out}");
}
