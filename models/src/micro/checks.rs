//! What must hold for a membrane pull-off before it is returned: a result
//! that fails one of these checks is a wrong point of the right shape, and
//! comes back as a typed error with the numbers, never as a value.
//!
//! * `F_c ≥ 0`: the sphere resting on the attached film at zero force is an
//!   equilibrium on the attached segment, so its largest force is not negative;
//! * `F_c` at most the rigid membrane's largest force over the same hole,
//!   `max_Δ 2[U(Δ) − U(Δ + 𝓡_f²/2)]` (2 for a large hole), or under
//!   pressure the pressurized Bradley value of the rigid bulge, both up to
//!   the error bars: a compliant membrane gives way and holds less;
//! * the contact radius at pull-off inside `0.95 𝓡_f`: beyond it the
//!   sphere covers the membrane, outside the model (a free annulus between
//!   contact line and clamp, no adhesion to the substrate);
//! * the gap positive at every node: a law with a finite repulsion (Morse,
//!   Rydberg, a table) lets the membrane be pushed through the sphere;
//! * global vertical equilibrium: the clamp's vertical load
//!   ([`Structure::clamp_load`], `−𝓡_f N W'(𝓡_f)` for the membrane) equals
//!   `a 𝓕/2 + p 𝓡_f²/2` (the field equation integrated over the disc):
//!   exact in the continuum, met to the discretisation error.

use tabor_framework::prelude::*;

use super::model::Geometry;
use super::parameters::MicroParameters;
use super::problem::MicroProblem;
use super::pulloff::PullOff;
use crate::bradley::{pressurized_pull_off, rigid_pull_off};
use crate::error::ModelError;
use crate::structure::Structure;
use crate::traction::TractionLaw;

/// Largest contact radius, as a fraction of 𝓡_f, where the model holds.
pub const MAX_CONTACT: f64 = 0.95;

/// Relative slack of the upper bounds (the pressurized Bradley value is a
/// quadrature on the bulge mesh, converged far below this).
const BOUND_SLACK: f64 = 1e-6;

/// Largest relative violation of vertical equilibrium accepted, per unit of
/// the relative error estimate of F_c, and its floor. The clamp's slope and
/// tension converge at the scheme's order but with their own constant: with
/// a stiff pretension (λ_E = 1000, λ_T = 16, 𝓡_f = 500) the balance is
/// met to 1.7e-6 while F_c's estimate is 1e-9; a solution that is not an
/// equilibrium misses it by orders more.
const EQUILIBRIUM_PER_ESTIMATE: f64 = 1000.0;
const EQUILIBRIUM_FLOOR: f64 = 1e-5;

/// Radius of the contact line in `solution`: the contact parameter of the
/// split geometry, or on the disc the outermost radius where the gap is
/// at most the contact gap (0 where the sphere touches nowhere).
pub fn contact_radius<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    solution: &Solution,
) -> f64 {
    if problem.geometry() == Geometry::Split {
        return MicroParameters::of(solution).contact;
    }
    let r = solution.mesh.nodes();
    let m = solution.states;
    let gap = |i: usize| 0.5 * r[i] * r[i] - solution.values[i * m];
    let target = problem.problem.model().inner.law.contact_gap();
    match (0..r.len()).rev().find(|&i| gap(i) <= target) {
        None => 0.0,
        Some(i) if i + 1 == r.len() => r[i],
        Some(i) => {
            let (g0, g1) = (gap(i), gap(i + 1));
            r[i] + (r[i + 1] - r[i]) * (target - g0) / (g1 - g0)
        }
    }
}

/// Smallest gap `G = R²/2 − W + Δ` over the nodes of `solution`.
fn smallest_gap<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    solution: &Solution,
) -> f64 {
    let delta = MicroParameters::of(solution).delta;
    let profile = problem.problem.model().inner.profile(solution);
    profile
        .iter()
        .map(|&(r, w)| 0.5 * r * r - w + delta)
        .fold(f64::INFINITY, f64::min)
}

/// The pull-off force output `F` of a micro solution (NaN if missing).
pub(crate) fn force(solution: &Solution) -> f64 {
    solution.output("force").unwrap_or(f64::NAN)
}

/// Relative violation of vertical equilibrium by `solution`: the load the
/// clamp carries against the traction and pressure applied.
pub(crate) fn equilibrium_residual<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    solution: &Solution,
) -> f64 {
    let model = &problem.problem.model().inner;
    let rf = model.rf;
    let p = MicroParameters::of(solution);
    let load = p.adhesion * force(solution) / 2.0 + p.pressure * rf * rf / 2.0;
    (model.clamp_load(solution) - load).abs() / load.abs().max(f64::MIN_POSITIVE)
}

/// Check `pull` against everything that must hold for it (module docs).
///
/// # Errors
/// [`ModelError::ContactAtEdge`] where the model stops holding,
/// [`ModelError::Unverified`] naming the check that failed and its numbers.
pub(crate) fn check<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    pull: &PullOff,
) -> Result<(), ModelError> {
    let (f, e) = (pull.f_c, pull.f_c_error);
    let unverified = |check: &str, detail: String| {
        Err(ModelError::Unverified {
            check: check.to_string(),
            detail,
        })
    };
    if !(f.is_finite() && e.is_finite()) {
        return unverified("finite", format!("F_c = {f}, estimate {e}"));
    }
    let rf = problem.problem.model().inner.rf;
    let contact = pull.contact;
    if contact >= MAX_CONTACT * rf {
        return Err(ModelError::ContactAtEdge { contact, rf });
    }
    if f < -e {
        return unverified(
            "F_c >= 0",
            format!(
                "F_c = {f:.6e} +- {e:.1e} is negative: not the attached segment's largest force"
            ),
        );
    }
    let gap = smallest_gap(problem, &pull.solution);
    if gap.is_nan() || gap <= 0.0 {
        return unverified(
            "positive gap",
            format!("the smallest gap is G = {gap:.3e}: the membrane passes through the sphere"),
        );
    }
    let law = &problem.problem.model().inner.law;
    let (bound, name) = match &problem.bulge {
        None => (rigid_pull_off(law, rf).0, "the rigid membrane's"),
        Some(bulge) => (
            pressurized_pull_off(law, &bulge.shape).0,
            "the pressurized Bradley",
        ),
    };
    if f - e > bound * (1.0 + BOUND_SLACK) {
        return unverified(
            "F_c <= rigid bound",
            format!("F_c = {f:.9} +- {e:.1e} exceeds {name} largest force {bound:.9}"),
        );
    }
    let residual = equilibrium_residual(problem, &pull.solution);
    let allowed =
        (EQUILIBRIUM_PER_ESTIMATE * e / f.abs().max(f64::MIN_POSITIVE)).max(EQUILIBRIUM_FLOOR);
    if residual > allowed {
        return unverified(
            "vertical equilibrium",
            format!("the clamp carries the load to {residual:.1e} (relative), more than the {allowed:.1e} the estimate allows"),
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::micro::DEFAULT_SPACING;
    use crate::tabor::Dimensionless;
    use crate::traction::Lj39;

    /// A pull-off that passes every check fails the gap check, and only
    /// it, once its centre is pushed through the sphere (`V = R²/2 − G`
    /// raised to give G = −0.5 at R = 0).
    #[test]
    fn a_membrane_through_the_sphere_is_refused() {
        let input = Dimensionless {
            lambda_e: 1.0,
            lambda_t: f64::INFINITY,
            lambda_p: f64::INFINITY,
            rf_bar: 100.0,
            nu: 0.165,
        };
        let problem =
            MicroProblem::rescaled(Lj39, &input, DEFAULT_SPACING, Scheme::Collocation).unwrap();
        let mut pull = problem.pull_off(&mut ()).unwrap();
        let passed = check(&problem, &pull);
        assert!(passed.is_ok(), "{passed:?}");
        assert!(smallest_gap(&problem, &pull.solution) > 0.5);
        pull.solution.values[0] = 0.5;
        match check(&problem, &pull) {
            Err(ModelError::Unverified { check, detail }) => {
                assert_eq!(check, "positive gap");
                assert!(detail.contains("G = -5.000e-1"), "{detail}");
            }
            other => panic!("expected the gap check to fail, got {other:?}"),
        }
    }
}
