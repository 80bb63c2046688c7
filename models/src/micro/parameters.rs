//! The micro model's shared parameters, by name.
//!
//! `adhesion` a (λ_E² in the rescaled form, Γ𝓡_s² in the five-parameter
//! form), `pretension` T (T_ψ = λ_E²/λ_T, or 𝒯_pre), `pressure` p (p_ψ or
//! P), `delta` Δ, `nu`, `compatibility` c (1, or 1/𝓡_s²) and the homotopy
//! parameter `homotopy` s, which adds the edge tension `eˢ − 1` (s = 0 in
//! every physical solution; the exponential lets one continuation span the
//! decades from a nearly rigid membrane to the real one). `contact` is the
//! contact radius `a`, an unknown of the split geometry (see
//! [`super::split`]); the disc ignores it. A structure's own parameters
//! follow these, in its [`Structure::parameters`](crate::structure::Structure::parameters) order.

use tabor_framework::problem::Solution;

/// Values of the shared parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct MicroParameters {
    /// Traction prefactor a.
    pub adhesion: f64,
    /// Pretension T.
    pub pretension: f64,
    /// Pressure p.
    pub pressure: f64,
    /// Displacement Δ.
    pub delta: f64,
    /// Poisson ratio ν.
    pub nu: f64,
    /// Compatibility factor c.
    pub compatibility: f64,
    /// Homotopy parameter s (added edge tension eˢ − 1).
    pub homotopy: f64,
    /// Contact radius a (an unknown of the split geometry).
    pub contact: f64,
}

/// Position of each shared parameter in the model's parameter vector: the
/// one place the layout is written down.
pub(crate) mod index {
    pub const ADHESION: usize = 0;
    pub const PRETENSION: usize = 1;
    pub const PRESSURE: usize = 2;
    pub const DELTA: usize = 3;
    pub const NU: usize = 4;
    pub const COMPATIBILITY: usize = 5;
    pub const HOMOTOPY: usize = 6;
    pub const CONTACT: usize = 7;
    /// Number of shared parameters; a structure's own ones follow.
    pub const SHARED: usize = 8;
}

impl MicroParameters {
    /// The names, in the model's order.
    pub const NAMES: [&'static str; index::SHARED] = [
        "adhesion",
        "pretension",
        "pressure",
        "delta",
        "nu",
        "compatibility",
        "homotopy",
        "contact",
    ];

    /// The values in the model's order.
    pub(crate) fn values(&self) -> [f64; index::SHARED] {
        [
            self.adhesion,
            self.pretension,
            self.pressure,
            self.delta,
            self.nu,
            self.compatibility,
            self.homotopy,
            self.contact,
        ]
    }

    /// From a parameter vector in the model's order (a structure's own
    /// parameters after these are not read).
    pub(crate) fn from_values(v: &[f64]) -> Self {
        use index::*;
        Self {
            adhesion: v[ADHESION],
            pretension: v[PRETENSION],
            pressure: v[PRESSURE],
            delta: v[DELTA],
            nu: v[NU],
            compatibility: v[COMPATIBILITY],
            homotopy: v[HOMOTOPY],
            contact: v[CONTACT],
        }
    }

    /// The shared parameters of a solution of the micro model.
    pub fn of(solution: &Solution) -> Self {
        Self::from_values(&solution.params)
    }
}
