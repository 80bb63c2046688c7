//! The options of [`super::solve`], with their documented ranges.

use crate::error::SetupError;
use crate::linalg::LinearAlgebra;

/// Newton options. Defaults are in the `Default` impl right below.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct NewtonOptions {
    /// Maximum number of iterations (≥ 1).
    pub max_iterations: usize,
    /// Relative step tolerance (> 0), against each unknown's typical magnitude.
    pub relative_tolerance: f64,
    /// Absolute step tolerance, the floor of the step weights (> 0).
    pub absolute_tolerance: f64,
    /// Residual tolerance relative to the size of the terms in each row (> 0).
    pub residual_tolerance: f64,
    /// Smallest damping factor tried before giving up, in (0, 1].
    pub min_damping: f64,
    /// Largest contraction `Θ` of a full step, in [0, 1), at which the next
    /// iteration keeps the Jacobian and its factorisation (0: a fresh
    /// Jacobian every iteration). See the module docs.
    pub jacobian_reuse: f64,
    /// Linear solver policy.
    pub linear_algebra: LinearAlgebra,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            max_iterations: 40,
            relative_tolerance: 1e-9,
            absolute_tolerance: 1e-12,
            residual_tolerance: 1e-9,
            min_damping: 1e-5,
            jacobian_reuse: 0.25,
            linear_algebra: LinearAlgebra::Banded,
        }
    }
}

impl NewtonOptions {
    /// Check every field against its documented range.
    ///
    /// # Errors
    /// [`SetupError::OutOfRange`] naming the field (`newton.<field>`), its
    /// value and the range.
    pub fn validate(&self) -> Result<(), SetupError> {
        self.validate_as("newton")
    }

    /// [`NewtonOptions::validate`] for options known as `name` (fields
    /// reported as `<name>.<field>`).
    ///
    /// # Errors
    /// [`SetupError::OutOfRange`].
    pub fn validate_as(&self, name: &str) -> Result<(), SetupError> {
        let checks: [(&str, f64, bool, &str); 6] = [
            (
                "max_iterations",
                self.max_iterations as f64,
                self.max_iterations >= 1,
                "[1, inf)",
            ),
            (
                "relative_tolerance",
                self.relative_tolerance,
                self.relative_tolerance > 0.0,
                "(0, inf)",
            ),
            (
                "absolute_tolerance",
                self.absolute_tolerance,
                self.absolute_tolerance > 0.0,
                "(0, inf)",
            ),
            (
                "residual_tolerance",
                self.residual_tolerance,
                self.residual_tolerance > 0.0,
                "(0, inf)",
            ),
            (
                "min_damping",
                self.min_damping,
                self.min_damping > 0.0 && self.min_damping <= 1.0,
                "(0, 1]",
            ),
            (
                "jacobian_reuse",
                self.jacobian_reuse,
                (0.0..1.0).contains(&self.jacobian_reuse),
                "[0, 1)",
            ),
        ];
        for (field, value, ok, range) in checks {
            if !ok || value.is_nan() {
                return Err(SetupError::OutOfRange {
                    name: format!("{name}.{field}"),
                    value,
                    range: range.to_string(),
                });
            }
        }
        Ok(())
    }
}
