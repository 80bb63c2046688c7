//! `tabor infer`: the graphene example's force inverts back to its γ with
//! the JSON keys the README promises, uncertainties in every spelling give
//! one σ, a batch writes one row per measurement and keeps an existing
//! output when interrupted, and bad input (a force out of reach, a
//! negative force, inconsistent units, an empty CSV, a CSV missing a
//! column) exits 2 with one line saying what is wrong.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::{assert_all_rejected, leak, scratch, tabor, write};

const KNOWN: [&str; 8] = [
    "--et", "340", "--rs", "400e-9", "--rf", "2e-6", "--z0", "1e-9",
];

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = tabor(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn infer(extra: &[&'static str]) -> Vec<&'static str> {
    let mut v = vec!["infer"];
    v.extend(KNOWN);
    v.extend(extra);
    v
}

#[test]
fn the_example_force_inverts_to_its_gamma() {
    let forward = json(&[
        "pulloff", "--et", "340", "--gamma", "0.2125", "--rs", "400e-9", "--rf", "2e-6", "--z0",
        "1e-9", "--json",
    ]);
    let force = leak(forward["pull_off_force_N"].as_f64().unwrap().to_string());
    let r = json(&infer(&["--force", force, "--json"]));
    for key in [
        "gamma",
        "gamma_sigma",
        "gamma_error",
        "gamma_dmt",
        "gamma_jkr",
        "lambda",
        "F_c",
    ] {
        assert!(r[key].is_number(), "{key} missing in {r}");
    }
    let gamma = r["gamma"].as_f64().unwrap();
    assert!((gamma / 0.2125 - 1.0).abs() < 1e-8, "{gamma}");
    // The classical formulas bracket it here (F_c = 1.047): JKR-type close, DMT half.
    let f = force.parse::<f64>().unwrap();
    assert_eq!(
        r["gamma_jkr"].as_f64().unwrap(),
        f / (std::f64::consts::PI * 400e-9)
    );
    assert_eq!(r["gamma_sigma"].as_f64().unwrap(), 0.0);
    assert!((r["F_c"].as_f64().unwrap() - forward["F_c"].as_f64().unwrap()).abs() < 1e-8);
}

#[test]
fn the_human_table_shows_a_small_gamma_to_ten_digits() {
    // A piconewton force: γ ≈ 4e-7 J/m², which nine decimals showed as 0.000000412.
    let r = json(&infer(&["--force", "1e-12", "--json"]));
    let (code, out, err) = tabor(&infer(&["--force", "1e-12"]));
    assert_eq!(code, 0, "{err}");
    let line = out
        .lines()
        .find(|l| l.trim_start().starts_with("gamma "))
        .unwrap();
    let shown: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    let gamma = r["gamma"].as_f64().unwrap();
    assert!((shown / gamma - 1.0).abs() < 1e-9, "{line} against {gamma}");
}

#[test]
fn uncertainties_in_every_spelling_agree() {
    let sigma = |et: &'static str, force: &'static str| {
        let mut args = vec![
            "infer", "--et", et, "--rs", "400 nm", "--rf", "2e-6", "--z0", "1e-9",
        ];
        args.extend(["--force", force, "--json"]);
        json(&args)["gamma_sigma"].as_f64().unwrap()
    };
    let a = sigma("340 ± 17", "279.6 nN");
    let b = sigma("340+-5%", "279.6e-9");
    let c = sigma("340 +- 17 N/m", "2.796e-7 N");
    assert!(a > 0.0);
    assert!(
        (a / b - 1.0).abs() < 1e-9 && (a / c - 1.0).abs() < 1e-9,
        "{a} {b} {c}"
    );
}

#[test]
fn bad_input_exits_2_naming_what_is_wrong() {
    let dir = scratch("infer-bad");
    let empty = leak(write(&dir, "empty.csv", ""));
    let header_only = leak(write(
        &dir,
        "header.csv",
        "Fout_nN,Et_N_per_m,Rs_nm,Rf_nm\n",
    ));
    let no_rs = leak(write(
        &dir,
        "no_rs.csv",
        "Fout_nN,Et_N_per_m,Rf_nm\n-10,680,1769\n",
    ));
    let no_force = leak(write(
        &dir,
        "no_force.csv",
        "Et_N_per_m,Rs_nm,Rf_nm\n680,37.8,1769\n",
    ));
    let bad_unit = leak(write(
        &dir,
        "unit.csv",
        "Fout_nN,Et_N_per_m,Rs_furlong,Rf_nm\n-10,680,1,1769\n",
    ));
    let pushing = leak(write(
        &dir,
        "push.csv",
        "Fout_nN,Et_N_per_m,Rs_nm,Rf_nm\n10,680,37.8,1769\n",
    ));
    let toml = leak(write(
        &dir,
        "f.toml",
        "force = \"279.6 N/m\"\net = \"340 N/m\"\nrs = \"400 nm\"\nrf = \"2 um\"\nz0 = \"1 nm\"\n",
    ));
    let out = leak(dir.join("o.csv").display().to_string());
    let batch = |file: &'static str| vec!["infer", "--batch", file, "--z0", "1e-9", "--out", out];
    assert_all_rejected([
        (infer(&["--force", "1e-20"]), "--force = 1e-20 is outside the forces the model reaches for these inputs, [5.33"),
        (infer(&["--force", "1"]), "--force = 1 is outside the forces the model reaches for these inputs, (0, 5.3407e-1] N"),
        // Only one pull-off computed: the range is open on the other side.
        (
            vec!["infer", "--force", "1e-20", "--et", "50", "--rs", "1e-6", "--rf", "10e-6", "--z0", "0.3e-9"],
            "the forces the model reaches for these inputs, 2.8237e-19 N and more (the search ended at gamma = ",
        ),
        // Pull-offs that fail towards the force end the search there (28 s:
        // each failed start takes its 1000 homotopy steps).
        (
            vec!["infer", "--force", "1 mN", "--et", "50", "--rs", "1e-6", "--rf", "10e-6", "--z0", "0.3e-9"],
            "beyond it: the pull-off failed there: the start stalled",
        ),
        (infer(&["--force", "-1e-9"]), "--force = -1e-9 is outside (0, inf)"),
        (infer(&["--force", "279.6 N/m"]), "--force = \"279.6 N/m\": unknown unit `N/m`"),
        (infer(&["--force", "2e-7", "--gamma", "0.2"]), "--gamma and --unknown = gamma cannot be combined"),
        (infer(&["--force", "2e-7 ± x"]), "`x` is not a number"),
        (vec!["infer", "--force", "2e-7", "--et", "340", "--rf", "2e-6", "--z0", "1e-9"], "--rs is required"),
        (batch(empty), "the file is empty"),
        (batch(header_only), "no measurements"),
        (batch(no_rs), "no column for rs"),
        (batch(no_force), "no force column"),
        (batch(bad_unit), "column `Rs_furlong`: unknown unit `furlong`"),
        (batch(pushing), "Fout must be negative (pulling)"),
        (vec!["run", toml], "force = \"279.6 N/m\": unknown unit `N/m`"),
    ]);
    assert!(!dir.join("o.csv").exists());
}

/// The first rows of the Yu et al. file.
fn yu(rows: usize) -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/reference/fig8b_experiments_Yu.csv"
    ))
    .unwrap();
    text.lines().take(rows + 1).collect::<Vec<_>>().join("\n") + "\n"
}

#[test]
fn a_batch_writes_rows_and_an_interrupted_one_keeps_them() {
    let dir = scratch("infer-batch");
    let input = write(&dir, "yu.csv", &yu(4));
    let out = dir.join("g.csv");
    let r = json(&[
        "infer",
        "--batch",
        &input,
        "--z0",
        "1 nm",
        "--out",
        &out.display().to_string(),
        "--json",
    ]);
    assert_eq!(r["rows"], 4);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with("index,group,force_N,gamma,gamma_error,gamma_dmt"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 5);
    assert!(r["groups"][0]["assumed"].as_f64().unwrap() == 0.049);

    // Interrupted: the rows done replace the old file, which is never truncated first.
    let many = write(&dir, "many.csv", &yu(400));
    std::fs::write(&out, "an earlier result\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_tabor"))
        .args(["infer", "--batch", &many, "--z0", "1e-9", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let partial_rows = || {
        std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".partial"))
            .map(|e| std::fs::read_to_string(e.path()).map_or(0, |t| t.lines().count()))
            .max()
            .unwrap_or(0)
    };
    while partial_rows() < 3 {
        assert!(started.elapsed() < Duration::from_secs(60), "no rows");
        assert_eq!(
            std::fs::read_to_string(&out).unwrap(),
            "an earlier result\n"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let kept = std::fs::read_to_string(&out).unwrap();
    let lines = kept.lines().count();
    assert!((3..401).contains(&lines), "{lines} lines");
    assert!(kept.starts_with("index,group"));
}
