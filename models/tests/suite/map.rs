//! The map job: warm points agree with cold pull-offs within their error
//! bars, the map does not depend on the number of threads, a cancelled map
//! keeps only finished rows, and axes that do not fit the input are refused.

use tabor_models::app::{self, Cancel, Input, MapAxis, MapRange, MapSpec};
use tabor_models::tabor::Dimensionless;

fn dimensionless(lambda_e: f64, lambda_t: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    }
}

/// λ_E × λ_T over every regime: λ_E from 1e-2 to 1e2, λ_T from 0.1 to 1e3.
fn spec() -> MapSpec {
    MapSpec {
        base: Input::from_dimensionless(dimensionless(1.0, f64::INFINITY)).unwrap(),
        x: MapRange {
            axis: MapAxis::LambdaE,
            from: 1e-2,
            to: 1e2,
            points: 9,
        },
        y: MapRange {
            axis: MapAxis::LambdaT,
            from: 0.1,
            to: 1e3,
            points: 3,
        },
    }
}

#[test]
fn warm_points_agree_with_cold_pull_offs_and_threads_do_not_matter() {
    let spec = spec();
    let two = app::map(&spec, 2, &Cancel::new(), &|| ()).unwrap();
    let one = app::map(&spec, 1, &Cancel::new(), &|| ()).unwrap();
    assert!(!two.cancelled && two.rows.len() == 3);
    let mut warm = 0;
    for (a, b) in two.rows.iter().zip(&one.rows) {
        for (k, (p, q)) in a.points.iter().zip(&b.points).enumerate() {
            let (p, q) = (p.as_ref().unwrap(), q.as_ref().unwrap());
            assert_eq!(
                p.point.pull_off.f_c.to_bits(),
                q.point.pull_off.f_c.to_bits()
            );
            assert_eq!(
                p.point.pull_off.f_c_error.to_bits(),
                q.point.pull_off.f_c_error.to_bits()
            );
            // A sampled subset of the warm points against cold pull-offs.
            if !p.point.warm || (a.index + k) % 3 != 0 {
                continue;
            }
            warm += 1;
            let cold = Input::from_dimensionless(p.point.input).unwrap();
            let (cold, _) = app::pull_off(&cold).unwrap();
            let pull = &p.point.pull_off;
            let gap = (pull.f_c - cold.f_c).abs();
            assert!(
                gap <= pull.f_c_error + cold.f_c_error,
                "lambda_E = {}, lambda_T = {}: warm {} ± {:.1e}, cold {} ± {:.1e}",
                p.x,
                p.y,
                pull.f_c,
                pull.f_c_error,
                cold.f_c,
                cold.f_c_error
            );
        }
    }
    assert!(warm >= 5, "only {warm} warm points sampled");
}

#[test]
fn a_cancelled_map_keeps_only_finished_rows() {
    let cancel = Cancel::new();
    let count = std::sync::atomic::AtomicUsize::new(0);
    let stop_after = 12;
    let outcome = app::map(&spec(), 1, &cancel, &|| {
        if count.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1 == stop_after {
            cancel.cancel();
        }
    })
    .unwrap();
    assert!(outcome.cancelled);
    // One row of 9 was finished before the 12th point; the second was cut.
    assert_eq!(outcome.rows.len(), 1);
    assert!(outcome.rows[0].points.iter().all(Result::is_ok));
}

#[test]
fn axes_that_do_not_fit_the_input_are_refused() {
    let mut s = spec();
    s.y.axis = MapAxis::Rs;
    let e = s.check().unwrap_err().to_string();
    assert!(e.contains("the axis rs needs SI input"), "{e}");
    let mut s = spec();
    s.x.axis = MapAxis::Lambda;
    let e = s.check().unwrap_err().to_string();
    assert!(
        e.contains("the axis lambda is lambda_E of a membrane without pretension"),
        "{e}"
    );
    let mut s = spec();
    s.x.from = 0.0;
    let e = s.check().unwrap_err().to_string();
    assert!(e.contains("x_range = 0"), "{e}");
}
