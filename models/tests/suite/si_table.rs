//! A traction table in SI units (`g_m,traction_Pa`) defines z0 and γ: with
//! SI input its pull-off is LJ 3–9's with the table's z0 and γ given
//! explicitly; with dimensionless input its shape alone is used.

use std::path::PathBuf;

use tabor_models::app::given::{RawInput, Spelling};
use tabor_models::app::{pull_off, MapAxis, PullOffReport, Swept};
use tabor_models::traction::{Lj39, TractionLaw};

/// Library names as they are.
struct Plain;

impl Spelling for Plain {
    fn key(&self, name: &str) -> String {
        name.into()
    }
    fn swept(&self, swept: Swept) -> String {
        swept.name().into()
    }
    fn axis(&self, which: &str, axis: MapAxis) -> String {
        format!("{which} {}", axis.name())
    }
}

/// LJ 3–9 with spacing `z0` (m) and work of separation `gamma` (J/m²),
/// 3000 rows over G ∈ [0.7, 25], as a `g_m,traction_Pa` file.
fn si_lj_table(z0: f64, gamma: f64) -> PathBuf {
    let path = std::env::temp_dir().join(format!("tabor-si-table-{}.csv", std::process::id()));
    let mut writer = csv::Writer::from_path(&path).unwrap();
    writer.write_record(["g_m", "traction_Pa"]).unwrap();
    let rows = 3000;
    for i in 0..rows {
        let g = 0.7 * (25.0_f64 / 0.7).powf(i as f64 / (rows - 1) as f64);
        writer
            .serialize((g * z0, Lj39.traction(g) * gamma / z0))
            .unwrap();
    }
    writer.flush().unwrap();
    path
}

fn solved(raw: &RawInput) -> PullOffReport {
    pull_off(&raw.resolve(None, &Plain).unwrap()).unwrap().0
}

/// |a − b| within both error bars and the table's own accuracy (1e-6
/// relative, what a dense LJ 3–9 table reaches at λ_E = 0.1 … 100).
fn agree(a: f64, b: f64, bars: f64) {
    let allowed = bars + 1e-6 * b.abs();
    assert!(
        (a - b).abs() <= allowed,
        "{a} vs {b}: |Δ| = {:.1e} > {allowed:.1e}",
        (a - b).abs()
    );
}

#[test]
fn an_si_table_sets_z0_and_gamma_of_the_pull_off() {
    let (z0, gamma) = (0.5e-9, 0.2);
    let path = si_lj_table(z0, gamma);
    let graphene = RawInput {
        et: Some(340.0),
        rs: Some(400e-9),
        rf: Some(2e-6),
        ..RawInput::default()
    };
    let table = solved(&RawInput {
        law: Some(format!("table:{}", path.display())),
        ..graphene.clone()
    });
    let explicit = solved(&RawInput {
        z0: Some(z0),
        gamma: Some(gamma),
        ..graphene
    });
    eprintln!(
        "SI table: F_c {:.10} ± {:.1e}, {:e} N; lj-3-9 with z0, γ: F_c {:.10} ± {:.1e}, {:e} N",
        table.f_c,
        table.f_c_error,
        table.pull_off_force_n.unwrap(),
        explicit.f_c,
        explicit.f_c_error,
        explicit.pull_off_force_n.unwrap()
    );
    approx::assert_relative_eq!(table.lambda_e, explicit.lambda_e, max_relative = 1e-7);
    agree(
        table.f_c,
        explicit.f_c,
        table.f_c_error + explicit.f_c_error,
    );
    let newtons = |r: &PullOffReport| r.pull_off_force_n.unwrap();
    let scale = newtons(&explicit) / explicit.f_c;
    agree(
        newtons(&table),
        newtons(&explicit),
        scale * (table.f_c_error + explicit.f_c_error),
    );
    // Dimensionless input: the table's shape, LJ 3–9.
    let shape = solved(&RawInput {
        lambda_e: Some(1.0),
        rf_bar: Some(100.0),
        law: Some(format!("table:{}", path.display())),
        ..RawInput::default()
    });
    let lj = solved(&RawInput {
        lambda_e: Some(1.0),
        rf_bar: Some(100.0),
        ..RawInput::default()
    });
    agree(shape.f_c, lj.f_c, shape.f_c_error + lj.f_c_error);
    std::fs::remove_file(path).unwrap();
}
