//! The pressurized membrane without adhesion (the bulge) against Hencky's
//! series, solved independently (models/src/hencky.rs): centre deflection to
//! 1e-8 relative (issue target), for ν = 0.165 and 0.3. With pretension no
//! series is at hand; there the solution is checked converged between two
//! meshes (1e-10) and softer than the tensioned membrane's linear limit.

use tabor_framework::prelude::*;
use tabor_models::hencky::Hencky;
use tabor_models::micro::{solve_from_flat, Geometry, Micro, MicroParameters};
use tabor_models::structure::Membrane;
use tabor_models::traction::Lj39;

const HENCKY_RTOL: f64 = 1e-8;
/// Sphere far away: the (unused) force integrals stay finite.
const FAR: f64 = 1e6;

fn bulge(nu: f64, pressure: f64, pretension: f64, intervals: usize) -> f64 {
    let rf = 100.0;
    let start = MicroParameters {
        pretension,
        pressure,
        delta: FAR,
        nu,
        compatibility: 1.0,
        ..Default::default()
    };
    let model = Micro::new(Lj39, Membrane, rf, start, Geometry::Disc, 0.0);
    let mesh = Mesh::uniform(0.0, rf, intervals).unwrap();
    let mut problem = BvpProblem::new(model, Scheme::Collocation, mesh).unwrap();
    solve_from_flat(&mut problem, &NewtonOptions::default())
        .unwrap()
        .output("w_center")
        .unwrap()
}

#[test]
fn centre_deflection_matches_hencky() {
    let (rf, p) = (100.0_f64, 1e-4);
    for nu in [0.165, 0.3] {
        let k = Hencky::new(nu).unwrap().centre_coefficient();
        let exact = k * rf * (p * rf).cbrt();
        let w0 = bulge(nu, p, 0.0, 400);
        let rel = (w0 - exact).abs() / exact;
        assert!(
            rel < HENCKY_RTOL,
            "nu = {nu}: w0 = {w0}, Hencky {exact}, rel {rel:e}"
        );
    }
}

#[test]
fn with_pretension_converged_and_stiffer() {
    let (p, t) = (1e-4, 0.05);
    let (coarse, fine) = (bulge(0.165, p, t, 200), bulge(0.165, p, t, 400));
    assert!((coarse - fine).abs() / fine < 1e-10, "{coarse} vs {fine}");
    // Pretension stiffens: below the tension-free bulge, above the linear
    // string-like limit p R_f²/(4T) reduced by the Föppl stretching.
    let free = bulge(0.165, p, 0.0, 400);
    let linear = p * 100.0_f64.powi(2) / (4.0 * t);
    assert!(
        fine < free && fine < linear,
        "{fine}, free {free}, linear {linear}"
    );
}
