//! `tabor map`: bad input is refused before any solve (exit 2, one line
//! naming the flag as written), and an existing output survives it.

use crate::common::assert_rejected;

/// `tabor map` over λ_E × λ_T with `extra` arguments.
fn map(extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = [
        "map",
        "--x",
        "lambda-e",
        "--x-range",
        "0.01:1",
        "--y",
        "lambda-t",
        "--y-range",
        "0.1:10",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.push(
        std::env::temp_dir()
            .join(format!("tabor-map-{}.csv", std::process::id()))
            .display()
            .to_string(),
    );
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

fn rejected(extra: &[&str], message: &str) {
    let args = map(extra);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_rejected(&args, message);
}

#[test]
fn bad_map_input_names_the_flag() {
    rejected(
        &["--rf-bar", "100", "--points", "41"],
        "--points = \"41\" is not NXxNY",
    );
    rejected(
        &["--rf-bar", "100", "--points", "1x5"],
        "--points (x) = 1 is outside [2, 1000]",
    );
    rejected(
        &["--rf-bar", "100", "--lambda-e", "3"],
        "--x lambda-e and --lambda-e cannot be combined",
    );
    rejected(
        &["--rf-bar", "100", "--mark", "1"],
        "--mark = \"1\" is not X,Y",
    );
    rejected(
        &["--rf-bar", "100", "--mark", "-1,2"],
        "both values must be positive",
    );
    rejected(&["--lambda-p", "1"], "--rf-bar is required");
    let args = [
        "map",
        "--x",
        "lambda-e",
        "--x-range",
        "0:1",
        "--y",
        "lambda-t",
        "--y-range",
        "0.1:10",
        "--rf-bar",
        "100",
        "--out",
        "x.csv",
    ];
    assert_rejected(&args, "--x-range = 0 is outside (0, inf)");
    let args = [
        "map",
        "--x",
        "lambda-e",
        "--x-range",
        "1e-3:1e5",
        "--y",
        "lambda-t",
        "--y-range",
        "0.1:10",
        "--rf-bar",
        "100",
        "--out",
        "x.csv",
    ];
    assert_rejected(&args, "--x-range (lambda-e) = 15848.93");
    let args = [
        "map",
        "--x",
        "rs",
        "--x-range",
        "1e-7:1e-6",
        "--y",
        "lambda-t",
        "--y-range",
        "0.1:10",
        "--rf-bar",
        "100",
        "--out",
        "x.csv",
    ];
    assert_rejected(&args, "--rs and --rf-bar cannot be combined");
    let args = [
        "map",
        "--x",
        "lambda",
        "--x-range",
        "0.1:10",
        "--y",
        "rf-bar",
        "--y-range",
        "10:100",
        "--lambda-t",
        "1",
        "--out",
        "x.csv",
    ];
    assert_rejected(
        &args,
        "the axis lambda is lambda_E of a membrane without pretension",
    );
    let args = [
        "map",
        "--x",
        "lambda-e",
        "--x-range",
        "1:2",
        "--y",
        "lambda-t",
        "--y-range",
        "1:2",
        "--rf-bar",
        "100",
        "--out",
        "/proc/x.csv",
    ];
    assert_rejected(&args, "/proc/x.csv");
}
