//! The HTML reports in a real browser (headless Chromium): a small
//! `tabor map`, `tabor infer --batch` on three Yu et al. rows and
//! `tabor reproduce fig3` write `report.html` pages that
//! must load without console messages (they have no scripts, so any
//! message is an error: a malformed inline SVG, a missing resource), hold
//! every figure the run wrote, and render (a screenshot is kept in the
//! target folder, `report_browser/*.png`, to look at).
//!
//! Without Chromium the test is skipped with a message, unless
//! `TABOR_REQUIRE_BROWSER` is set (CI's `.ci/run` installs Chromium and
//! sets it), where its absence fails.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Chromium's path (`$CHROMIUM`, else `chromium` on the PATH), or `None`.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join("chromium"))
            .find(|p| p.is_file())
    })
}

/// Run headless Chromium on `page` with `extra` arguments (the flags this
/// machine's closed network needs, a fresh profile): stdout and stderr.
fn headless(browser: &Path, page: &Path, extra: &[&str], profile: &Path) -> (String, String) {
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium starts");
    (
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Load `page`: no console message, `figures` inline SVGs in the DOM, and
/// a screenshot `shot` that is a real image.
fn check_page(browser: &Path, page: &Path, figures: usize, shot: &Path) {
    let profile = shot.with_extension("profile");
    let (dom, log) = headless(browser, page, &["--dump-dom"], &profile);
    let console: Vec<&str> = log.lines().filter(|l| l.contains("CONSOLE")).collect();
    assert!(
        console.is_empty(),
        "{}: console messages: {console:?}",
        page.display()
    );
    assert!(
        dom.contains("</html>"),
        "{}: no page in the DOM dump: {log}",
        page.display()
    );
    let svgs = dom.matches("<svg").count();
    assert_eq!(
        svgs,
        figures,
        "{}: {svgs} inline SVGs, expected {figures}",
        page.display()
    );
    let size = format!("--screenshot={}", shot.display());
    headless(
        browser,
        page,
        &[&size, "--window-size=1400,2000", "--hide-scrollbars"],
        &profile,
    );
    let png = std::fs::read(shot).expect("a screenshot");
    assert!(
        png.starts_with(b"\x89PNG") && png.len() > 20_000,
        "{}: screenshot of {} bytes",
        shot.display(),
        png.len()
    );
}

/// SVG files written in `dir`.
fn svg_count(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "svg")
        })
        .count()
}

#[test]
fn reports_load_in_a_browser_with_every_figure() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("TABOR_REQUIRE_BROWSER").is_none(),
            "TABOR_REQUIRE_BROWSER is set but chromium was not found (set CHROMIUM or install it)"
        );
        eprintln!("SKIPPED: chromium not found (apt-get install chromium, or set CHROMIUM); CI installs it and sets TABOR_REQUIRE_BROWSER");
        return;
    };
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report_browser");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("map.csv"), dir.join("map.svg"));
    let (code, _, err) = crate::common::tabor(&[
        "map",
        "--x",
        "lambda-e",
        "--x-range",
        "0.01:1",
        "--y",
        "lambda-t",
        "--y-range",
        "0.1:10",
        "--points",
        "4x3",
        "--rf-bar",
        "100",
        "--mark",
        "0.1,1",
        "--out",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    check_page(&browser, &dir.join("map.html"), 1, &dir.join("map.png"));
    let yu = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/reference/fig8b_experiments_Yu.csv"
    ))
    .unwrap();
    let rows: Vec<&str> = yu.lines().take(4).collect();
    let measurements = dir.join("yu.csv");
    std::fs::write(&measurements, rows.join("\n") + "\n").unwrap();
    let (out, html) = (dir.join("gamma.csv"), dir.join("infer.html"));
    let (code, _, err) = crate::common::tabor(&[
        "infer",
        "--batch",
        measurements.to_str().unwrap(),
        "--z0",
        "1e-9",
        "--out",
        out.to_str().unwrap(),
        "--html",
        html.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("<th>γ_DMT</th>"), "{page}");
    check_page(&browser, &html, 1, &dir.join("infer.png"));
    let figures = dir.join("fig3");
    let (code, _, err) =
        crate::common::tabor(&["reproduce", "fig3", "--out", figures.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    check_page(
        &browser,
        &figures.join("report.html"),
        svg_count(&figures),
        &dir.join("fig3.png"),
    );
}
