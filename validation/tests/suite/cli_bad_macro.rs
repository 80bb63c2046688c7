//! The bad-input corpus of `curve` and `macro`, as `cli_bad_input.rs`:
//! every case exits 2 with one stderr line naming the parameter as the
//! user wrote it.

use crate::cli_bad_input::args;
use crate::common::{assert_all_rejected, leak, scratch};

#[test]
fn curve_and_macro_corpus() {
    let dir = scratch("corpus-cli-macro");
    let csv = leak(dir.join("c.csv").display().to_string());
    let d = |cmd: &'static str, extra: &[&'static str]| {
        args(&[cmd, "--lambda-e", "1", "--rf-bar", "100"], extra)
    };
    let macro_ =
        |extra: &[&'static str]| args(&["macro", "--gamma-bar", "0.05", "--alpha", "0.1"], extra);
    let cases: Vec<(Vec<&str>, &str)> = vec![
        // Curve and macro.
        (
            d("curve", &["--out", csv, "--h-max", "nan"]),
            "--h-max = NaN is outside (-0.2, inf)",
        ),
        (
            d("curve", &["--out", csv, "--h-max", "-1"]),
            "--h-max = -1 is outside",
        ),
        (d("curve", &[]), "--out <OUT>"),
        (
            vec!["macro", "--gamma-bar", "-1", "--alpha", "0.1"],
            "--gamma-bar = -1 is outside (0, inf)",
        ),
        (
            vec!["macro", "--gamma-bar", "0.05", "--alpha", "0"],
            "--alpha = 0 is outside",
        ),
        (
            macro_(&["--t-pre-bar", "-1"]),
            "--t-pre-bar = -1 is outside [0, inf)",
        ),
        (
            macro_(&["--p-bar", "-1"]),
            "--p-bar = -1 is outside [0, inf)",
        ),
        (macro_(&["--nu", "0.6"]), "--nu = 0.6 is outside (-1, 0.5)"),
        (macro_(&["--a-max", "-1"]), "--a-max = -1 is outside"),
        (macro_(&["--a-max", "-inf"]), "--a-max = -inf is outside"),
        (
            vec!["macro", "--alpha", "0.1"],
            "--gamma-bar is required with --alpha",
        ),
        // One name, one quantity: SI and dimensionless macro input do not mix.
        (
            macro_(&["--gamma", "0.2"]),
            "--gamma and --gamma-bar cannot be combined",
        ),
        (
            macro_(&["--t-pre", "0.1"]),
            "--t-pre and --gamma-bar cannot be combined",
        ),
        (
            vec!["macro", "--et", "340", "--gamma", "0.2", "--rs", "4e-7"],
            "--rf is required (or give --gamma-bar and --alpha)",
        ),
        (
            vec![
                "macro", "--et", "340", "--gamma", "-0.2", "--rs", "4e-7", "--rf", "2e-6",
            ],
            "--gamma = -0.2 is outside (0, inf)",
        ),
        (vec!["macro", "--z0", "1e-9"], "unexpected argument '--z0'"),
    ];
    assert_all_rejected(cases);
    assert!(
        crate::common::files(&dir).is_empty(),
        "no output or temporary left behind"
    );
}
