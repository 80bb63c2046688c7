//! Output files and exit codes: an existing file is replaced only by a
//! complete (or interrupted, but non-empty) result, never truncated first;
//! unwritable outputs are refused before solving; Ctrl-C exits 130.

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::{files, scratch, tabor};

fn spawn(args: &[&str], dir: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_tabor"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn interrupt(child: &Child) {
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

/// Wait until `ready` holds (polling), at most 60 s.
fn wait_for(mut ready: impl FnMut() -> bool) {
    let started = Instant::now();
    while !ready() {
        assert!(started.elapsed() < Duration::from_secs(60), "timed out");
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// The rows so far in the sweep's temporary beside `target`, if there is one.
fn partial_lines(dir: &Path) -> usize {
    files(dir)
        .iter()
        .filter(|f| f.ends_with(".partial"))
        .map(|f| std::fs::read_to_string(dir.join(f)).map_or(0, |t| t.lines().count()))
        .max()
        .unwrap_or(0)
}

const PRECIOUS: &str = "an earlier result\n";

#[test]
fn an_interrupted_sweep_exits_130_and_keeps_its_rows() {
    let dir = scratch("out-interrupt");
    std::fs::write(dir.join("s.csv"), PRECIOUS).unwrap();
    // Thousands of close points: far more than are done before the signal.
    let args = [
        "sweep", "lambda-e", "--from", "0.001", "--to", "1", "--points", "5000", "--rf-bar", "100",
        "--jobs", "1", "--out", "s.csv",
    ];
    let child = spawn(&args, &dir);
    // The existing file is untouched while the sweep runs.
    wait_for(|| partial_lines(&dir) >= 3);
    assert_eq!(
        std::fs::read_to_string(dir.join("s.csv")).unwrap(),
        PRECIOUS
    );
    interrupt(&child);
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted after"), "{err}");
    let text = std::fs::read_to_string(dir.join("s.csv")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "lambda_E,lambda,F_c,F_c_error,H_c,warm");
    assert!(
        lines.len() >= 3 && lines.len() < 5001,
        "{} lines",
        lines.len()
    );
    assert_eq!(files(&dir), ["s.csv"], "the temporary is gone");
}

#[test]
fn ctrl_c_during_a_curve_exits_130_and_leaves_the_file() {
    let dir = scratch("out-curve-interrupt");
    std::fs::write(dir.join("c.csv"), PRECIOUS).unwrap();
    // A branch of several seconds (λ_E = 1e4 on 𝓡_f = 1e5).
    let args = [
        "curve",
        "--lambda-e",
        "1e4",
        "--rf-bar",
        "100000",
        "--out",
        "c.csv",
    ];
    let child = spawn(&args, &dir);
    std::thread::sleep(Duration::from_millis(400));
    interrupt(&child);
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130));
    assert_eq!(
        std::fs::read_to_string(dir.join("c.csv")).unwrap(),
        PRECIOUS
    );
    assert_eq!(files(&dir), ["c.csv"]);
}

#[test]
fn a_sweep_failing_before_its_first_row_leaves_the_file() {
    let dir = scratch("out-fail");
    std::fs::write(dir.join("s.csv"), PRECIOUS).unwrap();
    // λ_E = 300 on 𝓡_f = 20: the retraction cannot start (pull-off deeper than its start).
    let (code, _, err) = tabor(&[
        "sweep",
        "lambda-e",
        "--from",
        "300",
        "--to",
        "400",
        "--points",
        "2",
        "--rf-bar",
        "20",
        "--jobs",
        "1",
        "--out",
        &dir.join("s.csv").display().to_string(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("point 1 of the sweep") && err.contains("left as it was"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("s.csv")).unwrap(),
        PRECIOUS
    );
    assert_eq!(files(&dir), ["s.csv"]);
}

#[test]
fn finished_outputs_replace_existing_files_and_leave_no_temporary() {
    let dir = scratch("out-replace");
    for name in ["c.csv", "m.csv", "s.csv"] {
        std::fs::write(dir.join(name), PRECIOUS).unwrap();
    }
    let path = |name: &str| dir.join(name).display().to_string();
    let (c, m, s) = (path("c.csv"), path("m.csv"), path("s.csv"));
    let d = ["--lambda-e", "1", "--rf-bar", "100"];
    let runs: Vec<(Vec<&str>, &str, &str)> = vec![
        (
            [&["curve"][..], &d, &["--out", &c]].concat(),
            "c.csv",
            "H,F,stable",
        ),
        (
            vec![
                "macro",
                "--gamma-bar",
                "0.05",
                "--alpha",
                "0.1",
                "--out",
                &m,
            ],
            "m.csv",
            "A,Delta,F,stable",
        ),
        (
            [
                &[
                    "sweep", "lambda-t", "--from", "1", "--to", "10", "--points", "2",
                ][..],
                &d,
                &["--out", &s],
            ]
            .concat(),
            "s.csv",
            "lambda_T,lambda,F_c,F_c_error,H_c,warm",
        ),
    ];
    for (args, name, header) in runs {
        let (code, _, err) = tabor(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert_eq!(text.lines().next(), Some(header), "{name}");
        let stable = text.lines().skip(1).map(|l| l.rsplit(',').next().unwrap());
        assert!(stable.clone().count() >= 2 && stable.clone().all(|s| s == "0" || s == "1"));
    }
    assert_eq!(files(&dir), ["c.csv", "m.csv", "s.csv"]);
}

/// The check comes before the solve: a branch that takes seconds is
/// refused at once.
#[test]
fn unwritable_outputs_are_refused_before_solving() {
    let dir = scratch("out-early");
    let started = Instant::now();
    let (code, _, err) = tabor(&[
        "curve",
        "--lambda-e",
        "1e4",
        "--rf-bar",
        "100000",
        "--out",
        "/proc/c.csv",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        started.elapsed() < Duration::from_secs(2),
        "{:?}",
        started.elapsed()
    );
    // The built-in example's folder is taken by a file, or its CSV by a folder.
    std::fs::write(dir.join("tabor-out"), "x").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tabor"))
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("tabor-out") && out.stdout.is_empty(), "{err}");
    std::fs::remove_file(dir.join("tabor-out")).unwrap();
    std::fs::create_dir_all(dir.join("tabor-out/graphene_force_displacement.csv")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tabor"))
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("graphene_force_displacement.csv") && err.contains("folder"),
        "{err}"
    );
}

/// The built-in example writes its two files (and nothing else).
#[test]
fn the_main_job_writes_its_files() {
    let dir = scratch("out-main");
    let out = Command::new(env!("CARGO_BIN_EXE_tabor"))
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("pull-off force") && !stdout.contains("NaN"),
        "{stdout}"
    );
    assert_eq!(
        files(&dir.join("tabor-out")),
        [
            "graphene_force_displacement.csv",
            "graphene_force_displacement.svg"
        ]
    );
}
