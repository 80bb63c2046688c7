//! `tabor figure plate`'s study on a few points: the micro plate at
//! λ_E = 1 with D̄ = 1, 10, 100 (λ_D = 1, 0.1, 0.01) against the membrane
//! at the same combined λ. Ignoring bending (λ = λ_E = 1) the plates are
//! 0.20, 0.52 and 0.66 above the membrane's 1.301; on λ(c = 1) (0.618,
//! 0.0916, 0.00990) they sit within 0.1 of the membrane there (measured
//! 0.095, 0.046, 0.016; the map in docs/plates.md shows why not closer:
//! bending is a second group).

use tabor_validation::figure::plate::master::Master;
use tabor_validation::figure::plate::points::{Done, Point};

#[test]
fn the_combined_lambda_brings_plates_near_the_membrane_curve() {
    let plates: Vec<Point> = [1.0, 10.0, 100.0]
        .map(|d| Point::new(1.0, f64::INFINITY, 100.0, Some(d)))
        .to_vec();
    let solve = |p: &Point| Done {
        point: *p,
        outcome: Some(
            p.pull_off()
                .map(|(x, _)| (x.f_c, x.f_c_error))
                .map_err(|e| e.to_string()),
        ),
    };
    // The membranes exactly at each plate's λ(1) and at λ_E = 1.
    let mut membranes: Vec<Done> = plates
        .iter()
        .map(|p| Point::new(p.lambdas().lambda(1.0), f64::INFINITY, 100.0, None))
        .chain([Point::new(1.0, f64::INFINITY, 100.0, None)])
        .map(|p| solve(&p))
        .collect();
    membranes.sort_by(|a, b| a.point.input.lambda_e.total_cmp(&b.point.input.lambda_e));
    let master = Master::new(&membranes);
    let f_membrane = master.at(1.0).unwrap();
    for p in &plates {
        let f = solve(p).f_c().unwrap();
        let ignored = f - f_membrane;
        let on_lambda = f - master.at(p.lambdas().lambda(1.0)).unwrap();
        assert!(
            ignored > 0.19 && on_lambda.abs() < 0.1 && on_lambda.abs() < 0.5 * ignored,
            "D̄ = {:?}: F_c {f}, off by {ignored} on λ_E, {on_lambda} on λ(1)",
            p.bending
        );
    }
}
