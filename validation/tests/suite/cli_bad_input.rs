//! The bad-input corpus of the command line: every defect class exits 2
//! with one stderr line naming the parameter as the user wrote it (a flag,
//! a path), and never panics. Configuration files: `cli_bad_config.rs`;
//! `curve` and `macro`: `cli_bad_macro.rs`.

use crate::common::{assert_all_rejected, leak, scratch, write};

const SI: [&str; 10] = [
    "--et", "340", "--gamma", "0.2", "--rs", "4e-7", "--rf", "2e-6", "--z0", "1e-9",
];

/// `cmd` with `head` (e.g. the SI input), then `extra`.
pub(crate) fn args(head: &[&'static str], extra: &[&'static str]) -> Vec<&'static str> {
    head.iter().chain(extra).copied().collect()
}

/// `pulloff` with the SI input, `flag` replaced by `value`.
fn si_with(flag: &str, value: &'static str) -> Vec<&'static str> {
    let mut v = vec!["pulloff"];
    for pair in SI.chunks(2) {
        if pair[0] != flag {
            v.extend(pair);
        }
    }
    if !value.is_empty() {
        v.push(leak(format!("{flag}={value}")));
    }
    v
}

#[test]
fn command_line_corpus() {
    let dir = scratch("corpus-cli");
    let folder = leak(dir.display().to_string());
    let file = leak(write(&dir, "file", "x"));
    let missing = leak(dir.join("no/such/x.csv").display().to_string());
    let csv = leak(dir.join("s.csv").display().to_string());
    let d = |cmd: &'static str, extra: &[&'static str]| {
        args(&[cmd, "--lambda-e", "1", "--rf-bar", "100"], extra)
    };
    let sweep = |extra: &[&'static str]| {
        args(
            &[
                "sweep", "lambda-e", "--rf-bar", "100", "--from", "0.1", "--to", "1",
            ],
            extra,
        )
    };
    let si_sweep = |swept: &'static str, extra: &[&'static str]| {
        let head = args(
            &["sweep", swept, "--from", "1", "--to", "2", "--out", csv],
            &SI,
        );
        args(&head, extra)
    };
    let macro_ =
        |extra: &[&'static str]| args(&["macro", "--gamma-bar", "0.05", "--alpha", "0.1"], extra);
    let cases: Vec<(Vec<&str>, &str)> = vec![
        // Values out of range, under the flag's name.
        (
            d("pulloff", &["--nu", "0.7"]),
            "--nu = 0.7 is outside (-1, 0.5)",
        ),
        (d("pulloff", &["--nu", "0.5"]), "--nu = 0.5 is outside"),
        (
            d("pulloff", &["--json", "--nu", "nan"]),
            "--nu = NaN is outside",
        ),
        (
            vec!["pulloff", "--lambda-e", "-1", "--rf-bar", "100"],
            "--lambda-e = -1 is outside",
        ),
        // A model limit names the input that put the pull-off there.
        (
            vec!["pulloff", "--lambda-e", "1e4", "--rf-bar", "100"],
            "where the contact line already lies at 79 % of R_f (the input: λ_E = 10000, 𝓡_f = 100;",
        ),
        // An option that lost its value to the next option is named.
        (
            vec!["pulloff", "--et", "50", "--gamma", "--rs", "1e-6"],
            "--gamma: no value given (the next argument is the option --rs)",
        ),
        (
            vec!["infer", "--force", "--et", "50", "--rs", "1e-6"],
            "--force: no value given (the next argument is the option --et)",
        ),
        (
            sweep(&["--points", "--out", csv]),
            "--points: no value given",
        ),
        (
            vec!["pulloff", "--lambda-e", "NaN", "--rf-bar", "100"],
            "--lambda-e = NaN",
        ),
        (
            vec!["pulloff", "--lambda-e", "1e12", "--rf-bar", "100"],
            "--lambda-e = 1000000000000",
        ),
        (
            vec!["pulloff", "--lambda-e", "1e308", "--rf-bar", "100"],
            "--lambda-e = 1e308 is outside [1e-4, 1e4]",
        ),
        // Outside the accepted range: refused before any solve (λ_E = 1e-8
        // failed with exit 1, 1e6 after 33 s).
        (
            vec!["pulloff", "--lambda-e", "1e-8", "--rf-bar", "100"],
            "--lambda-e = 1e-8 is outside [1e-4, 1e4]",
        ),
        (
            vec!["pulloff", "--lambda-e", "1e6", "--rf-bar", "100"],
            "--lambda-e = 1000000 is outside [1e-4, 1e4]",
        ),
        (
            vec!["pulloff", "--lambda-e", "1e-320", "--rf-bar", "100"],
            "--lambda-e = 1e-320 is outside",
        ),
        // Non-finite values are values, not flags.
        (
            vec!["pulloff", "--lambda-e", "-inf", "--rf-bar", "100"],
            "--lambda-e = -inf is outside",
        ),
        (
            vec!["pulloff", "--lambda-e", "inf", "--rf-bar", "100"],
            "--lambda-e = inf is outside",
        ),
        (
            vec!["pulloff", "--lambda-e", "1", "--rf-bar", "-inf"],
            "--rf-bar = -inf is outside",
        ),
        (
            d("pulloff", &["--lambda-t", "0"]),
            "--lambda-t = 0 is outside",
        ),
        (
            d("pulloff", &["--lambda-p", "-2"]),
            "--lambda-p = -2 is outside",
        ),
        (
            vec!["pulloff", "--lambda-e", "1", "--rf-bar", "0"],
            "--rf-bar = 0",
        ),
        (
            vec!["pulloff", "--lambda-e", "1", "--rf-bar", "inf"],
            "--rf-bar = inf",
        ),
        (si_with("--rs", "-4e-7"), "--rs = -4e-7 is outside (0, inf)"),
        (si_with("--et", "0"), "--et = 0 is outside"),
        (
            si_with("--gamma", "-0.2"),
            "--gamma = -0.2 is outside (0, inf)",
        ),
        (si_with("--rf", "0"), "--rf = 0 is outside (0, inf)"),
        (si_with("--z0", "-1e-9"), "--z0 = -1e-9 is outside"),
        (si_with("--z0", "-inf"), "--z0 = -inf is outside"),
        (
            args(&si_with("--p", ""), &["--p", "-5"]),
            "--p = -5 is outside [0, inf)",
        ),
        (
            args(&si_with("--t-pre", ""), &["--t-pre", "nan"]),
            "--t-pre = NaN",
        ),
        (
            args(&si_with("--t-pre", ""), &["--t-pre", "-1"]),
            "--t-pre = -1",
        ),
        (
            args(&si_with("--nu", ""), &["--nu", "-1"]),
            "--nu = -1 is outside (-1, 0.5)",
        ),
        // A derived λ out of range names the SI inputs it came from.
        (
            si_with("--z0", "1e-308"),
            "(derived from --et, --gamma, --rs, --z0)",
        ),
        (si_with("--z0", "1e-308"), "check --z0 = 1e-308"),
        // Missing parameters.
        (
            vec!["pulloff", "--lambda-e", "1"],
            "--rf-bar is required with --lambda-e",
        ),
        (
            vec!["pulloff", "--rf-bar", "100"],
            "--lambda-e is required with --rf-bar",
        ),
        (si_with("--z0", ""), "--z0 is required"),
        (
            vec!["pulloff"],
            "--et is required (or give --lambda-e and --rf-bar)",
        ),
        // Conflicting inputs, both named.
        (
            d("pulloff", &["--et", "340"]),
            "--et and --lambda-e cannot be combined",
        ),
        (
            d("pulloff", &["--t-pre", "1"]),
            "--t-pre and --lambda-e cannot be combined",
        ),
        (
            d("pulloff", &["--p", "0"]),
            "--p and --lambda-e cannot be combined",
        ),
        (
            args(&si_with("--nu", ""), &["--lambda-t", "10"]),
            "--et and --lambda-t cannot be combined",
        ),
        (
            args(&si_with("--nu", ""), &["--lambda-p", "10"]),
            "--et and --lambda-p cannot be combined",
        ),
        (
            args(&si_with("--nu", ""), &["--rf-bar", "100"]),
            "--et and --rf-bar cannot be combined",
        ),
        (
            sweep(&["--lambda-e", "1", "--out", csv]),
            "sweep lambda-e and --lambda-e cannot be combined",
        ),
        (
            vec![
                "sweep",
                "lambda-t",
                "--lambda-e",
                "1",
                "--rf-bar",
                "100",
                "--lambda-t",
                "1",
                "--from",
                "1",
                "--to",
                "2",
                "--out",
                csv,
            ],
            "sweep lambda-t and --lambda-t cannot be combined",
        ),
        (
            vec![
                "sweep",
                "lambda-p",
                "--lambda-e",
                "1",
                "--rf-bar",
                "100",
                "--lambda-p",
                "1",
                "--from",
                "1",
                "--to",
                "2",
                "--out",
                csv,
            ],
            "sweep lambda-p and --lambda-p cannot be combined",
        ),
        (
            si_sweep("lambda-t", &["--t-pre", "0.1"]),
            "sweep lambda-t and --t-pre cannot be combined",
        ),
        (
            si_sweep("lambda-p", &["--p", "1000"]),
            "sweep lambda-p and --p cannot be combined",
        ),
        // The sweep's range, points and jobs.
        (
            args(
                &[
                    "sweep", "lambda-e", "--rf-bar", "100", "--from", "-1", "--to", "1", "--out",
                    csv,
                ],
                &[],
            ),
            "--from = -1 is outside (0, inf)",
        ),
        (
            args(
                &[
                    "sweep", "lambda-e", "--rf-bar", "100", "--from", "0", "--to", "1", "--out",
                    csv,
                ],
                &[],
            ),
            "--from = 0 is outside",
        ),
        (
            args(
                &[
                    "sweep", "lambda-e", "--rf-bar", "100", "--from", "-inf", "--to", "1", "--out",
                    csv,
                ],
                &[],
            ),
            "--from = -inf",
        ),
        (
            args(
                &[
                    "sweep", "lambda-e", "--rf-bar", "100", "--from", "0.1", "--to", "inf",
                    "--out", csv,
                ],
                &[],
            ),
            "--to = inf is outside (0, inf)",
        ),
        (
            args(
                &[
                    "sweep", "lambda-e", "--rf-bar", "100", "--from", "0.1", "--to", "1e7",
                    "--out", csv,
                ],
                &[],
            ),
            "--to = 10000000 is outside [1e-4, 1e4]",
        ),
        (
            sweep(&["--points", "1", "--out", csv]),
            "--points = 1 is outside [2, 100000]",
        ),
        (
            sweep(&["--points", "1000000000000", "--out", csv]),
            "points = 1000000000000 is outside [2, 100000]",
        ),
        (
            sweep(&["--points", "-3", "--out", csv]),
            "for '--points <POINTS>'",
        ),
        (
            sweep(&["--jobs", "0", "--out", csv]),
            "--jobs = 0 is outside [1, inf)",
        ),
        (
            vec![
                "sweep", "lambda-q", "--from", "0.1", "--to", "1", "--rf-bar", "100", "--out", csv,
            ],
            "invalid value 'lambda-q'",
        ),
        (sweep(&[]), "--out <OUT>"),
        // Laws: the flag, the text and the accepted spellings.
        (
            d("pulloff", &["--law", "hertz"]),
            "--law = \"hertz\" is not one of lj-3-9, lj:N,M, morse:RANGE",
        ),
        (
            d("curve", &["--law", "lj:9,3", "--out", csv]),
            "--law = \"lj:9,3\": ",
        ),
        (
            d("bradley", &["--law", "morse:-1"]),
            "--law = \"morse:-1\": range = -1 is outside (0, inf)",
        ),
        // Malformed command lines (clap's message, on one line).
        (
            vec!["pulloff", "--lambda-e", "abc", "--rf-bar", "100"],
            "invalid value 'abc' for '--lambda-e",
        ),
        (vec!["pulloff", "--lambda-e"], "'--lambda-e <LAMBDA_E>'"),
        (vec!["frobnicate"], "unrecognized subcommand 'frobnicate'"),
        (vec!["reproduce", "fig9"], "invalid value 'fig9'"),
        (
            vec!["reproduce", "fig3", "--jobs", "0"],
            "--jobs = 0 is outside [1, inf)",
        ),
        (vec!["run"], "<FILE>"),
        // Outputs that cannot be written, found before any solve.
        (
            sweep(&["--out", "/proc/x.csv"]),
            "--out = \"/proc/x.csv\" cannot be written",
        ),
        (sweep(&["--out", folder]), "it is a folder"),
        (sweep(&["--out", missing]), "does not exist"),
        (
            d("curve", &["--out", "/proc/x.csv"]),
            "--out = \"/proc/x.csv\" cannot be written",
        ),
        (d("curve", &["--out", folder]), "it is a folder"),
        (macro_(&["--out", missing]), "--out = "),
        (
            macro_(&["--out", "/proc/x.csv"]),
            "--out = \"/proc/x.csv\" cannot be written",
        ),
        (
            vec!["reproduce", "fig5", "--out", file],
            "it is a file, not a folder",
        ),
        (
            vec!["reproduce", "fig5", "--out", "/proc/tabor-cannot-create"],
            "--out = \"/proc/tabor-cannot-create\" cannot be written",
        ),
    ];
    assert_all_rejected(cases);
    assert_eq!(
        crate::common::files(&dir),
        ["file"],
        "no output or temporary left behind"
    );
}
