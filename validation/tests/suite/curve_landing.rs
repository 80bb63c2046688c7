//! `tabor curve` ends exactly on `--h-max` when that bound ended it, and
//! says why a branch ended (λ_E = 1, 𝓡_f = 100: a disc branch retracted
//! from the pressed-in start).

use crate::common::{scratch, tabor};
use approx::assert_abs_diff_eq;
use tabor_models::app::{Cancel, Curve, Ended, Input};
use tabor_models::tabor::Dimensionless;

fn input() -> Input {
    Input::from_dimensionless(Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    })
    .unwrap()
}

/// The curve of [`input`] up to `h_max`, neither cancelled nor watched.
fn curve(h_max: Option<f64>) -> Curve {
    tabor_models::app::curve(&input(), h_max, &Cancel::new(), &mut |_| ()).unwrap()
}

/// The value at `x` of the polynomial through `points`.
fn lagrange(points: &[(f64, f64)], x: f64) -> f64 {
    points
        .iter()
        .enumerate()
        .map(|(i, &(xi, yi))| {
            points
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .fold(yi, |acc, (_, &(xj, _))| acc * (x - xj) / (xi - xj))
        })
        .sum()
}

/// The curve to `h_max` ends there, on a stable point whose force is the
/// original branch's (traced without the bound) interpolated to `h_max`:
/// the interpolants through 2, 4 and 5 neighbours close in on it.
fn check_landing(h_max: f64, whole: &Curve) {
    let landed = curve(Some(h_max));
    assert_eq!(landed.ended, Ended::ReachedHMax);
    let last = *landed.points.last().unwrap();
    assert_abs_diff_eq!(last.h, h_max, epsilon = 1e-12);
    assert!(last.stable);
    let n = landed.points.len();
    // Every point before the landing is the original branch's.
    for (a, b) in landed.points[..n - 1].iter().zip(&whole.points) {
        assert_eq!((a.h, a.f), (b.h, b.f));
    }
    let near: Vec<(f64, f64)> = whole.points.iter().map(|p| (p.h, p.f)).collect();
    let beyond = near.iter().position(|&(h, _)| h > h_max).unwrap();
    assert_eq!(
        beyond,
        n - 1,
        "the landing replaces the step past the bound"
    );
    // The landed force is a solve at h_max; the branch's cubic through the
    // four nearest points matches it within the cubic's own error, estimated
    // by the next term (the quartic through one point more), and is no
    // coincidence: the linear interpolant is further off (F is convex).
    let first = beyond.max(2) - 2;
    let cubic = lagrange(&near[first..first + 4], h_max);
    let quartic = lagrange(&near[first..first + 5], h_max);
    let linear = lagrange(&near[beyond - 1..=beyond], h_max);
    assert!(
        (last.f - cubic).abs() <= 2.0 * (quartic - cubic).abs(),
        "landed {} against the cubic {cubic} (quartic {quartic})",
        last.f
    );
    assert!((last.f - quartic).abs() < (last.f - cubic).abs());
    assert!((last.f - linear).abs() > (last.f - cubic).abs());
}

#[test]
fn lands_on_h_max() {
    let whole = curve(None);
    assert_eq!(whole.ended, Ended::DefaultEnd);
    check_landing(0.0, &whole);
    check_landing(20.0, &whole);
}

#[test]
fn reason_in_json_and_words() {
    let dir = scratch("curve-landing");
    let out = dir.join("c.csv");
    let out = out.to_str().unwrap();
    let base = ["curve", "--lambda-e", "1", "--rf-bar", "100", "--out", out];
    let (code, stdout, _) = tabor(&[&base[..], &["--h-max", "0", "--json"]].concat());
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(json["ended"], "reached_h_max");
    assert_abs_diff_eq!(json["h_last"].as_f64().unwrap(), 0.0, epsilon = 1e-12);
    let (code, stdout, _) = tabor(&[&base[..], &["--h-max", "20"]].concat());
    assert_eq!(code, 0);
    assert!(stdout.contains("ended: reached H = 20"), "{stdout}");
}

/// A bound the step limit does not reach is a failure (exit 1) saying how
/// far the branch got, and the CSV keeps every point computed.
#[test]
fn step_limit_short_of_h_max_fails_and_keeps_the_csv() {
    let dir = scratch("curve-step-limit");
    let out = dir.join("c.csv");
    let args = [
        "curve",
        "--lambda-e",
        "1",
        "--rf-bar",
        "100",
        "--h-max",
        "1e308",
    ];
    let (code, stdout, stderr) = tabor(&[&args[..], &["--out", out.to_str().unwrap()]].concat());
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stdout.contains("ended: step limit (5000 steps)"),
        "{stdout}"
    );
    assert!(stderr.contains("short of --h-max = 1e308"), "{stderr}");
    let rows = std::fs::read_to_string(&out).unwrap().lines().count();
    // The header, the 5001 traced points and the located folds and maxima
    // among them (a handful: the branch turns at most a few times).
    assert!((5002..5002 + 10).contains(&rows), "{rows} rows");
}
