//! The interpolant against the law it samples, its smoothness at the
//! joins, and the refusals of tables that are not laws.

use num_dual::{Dual2_64, Dual64};

use super::{Columns, Table, TableDefect};
use crate::traction::testing::law_is_consistent;
use crate::traction::{Lj39, TractionLaw};

/// LJ 3–9 at `rows` gaps spaced geometrically over `[from, to]`, each
/// mapped by `row`.
fn lj_rows(
    rows: usize,
    from: f64,
    to: f64,
    row: impl Fn(f64, f64) -> (f64, f64),
) -> Vec<(f64, f64)> {
    let ratio = (to / from).powf(1.0 / (rows - 1) as f64);
    (0..rows)
        .map(|i| {
            let g = from * ratio.powi(i as i32);
            row(g, Lj39.traction(g))
        })
        .collect()
}

#[test]
fn a_dense_lj_table_is_the_law_it_samples() {
    let table = Table::from_rows(
        "lj",
        Columns::Scaled,
        &lj_rows(3000, 0.7, 25.0, |g, t| (g, t)),
    )
    .unwrap();
    let report = law_is_consistent(&table).unwrap();
    let scale = table.normalisation();
    assert!((scale.gap_scale - 1.0).abs() < 1e-10, "{scale:?}");
    assert!((scale.traction_scale - 1.0).abs() < 1e-9, "{scale:?}");
    // Beyond G = 25 the law is G⁻³ up to 25⁻⁶ = 4e-9.
    assert!(
        (table.tail_exponent() - 3.0).abs() < 1e-6,
        "k = {}",
        table.tail_exponent()
    );
    // The maximum sits where the spline's slope, good to O(h³), vanishes.
    approx::assert_relative_eq!(report.contact_gap, Lj39.contact_gap(), max_relative = 1e-8);
    for i in 0..400 {
        let g = 0.75 + 0.1 * i as f64;
        let (t, u) = (table.traction(g), table.potential(g));
        assert!((t - Lj39.traction(g)).abs() < 1e-8, "t({g}) = {t}");
        assert!((u - Lj39.potential(g)).abs() < 1e-8, "U({g}) = {u}");
    }
}

#[test]
fn an_si_table_defines_z0_and_gamma() {
    let (z0, gamma) = (0.3e-9, 0.05);
    let rows = lj_rows(2000, 0.7, 25.0, |g, t| (g * z0, t * gamma / z0));
    let table = Table::from_rows("lj-si", Columns::Physical, &rows).unwrap();
    approx::assert_relative_eq!(table.z0().unwrap(), z0, max_relative = 1e-12);
    approx::assert_relative_eq!(table.gamma().unwrap(), gamma, max_relative = 1e-8);
    for g in [0.8_f64, 1.0, 1.2, 2.0, 10.0, 40.0] {
        assert!(
            (table.traction(g) - Lj39.traction(g)).abs() < 1e-7,
            "G = {g}"
        );
    }
    let scaled = Table::from_rows(
        "lj",
        Columns::Scaled,
        &lj_rows(20, 0.7, 25.0, |g, t| (g, t)),
    );
    assert_eq!(scaled.unwrap().z0(), None);
}

#[test]
fn the_interpolant_is_c2_at_every_join() {
    let rows = lj_rows(40, 0.8, 6.0, |g, t| (g, t));
    let table = Table::from_rows("lj", Columns::Scaled, &rows).unwrap();
    let second = |g: f64| table.traction(Dual2_64::from_re(g).derivative());
    // The first row, an interior row, the last row (the tail's join).
    for g in [rows[0].0, rows[17].0, rows[39].0] {
        let (below, above) = (second(g * (1.0 - 1e-12)), second(g * (1.0 + 1e-12)));
        let size = 1.0 + below.v2.abs();
        assert!((below.re - above.re).abs() < 1e-9 * size, "t at {g}");
        assert!((below.v1 - above.v1).abs() < 1e-9 * size, "t' at {g}");
        assert!((below.v2 - above.v2).abs() < 1e-6 * size, "t'' at {g}");
        // And the potential is the traction's integral there.
        let u = table.potential(Dual64::from_re(g).derivative());
        assert!((u.eps + table.traction(g)).abs() < 1e-12 * size);
    }
}

#[test]
fn tables_that_are_not_laws_are_refused() {
    let good = lj_rows(20, 0.7, 25.0, |g, t| (g, t));
    let with = |i: usize, row: (f64, f64)| {
        let mut rows = good.clone();
        rows[i] = row;
        rows
    };
    let refuse = |rows: &[(f64, f64)]| Table::from_rows("bad", Columns::Scaled, rows).unwrap_err();
    assert!(matches!(
        refuse(&with(5, (good[3].0, good[5].1))),
        TableDefect::NotIncreasing { row: 6, .. }
    ));
    assert!(matches!(
        refuse(&with(2, (good[2].0, f64::NAN))),
        TableDefect::NotFinite {
            row: 3,
            column: "t",
            ..
        }
    ));
    assert!(matches!(
        refuse(&good[..7]),
        TableDefect::TooFewRows { rows: 7, .. }
    ));
    let attractive: Vec<_> = good.iter().map(|&(g, t)| (g, t.abs())).collect();
    assert_eq!(refuse(&attractive), TableDefect::NoZeroCrossing);
    assert!(matches!(
        refuse(&with(15, (good[15].0, -0.01))),
        TableDefect::SecondZeroCrossing { row: 16, .. }
    ));
    // Rising to the last row, below the maximum at 3^(1/6) = 1.2009: none.
    let rising = lj_rows(20, 0.7, 1.15, |g, t| (g, t));
    assert_eq!(refuse(&rising), TableDefect::NoMaximum);
    // A tail falling like G^-1/2 does a diverging work.
    let slow: Vec<_> = good
        .iter()
        .map(|&(g, t)| {
            (
                g,
                if g > 3.0 {
                    Lj39.traction(3.0) * (g / 3.0).powf(-0.5)
                } else {
                    t
                },
            )
        })
        .collect();
    match refuse(&slow) {
        TableDefect::TailDiverges { exponent } => assert!(exponent < 1.0, "k = {exponent}"),
        other => panic!("{other:?}"),
    }
}
