//! The study of the combined λ with bending: the micro plate's F_c over
//! (λ_E, λ_T, λ_p, 𝓡_f, D̄) against `λ(c)` = (4.18) with
//! `1/λ_T → 1/λ_T + c/λ_D`, its spread around the membrane's master curve
//! at `c = 1` and at the fitted `c`, and the map over (λ_E, λ_D).

use super::master::{fit_weight, Master, Spread};
use super::points::{Done, Point};

/// The map's λ_E: half decades 10⁻¹ … 10^1.5 (at λ_E = 100 the plate's
/// pull-off does not converge on the shared meshes for D̄ ≲ 10⁴).
pub const MAP_LAMBDA_E: [f64; 6] = [0.1, 0.316_227_8, 1.0, 3.162_278, 10.0, 31.622_78];

/// The map's λ_D: half decades 10⁻² … 10⁴ (increasing).
pub fn map_lambda_d() -> Vec<f64> {
    (0..=12)
        .map(|k| 10f64.powf(-2.0 + 0.5 * k as f64))
        .collect()
}

/// The plate with λ_E and λ_D (D̄ = λ_E²/λ_D).
fn plate(lambda_e: f64, lambda_t: f64, rf_bar: f64, lambda_d: f64) -> Point {
    Point::new(
        lambda_e,
        lambda_t,
        rf_bar,
        Some(lambda_e * lambda_e / lambda_d),
    )
}

/// The map (𝓡_f = 100, no pretension), row by row in λ_D.
pub fn map_points() -> Vec<Point> {
    map_lambda_d()
        .into_iter()
        .flat_map(|ld| MAP_LAMBDA_E.map(|le| plate(le, f64::INFINITY, 100.0, ld)))
        .collect()
}

/// The combinations beyond the map: pretension, other 𝓡_f, pressure;
/// each with its membrane (the paper's own spread on λ, the baseline).
pub fn combination_points() -> Vec<Point> {
    let mut points = Vec::new();
    for le in [0.3, 3.0, 30.0] {
        for lt in [0.3, 3.0] {
            for rf in [30.0, 300.0] {
                points.push(Point::new(le, lt, rf, None));
                for ld in [0.1, 1.0, 10.0, 100.0] {
                    points.push(plate(le, lt, rf, ld));
                }
            }
        }
    }
    for le in [1.0, 10.0] {
        let pressed = |bending| Point {
            input: tabor_models::tabor::Dimensionless {
                lambda_p: 1.0,
                ..Point::new(le, f64::INFINITY, 100.0, None).input
            },
            bending,
        };
        points.push(pressed(None));
        for ld in [0.1, 1.0, 10.0, 100.0] {
            points.push(pressed(Some(le * le / ld)));
        }
    }
    points
}

/// What the study found.
pub struct Collapse {
    /// The membranes of the combinations on λ (4.18): the paper's spread.
    pub membranes: Spread,
    /// The plates on λ(1).
    pub derived: Spread,
    /// The fitted weight and the plates' spread on λ(c).
    pub fitted: (f64, Spread),
    /// The plates' spread on the membrane's λ (bending ignored).
    pub ignored: Spread,
}

/// `(λ(c), F_c)` of the computed plates.
pub fn on_lambda(plates: &[&Done], c: f64) -> Vec<(f64, f64)> {
    plates
        .iter()
        .filter_map(|d| d.f_c().map(|f| (d.point.lambdas().lambda(c), f)))
        .collect()
}

/// The spreads of `done` (map and combinations) around `master`.
pub fn collapse(master: &Master, done: &[Done]) -> Collapse {
    let computed = |plates: bool| {
        done.iter()
            .filter(|d| d.point.bending.is_some() == plates && d.f_c().is_some())
            .collect::<Vec<_>>()
    };
    let (plates, membranes) = (computed(true), computed(false));
    let membrane_points: Vec<(f64, f64)> = membranes
        .iter()
        .filter_map(|d| d.f_c().map(|f| (d.point.input.lambda(), f)))
        .collect();
    let ignored: Vec<(f64, f64)> = plates
        .iter()
        .filter_map(|d| d.f_c().map(|f| (d.point.lambdas().membrane_lambda(), f)))
        .collect();
    let fitted = fit_weight(
        master,
        plates.len(),
        |i, c| plates[i].point.lambdas().lambda(c),
        |i| plates[i].f_c().unwrap_or(f64::NAN),
    );
    Collapse {
        membranes: master.spread(&membrane_points),
        derived: master.spread(&on_lambda(&plates, 1.0)),
        fitted,
        ignored: master.spread(&ignored),
    }
}

/// A row of the map: λ_E and `(λ_D, F_c)` in increasing λ_D.
pub fn map_rows(done: &[Done]) -> Vec<(f64, Vec<(f64, f64)>)> {
    MAP_LAMBDA_E
        .iter()
        .map(|&le| {
            let row = done
                .iter()
                .filter(|d| d.point.input.lambda_e == le && d.point.input.rf_bar == 100.0)
                .filter(|d| d.point.input.lambda_t.is_infinite())
                .filter(|d| d.point.input.lambda_p.is_infinite())
                .filter_map(|d| d.f_c().map(|f| (d.point.lambdas().lambda_d, f)))
                .collect();
            (le, row)
        })
        .collect()
}

/// The largest λ_D of a row where bending changes F_c by `fraction` of
/// the membrane's `f_m` (interpolated in log λ_D from above; `None` if no
/// point of the row reaches it, `Some(∞)` if even its largest λ_D does).
pub fn where_bending_matters(row: &[(f64, f64)], f_m: f64, fraction: f64) -> Option<f64> {
    let excess = |f: f64| (f / f_m - 1.0).abs() - fraction;
    let k = row.iter().rposition(|p| excess(p.1) >= 0.0)?;
    if k + 1 == row.len() {
        return Some(f64::INFINITY);
    }
    let (a, b) = (row[k], row[k + 1]);
    let (ea, eb) = (excess(a.1), excess(b.1));
    let t = ea / (ea - eb);
    Some((a.0.ln() + t * (b.0.ln() - a.0.ln())).exp())
}
