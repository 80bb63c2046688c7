//! Running the `tabor` binary from the tests.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Exit code, stdout and stderr of `tabor args`.
pub fn tabor(args: &[&str]) -> (i32, String, String) {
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

/// Why `tabor args` is not rejected as bad input with one stderr line
/// containing `message` (exit 2, no panic), if it is not.
pub fn rejection_failure(args: &[&str], message: &str) -> Option<String> {
    let (code, _, err) = tabor(args);
    let one_line = err.trim_end().lines().count() == 1;
    let ok = code == 2 && one_line && err.contains(message) && !err.contains("panicked");
    (!ok).then(|| {
        format!(
            "{args:?}: exit {code}, expected `{message}` in `{}`",
            err.trim_end()
        )
    })
}

/// `tabor args` exits 2 with one stderr line containing `message`, and
/// does not panic.
pub fn assert_rejected(args: &[&str], message: &str) {
    if let Some(failure) = rejection_failure(args, message) {
        panic!("{failure}");
    }
}

/// Every case rejected as [`rejection_failure`] checks, or the list of those that are not.
pub fn assert_all_rejected<'a>(cases: impl IntoIterator<Item = (Vec<&'a str>, &'a str)>) {
    let failures: Vec<String> = cases
        .into_iter()
        .filter_map(|(args, message)| rejection_failure(&args, message))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A `&'static str` for tables of arguments.
pub fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// A fresh, empty folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tabor-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Write `text` to `dir/name` and return the path as a string.
pub fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// Names of the files in `dir`.
pub fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
