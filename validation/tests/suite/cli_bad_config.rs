//! The bad-input corpus of configuration files (`tabor run FILE.toml`):
//! every defect class exits 2 with one stderr line naming the file, the
//! key as written (with the line, for syntax and type errors), and never
//! panics.

use crate::common::{assert_all_rejected, leak, scratch, write};

#[test]
fn configuration_file_corpus() {
    let dir = scratch("corpus-toml");
    let si =
        "et = \"340 N/m\"\ngamma = \"0.2 J/m2\"\nrs = \"400 nm\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n";
    let dimensionless = "lambda_e = 1.0\nrf_bar = 100\n";
    let csv = dir.join("s.csv").display().to_string();
    let sweep = |parameter: &str| {
        format!("[sweep]\nparameter = \"{parameter}\"\nfrom = 0.1\nto = 1\npoints = 3\nout = \"{csv}\"\n")
    };
    let e = sweep("lambda-e");
    let only_rf = "rf_bar = 100\n";
    let cases: Vec<(String, &str)> = vec![
        // Units, numbers, keys, syntax: the line and the key.
        (
            si.replace("400 nm", "4 furlong"),
            "rs = \"4 furlong\": unknown unit `furlong`",
        ),
        (si.replace("1 nm", "1 kPa"), "unknown unit `kPa`"),
        ("et = \"abc N/m\"\n".into(), "`abc` is not a number"),
        (
            "nu = 0.2\net = 340\n".into(),
            "line 2: et: expected a quantity string such as \"340 N/m\", found integer 340",
        ),
        (format!("{si}et = \"1 N/m\"\n"), "line 6: et: duplicate key"),
        (
            "lambda_e = \"1\"\nrf_bar = 100\n".into(),
            "line 1: lambda_e: expected a number, found string",
        ),
        (
            format!("{only_rf}{}", e.replace("points = 3", "points = -3")),
            "line 6: sweep.points: expected a whole number",
        ),
        ("et = [1,\n".into(), "line 1"),
        (
            format!("{dimensionless}colour = 3\n"),
            "line 3: unknown field `colour`",
        ),
        ("et = \"340 N/m\"\n".into(), "gamma is required"),
        (
            format!("{dimensionless}{}", sweep("gamma")),
            "sweep.parameter = \"gamma\" is not one of",
        ),
        (
            format!(
                "{dimensionless}{}",
                e.replace(&format!("out = \"{csv}\"\n"), "")
            ),
            "missing field `out`",
        ),
        // Values out of range, under the key's name.
        (si.replace("340 N/m", "-340 N/m"), "et = -340"),
        (si.replace("0.2 J/m2", "0 J/m2"), "gamma = 0"),
        (si.replace("400 nm", "0 nm"), "rs = 0"),
        (si.replace("2 um", "-2 um"), "rf = -2e-6 is outside"),
        (format!("{si}t_pre = \"-1 N/m\"\n"), "t_pre = -1"),
        (format!("{si}p = \"-2 kPa\"\n"), "p = -2000"),
        (format!("{si}nu = 0.5\n"), "nu = 0.5 is outside (-1, 0.5)"),
        (
            si.replace("1 nm", "1e-300 nm"),
            "(derived from et, gamma, rs, z0)",
        ),
        (
            dimensionless.replace("1.0", "1e12"),
            "lambda_e = 1000000000000",
        ),
        (
            dimensionless.replace("1.0", "1e308"),
            "lambda_e = 1e308 is outside",
        ),
        (dimensionless.replace("100", "0"), "rf_bar = 0"),
        (format!("{dimensionless}lambda_t = 0\n"), "lambda_t = 0"),
        (
            format!("{dimensionless}tol = 0.5\n"),
            "tol = 0.5 is outside [1e-10, 1e-2]",
        ),
        (
            format!("{dimensionless}law = \"hertz\"\n"),
            "law = \"hertz\" is not one of lj-3-9, lj:N,M, morse:RANGE",
        ),
        (
            format!("{only_rf}law = \"morse:0\"\n{e}"),
            "law = \"morse:0\": range = 0 is outside (0, inf)",
        ),
        (
            format!("{only_rf}tol = 1e-8\n{e}"),
            "tol and [sweep] cannot be combined",
        ),
        (format!("{dimensionless}lambda_p = -1\n"), "lambda_p = -1"),
        (
            format!("{dimensionless}nu = 0.5\n"),
            "nu = 0.5 is outside (-1, 0.5)",
        ),
        (
            "lambda_e = 1.0\n".into(),
            "rf_bar is required with lambda_e",
        ),
        // Conflicting keys, both named.
        (
            format!("{dimensionless}{si}"),
            "et and lambda_e cannot be combined",
        ),
        (
            format!("{si}lambda_t = 10\n"),
            "et and lambda_t cannot be combined",
        ),
        (
            format!("{dimensionless}t_pre = \"1 N/m\"\n"),
            "t_pre and lambda_e cannot be combined",
        ),
        (
            format!("{dimensionless}{e}"),
            "sweep.parameter = \"lambda-e\" and lambda_e cannot be combined",
        ),
        (
            format!("{dimensionless}lambda_t = 10\n{}", sweep("lambda-t")),
            "sweep.parameter = \"lambda-t\" and lambda_t",
        ),
        (
            format!("{si}t_pre = \"1 N/m\"\n{}", sweep("lambda-t")),
            "sweep.parameter = \"lambda-t\" and t_pre",
        ),
        (
            format!("{si}p = \"1 kPa\"\n{}", sweep("lambda-p")),
            "sweep.parameter = \"lambda-p\" and p cannot",
        ),
        // The sweep table.
        (
            format!("{only_rf}{}", e.replace("from = 0.1", "from = -1")),
            "sweep.from = -1 is outside (0, inf)",
        ),
        (
            format!("{only_rf}{}", e.replace("to = 1", "to = 0")),
            "sweep.to = 0",
        ),
        (
            format!("{only_rf}{}", e.replace("to = 1", "to = 1e308")),
            "sweep.to = 1e308 is outside",
        ),
        (
            format!("{only_rf}{}", e.replace("points = 3", "points = 1")),
            "sweep.points = 1 is outside [2, 100000]",
        ),
        (
            format!(
                "{only_rf}{}",
                e.replace("points = 3", "points = 1000000000000")
            ),
            "sweep.points = 1000000000000",
        ),
        (format!("{only_rf}{e}jobs = 0\n"), "sweep.jobs = 0"),
        (
            format!("{only_rf}{}", e.replace(&csv, "/proc/x.csv")),
            "sweep.out = \"/proc/x.csv\" cannot be written",
        ),
        (
            format!("{only_rf}{}", e.replace(&csv, &dir.display().to_string())),
            "it is a folder",
        ),
    ];
    let absent = leak(dir.join("absent.toml").display().to_string());
    let mut runs: Vec<(Vec<&str>, &str)> = cases
        .iter()
        .enumerate()
        .map(|(k, (text, message))| {
            (
                vec!["run", leak(write(&dir, &format!("case{k}.toml"), text))],
                *message,
            )
        })
        .collect();
    runs.push((vec!["run", absent], "absent.toml"));
    assert_all_rejected(runs);
    assert!(!dir.join("s.csv").exists());
}
