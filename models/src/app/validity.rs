//! Physical validity of an SI pull-off: whether the membrane at pull-off
//! stays where the model's approximations hold.
//!
//! The rescaled model (Appendix B) measures radii in `L = √(z0 R_s)`,
//! heights in `z0` and stress resultants in `S = Et z0/R_s` (the unit in
//! which the compatibility equation has coefficient 1; the rescaled
//! pretension `T_ψ = λ_E²/λ_T` is `T_pre/S`). Hence, at the mesh nodes:
//!
//! * the slope `dw/dr = W' z0/L = W' √(z0/R_s)`; Föppl's moderate rotations
//!   (`sin θ ≈ tan θ ≈ θ`) are off by 3 % at 0.3 rad and grow quadratically;
//! * the radial strain `ε_r = (N_r − ν N_θ)/Et` with `N_r = S N` and
//!   `N_θ = S (RN)' = S (N + R N')`, i.e. `(z0/R_s)((1 − ν)N − ν R N')`;
//!   Föppl's small strains and linear elasticity are doubtful beyond 5 %;
//! * the contact radius `a L` over `R_s`, `a √(z0/R_s)`; the Derjaguin gap
//!   `R²/2` (a parabolic sphere) is 2 % short of the sphere at 0.3 and
//!   grows quadratically.

use tabor_framework::problem::Solution;

use crate::micro::{Geometry, MicroProblem, PullOff};
use crate::structure::Structure;
use crate::tabor::SiInput;
use crate::traction::TractionLaw;

/// Largest slope |dw/dr| (rad) without a warning.
pub const MAX_SLOPE: f64 = 0.3;
/// Largest radial strain without a warning.
pub const MAX_STRAIN: f64 = 0.05;
/// Largest contact radius over R_s without a warning.
pub const MAX_CONTACT_OVER_RS: f64 = 0.3;

/// The membrane at pull-off in physical terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Validity {
    /// Largest |dw/dr| (rad).
    pub max_slope: f64,
    /// Largest |ε_r|.
    pub max_strain: f64,
    /// Contact radius over R_s.
    pub contact_over_rs: f64,
}

impl Validity {
    /// Of the pull-off `pull` of `problem`, for the SI input `si`.
    pub fn of<L: TractionLaw, S: Structure>(
        problem: &MicroProblem<L, S>,
        pull: &PullOff,
        si: &SiInput,
    ) -> Self {
        let solution = &pull.solution;
        let ratio = (si.z0 / si.rs).sqrt();
        let (mut slope, mut strain) = (0.0_f64, 0.0_f64);
        for (r, [dw, n, dn]) in nodes(problem, solution) {
            slope = slope.max(dw.abs());
            strain = strain.max(((1.0 - si.nu) * n - si.nu * r * dn).abs());
        }
        Self {
            max_slope: slope * ratio,
            max_strain: strain * si.z0 / si.rs,
            contact_over_rs: pull.contact * ratio,
        }
    }

    /// One line for each quantity beyond its limit.
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = Vec::new();
        if self.max_slope > MAX_SLOPE {
            warnings.push(format!(
                "largest membrane slope {:.3} rad exceeds {MAX_SLOPE}: beyond Föppl's moderate rotations",
                self.max_slope
            ));
        }
        if self.max_strain > MAX_STRAIN {
            warnings.push(format!(
                "largest radial strain {:.3} exceeds {MAX_STRAIN}: beyond small strains",
                self.max_strain
            ));
        }
        if self.contact_over_rs > MAX_CONTACT_OVER_RS {
            warnings.push(format!(
                "contact radius {:.3} R_s exceeds {MAX_CONTACT_OVER_RS} R_s: beyond the parabolic (Derjaguin) sphere",
                self.contact_over_rs
            ));
        }
        warnings
    }
}

/// `(R, [W', N, N'])` at every node of `solution`, in the order of
/// `Micro::profile` (whose `R` they take): the disc's nodes, or the inner
/// side's then the outer side's from the contact line out. The states are
/// found by the structure's names (`dW`, `N`, `dN`; every structure has a
/// slope and the membrane's stress resultant and its derivative).
fn nodes<L: TractionLaw, S: Structure>(
    problem: &MicroProblem<L, S>,
    solution: &Solution,
) -> Vec<(f64, [f64; 3])> {
    let model = &problem.problem.model().inner;
    let names = model.structure.state_names();
    let at = |name: &str| names.iter().position(|n| n == name).unwrap_or(usize::MAX);
    let columns = [at("dW"), at("N"), at("dN")];
    let n = solution.mesh.nodes().len();
    let m = solution.states;
    let side_states = names.len();
    let row = |i: usize, side: usize| {
        let k = i * m + side_states * side;
        columns.map(|c| solution.values.get(k + c).copied().unwrap_or(f64::NAN))
    };
    let rows: Vec<[f64; 3]> = match model.geometry {
        Geometry::Disc => (0..n).map(|i| row(i, 0)).collect(),
        Geometry::Split => (0..n)
            .map(|i| row(i, 0))
            .chain((0..n).rev().skip(1).map(|i| row(i, 1)))
            .collect(),
    };
    let profile = model.profile(solution);
    profile.iter().map(|&(r, _)| r).zip(rows).collect()
}
