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
