//! Physical validity of SI pull-offs: slope, strain and contact radius in
//! physical units, with warnings beyond the model's approximations.

use crate::common::tabor;
use approx::assert_relative_eq;
use tabor_framework::prelude::*;
use tabor_models::app::{graphene_example, pull_off, Input};
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::SiInput;
use tabor_models::traction::Lj39;

/// Graphene over the example's hole with pretension `t_pre` and pressure `p`.
fn graphene(t_pre: f64, p: f64) -> SiInput {
    SiInput {
        t_pre,
        p,
        ..graphene_example()
    }
}

/// `dy/dx` at `x` of the parabola through three points.
fn parabola_slope(p: &[(f64, f64)], x: f64) -> f64 {
    let [(x0, y0), (x1, y1), (x2, y2)] = [p[0], p[1], p[2]];
    y0 * (2.0 * x - x1 - x2) / ((x0 - x1) * (x0 - x2))
        + y1 * (2.0 * x - x0 - x2) / ((x1 - x0) * (x1 - x2))
        + y2 * (2.0 * x - x0 - x1) / ((x2 - x0) * (x2 - x1))
}

/// The largest |dW/dR| of the pull-off's profile by second-order finite
/// differences (the parabola through each node and its neighbours, one-sided
/// at the ends: the disc's bulge is steepest at the clamp), times
/// √(z0/R_s): the physical slope.
fn profile_slope(si: &SiInput) -> f64 {
    let input = Input::from_si(*si).unwrap();
    let (_, pull) = pull_off(&input).unwrap();
    let problem = MicroProblem::rescaled(
        Lj39,
        &input.dimensionless,
        DEFAULT_SPACING,
        Scheme::Collocation,
    )
    .unwrap();
    let profile = problem.problem.model().inner.profile(&pull.solution);
    let n = profile.len();
    let slope = (0..n)
        .map(|i| {
            let from = i.saturating_sub(1).min(n - 3);
            parabola_slope(&profile[from..from + 3], profile[i].0).abs()
        })
        .fold(0.0, f64::max);
    slope * (si.z0 / si.rs).sqrt()
}

#[test]
fn the_graphene_example_is_inside_the_model() {
    let si = graphene_example();
    let (report, _) = pull_off(&Input::from_si(si).unwrap()).unwrap();
    let slope = report.max_slope.unwrap();
    assert!(slope < 0.3, "{slope}");
    assert!(report.max_strain.unwrap() < 0.05);
    assert!(report.contact_over_rs.unwrap() < 0.3);
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    // The rescaled slope W' is the profile's dW/dR (split geometry).
    assert_relative_eq!(slope, profile_slope(&si), max_relative = 1e-2);
}

/// A strong pressure bulges the membrane 0.5 µm over a 2 µm hole: slopes
/// near 0.6 rad at the clamp, reported and warned about on stderr and in JSON.
#[test]
fn a_strong_bulge_warns_about_its_slope() {
    let si = graphene(0.0, 1e7);
    let (report, _) = pull_off(&Input::from_si(si).unwrap()).unwrap();
    let slope = report.max_slope.unwrap();
    assert!(slope > 0.5, "{slope}");
    assert!(report.warnings.iter().any(|w| w.contains("slope")));
    // On the disc geometry, too.
    assert_relative_eq!(slope, profile_slope(&si), max_relative = 1e-2);
    let args = [
        "pulloff", "--et", "340", "--gamma", "0.2125", "--rs", "4e-7", "--rf", "2e-6", "--z0",
        "1e-9", "--p", "1e7",
    ];
    let (code, stdout, stderr) = tabor(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 0, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_relative_eq!(json["max_slope"].as_f64().unwrap(), slope);
    let warnings = json["warnings"].as_array().unwrap();
    assert_eq!(warnings.len(), report.warnings.len());
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), warnings.len(), "{stderr}");
    assert!(lines.iter().all(|l| l.starts_with("warning: ")));
}

/// Under a large pretension and weak adhesion the membrane is stretched
/// almost uniformly, `N → T_ψ`: the strain is the equibiaxial
/// `(1 − ν) T_pre/Et` (0.2456 for 100 N/m), which checks the rescaling of N.
#[test]
fn pretension_strain_is_the_equibiaxial_one() {
    let si = graphene(100.0, 0.0);
    let (report, _) = pull_off(&Input::from_si(si).unwrap()).unwrap();
    let expected = (1.0 - si.nu) * si.t_pre / si.et;
    assert_relative_eq!(report.max_strain.unwrap(), expected, max_relative = 1e-3);
    assert!(report.warnings.iter().any(|w| w.contains("strain")));
}

#[test]
fn dimensionless_input_has_no_physical_validity() {
    let (code, stdout, _) = tabor(&["pulloff", "--lambda-e", "1", "--rf-bar", "100", "--json"]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    for key in ["max_slope", "max_strain", "contact_over_rs"] {
        assert!(json[key].is_null(), "{key}: {}", json[key]);
    }
    assert_eq!(json["warnings"], serde_json::json!([]));
}
