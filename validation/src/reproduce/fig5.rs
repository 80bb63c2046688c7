//! Fig 5: the membrane at the pull-off point for λ_E = 1, 10, 100
//! (𝓡_f = 100), in the paper's dimensional example (R_f = 2000 nm,
//! R_s = 400 nm, Et = 340 N/m, z0 = 1 nm, so a_* = 20 nm and r = 20 R nm,
//! w = W nm, g = G nm), against the authors' stored pull-off states.
//!
//! Tolerances, from their uniform dR = 0.0167 and 0.01 H grid:
//! * H at pull-off: 1e-3 of H_c. Their H is a 0.01 grid value, and their
//!   F sits ~2e-4 high (n = 6000) on a peak so flat that F stays within
//!   2e-4 of F_c over ±0.07 (λ_E = 1), ±0.45 (10) and several units (100)
//!   of H (parabola fitted to their Fig 4c curves): the location of the
//!   maximum is known to no better than that;
//! * contact radius (their linear interpolation of G = 3^(1/6)): the
//!   interpolation error O(dR²·G''), and their H offset moves it; 2 %;
//! * U_ad/(πγa²) with the interpolated radius: 2 % (it inherits a²);
//! * gap at the centre: 1e-3 absolute.

use std::path::Path;

use tabor_framework::prelude::Scheme;
use tabor_models::micro::{Geometry, MicroProblem, DEFAULT_SPACING};
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::{Lj39, TractionLaw};

use super::report::Row;
use crate::exit::JobError;
use crate::plot::{line_plot, Axes, Series, Style};
use crate::reference::Table;

/// a_* = √(z0 R_s) in nm for the dimensional example.
const A_STAR_NM: f64 = 20.0;

/// One pull-off state.
pub struct State {
    /// λ_E.
    pub lambda_e: f64,
    /// H at pull-off.
    pub h_c: f64,
    /// Δ at pull-off.
    pub delta_c: f64,
    /// `(R, W, G, U/γ)` from the centre to the edge.
    pub profile: Vec<[f64; 4]>,
    /// Contact radius (G = 3^(1/6)), in units of a_*.
    pub contact: f64,
    /// U_ad/(γ a_*²)/π, i.e. 2∫U R dR.
    pub energy: f64,
}

impl State {
    /// U_ad/(πγa²).
    pub fn energy_ratio(&self) -> f64 {
        self.energy / (self.contact * self.contact)
    }
}

/// Solve the pull-off state at λ_E.
///
/// # Errors
/// [`JobError`] for a failed pull-off.
pub fn state(lambda_e: f64) -> Result<State, JobError> {
    let input = Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let problem = MicroProblem::rescaled(Lj39, &input, DEFAULT_SPACING, Scheme::Collocation)?;
    let pull = problem.pull_off(&mut ())?;
    let delta = pull.delta_c;
    let profile: Vec<[f64; 4]> = problem
        .problem
        .model()
        .inner
        .profile(&pull.solution)
        .into_iter()
        .map(|(r, w)| {
            let g = delta + 0.5 * r * r - w;
            [r, w, g, Lj39.potential(g)]
        })
        .collect();
    // The split geometry's cut is the contact line; on the disc, interpolate.
    let contact = match problem.geometry() {
        Geometry::Split => pull.solution.parameter("contact").unwrap_or(f64::NAN),
        Geometry::Disc => crossing(&profile, Lj39.contact_gap()),
    };
    Ok(State {
        lambda_e,
        h_c: pull.h_c,
        delta_c: delta,
        profile,
        contact,
        energy: pull.solution.output("adhesion_energy").unwrap_or(f64::NAN),
    })
}

/// The first radius where G reaches `level` (linear interpolation).
fn crossing(profile: &[[f64; 4]], level: f64) -> f64 {
    profile
        .windows(2)
        .find(|w| w[0][2] < level && w[1][2] >= level)
        .map(|w| w[0][0] + (level - w[0][2]) / (w[1][2] - w[0][2]) * (w[1][0] - w[0][0]))
        .unwrap_or(f64::NAN)
}

fn row(item: String, ours: f64, theirs: f64, deviation: f64, tolerance: &str, ok: bool) -> Row {
    Row {
        figure: "5".into(),
        item,
        ours,
        theirs,
        deviation,
        tolerance: tolerance.into(),
        pass: ok,
    }
}

/// Report rows against `fig5_summary.csv`.
///
/// # Errors
/// [`JobError::Input`] for unreadable data.
pub fn rows(states: &[State]) -> Result<Vec<Row>, JobError> {
    let t = Table::read("fig5_summary.csv").map_err(JobError::Input)?;
    let c = |n: &str| t.column(n).map_err(JobError::Input);
    let (le, h, rc, ua, gc) = (
        c("lambda_E")?,
        c("H_pulloff")?,
        c("R_contact_interp")?,
        c("Uad_ratio_interp")?,
        c("G_center")?,
    );
    let mut rows = Vec::new();
    for s in states {
        let Some(k) = le.iter().position(|&l| (l - s.lambda_e).abs() < 1e-9) else {
            continue;
        };
        let name = |q: &str| format!("lambda_E = {}: {q}", s.lambda_e);
        let dh = (s.h_c / h[k] - 1.0).abs();
        rows.push(row(
            name("H at pull-off"),
            s.h_c,
            h[k],
            dh,
            "1e-3 relative",
            dh <= 1e-3,
        ));
        let dr = (s.contact / rc[k] - 1.0).abs();
        rows.push(row(
            name("contact radius a/a_*"),
            s.contact,
            rc[k],
            dr,
            "2e-2 relative",
            dr <= 2e-2,
        ));
        let du = (s.energy_ratio() / ua[k] - 1.0).abs();
        rows.push(row(
            name("U_ad/(pi gamma a^2)"),
            s.energy_ratio(),
            ua[k],
            du,
            "2e-2 relative",
            du <= 2e-2,
        ));
        let g0 = s.profile[0][2];
        let dg = (g0 - gc[k]).abs();
        rows.push(row(
            name("gap at the centre G(0)"),
            g0,
            gc[k],
            dg,
            "1e-3 absolute",
            dg <= 1e-3,
        ));
    }
    Ok(rows)
}

/// One CSV row of the pull-off profiles (lengths in nm of the dimensional example).
#[derive(serde::Serialize)]
struct ProfileRow {
    #[serde(rename = "lambda_E")]
    lambda_e: f64,
    #[serde(rename = "R")]
    r: f64,
    r_nm: f64,
    #[serde(rename = "W_nm")]
    w_nm: f64,
    #[serde(rename = "G_nm")]
    g_nm: f64,
    #[serde(rename = "ULJ_over_gamma")]
    u_over_gamma: f64,
}

/// Write the profiles (CSV) and the four panels (SVG).
///
/// # Errors
/// [`JobError`] for unreadable reference data or unwritable output.
pub fn write(dir: &Path, states: &[State]) -> Result<(), JobError> {
    let rows = states.iter().flat_map(|s| {
        s.profile.iter().map(|p| ProfileRow {
            lambda_e: s.lambda_e,
            r: p[0],
            r_nm: p[0] * A_STAR_NM,
            w_nm: p[1],
            g_nm: p[2],
            u_over_gamma: p[3],
        })
    });
    crate::output::write_csv(&dir.join("fig5_tabor_pulloff_profiles.csv"), rows)?;
    draw_profiles(dir, &profile_series(states)?)?;
    energy_panel(dir, states)
}

/// The series of panels a–c (membrane and sphere, gap, potential): ours
/// near the contact, the authors' stored states as markers.
///
/// # Errors
/// [`JobError::Input`] for unreadable reference data.
fn profile_series(states: &[State]) -> Result<[Vec<Series>; 3], JobError> {
    let theirs = Table::read("fig5_pulloff_profiles_Rf_100.csv").map_err(JobError::Input)?;
    let r_nm = theirs.column("r_nm").map_err(JobError::Input)?;
    let mut panels: [Vec<Series>; 3] = Default::default();
    for (color, s) in states.iter().enumerate() {
        let tag = format!("lamE{}", s.lambda_e);
        let near = |p: &&[f64; 4]| p[0] <= 2.5 * s.contact.max(1.0);
        let ours = |j: usize| {
            vec![s
                .profile
                .iter()
                .filter(near)
                .map(|p| (p[0] * A_STAR_NM, p[j]))
                .collect()]
        };
        let authors = |name: &str| -> Result<Series, JobError> {
            let v = theirs
                .column(&format!("{name}_{tag}"))
                .map_err(JobError::Input)?;
            let limit = 2.5 * s.contact.max(1.0) * A_STAR_NM;
            Ok(Series {
                label: "authors".into(),
                segments: vec![r_nm
                    .iter()
                    .zip(&v)
                    .filter(|(r, _)| **r <= limit)
                    .step_by(15)
                    .map(|(&r, &y)| (r, y))
                    .collect()],
                style: Style::Markers,
                color,
            })
        };
        let label = format!("λ_E = {}", s.lambda_e);
        panels[0].push(Series {
            label: label.clone(),
            segments: ours(1),
            style: Style::Line,
            color,
        });
        // The sphere, bottom at Δ: z = Δ + R²/2 (in nm).
        panels[0].push(Series {
            label: "sphere".into(),
            segments: vec![s
                .profile
                .iter()
                .filter(near)
                .map(|p| (p[0] * A_STAR_NM, s.delta_c + 0.5 * p[0] * p[0]))
                .collect()],
            style: Style::Dashed,
            color,
        });
        panels[0].push(authors("W")?);
        panels[1].push(Series {
            label: label.clone(),
            segments: ours(2),
            style: Style::Line,
            color,
        });
        panels[1].push(authors("G")?);
        panels[2].push(Series {
            label,
            segments: ours(3),
            style: Style::Line,
            color,
        });
        panels[2].push(authors("ULJ_over_gamma")?);
    }
    Ok(panels)
}

/// Draw panels a–c.
///
/// # Errors
/// [`JobError::Output`].
fn draw_profiles(dir: &Path, panels: &[Vec<Series>; 3]) -> Result<(), JobError> {
    let specs = [
        (
            "fig5a_profiles.svg",
            "Fig 5a: membrane and sphere at pull-off",
            "w (nm)",
            vec![],
        ),
        (
            "fig5b_gap.svg",
            "Fig 5b: gap near the centre (contact line at g = 3^(1/6) z0)",
            "g (nm)",
            vec![(Lj39.contact_gap(), "g = 3^(1/6) z0")],
        ),
        (
            "fig5c_potential.svg",
            "Fig 5c: U_LJ / gamma",
            "U_LJ / gamma",
            vec![(Lj39.potential(Lj39.contact_gap()), "contact line 0.8475")],
        ),
    ];
    for ((name, title, y, levels), series) in specs.into_iter().zip(panels) {
        line_plot(
            &dir.join(name),
            &Axes {
                title,
                x_label: "r (nm)",
                y_label: y,
                x_log: false,
                ..Default::default()
            },
            series,
            &levels,
        )
        .map_err(JobError::Output)?;
    }
    Ok(())
}

/// Panel d: U_ad/(πγa²) against λ_E, ours and the authors'.
///
/// # Errors
/// [`JobError`] for unreadable reference data or unwritable output.
fn energy_panel(dir: &Path, states: &[State]) -> Result<(), JobError> {
    let t = Table::read("fig5_summary.csv").map_err(JobError::Input)?;
    let (le, ua) = (
        t.column("lambda_E").map_err(JobError::Input)?,
        t.column("Uad_ratio_interp").map_err(JobError::Input)?,
    );
    let d = vec![
        Series {
            label: "tabor".into(),
            segments: vec![states
                .iter()
                .map(|s| (s.lambda_e, s.energy_ratio()))
                .collect()],
            style: Style::Line,
            color: 0,
        },
        Series {
            label: "authors (interpolated a)".into(),
            segments: vec![le.into_iter().zip(ua).collect()],
            style: Style::Markers,
            color: 1,
        },
    ];
    line_plot(
        &dir.join("fig5d_adhesion_energy.svg"),
        &Axes {
            title: "Fig 5d: adhesion energy U_ad / (πγa²) at pull-off",
            x_label: "λ_E",
            y_label: "U_ad / (πγa²)",
            x_log: true,
            ..Default::default()
        },
        &d,
        &[(1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}
