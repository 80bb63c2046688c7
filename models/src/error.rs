//! Typed errors of the models: each names the parameter, its value and the
//! allowed range.

use thiserror::Error;

/// A stage of a micro-model computation, named in its failures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Stage {
    /// The first attached state, by the tension homotopy from a flat film.
    Start,
    /// The pull-off located on the base mesh, re-located or probed on its
    /// halving for the value and its estimate.
    HalvedMesh {
        /// Nodes of the halved mesh.
        nodes: usize,
    },
    /// The pull-off re-located on a finer base mesh, towards the tolerance.
    Refinement {
        /// Nodes of that mesh.
        nodes: usize,
    },
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Start => write!(f, "starting from the flat film by the tension homotopy"),
            Self::HalvedMesh { nodes } => write!(
                f,
                "computing the pull-off on the halved mesh ({nodes} nodes) for its error estimate"
            ),
            Self::Refinement { nodes } => write!(
                f,
                "re-locating the pull-off on a finer mesh ({nodes} nodes) towards the tolerance"
            ),
        }
    }
}

impl ModelError {
    /// `self` with a failed solve named as one of `stage`; other errors as
    /// they are.
    pub fn during(self, stage: Stage) -> Self {
        match self {
            Self::Solve(source) => Self::SolveDuring { stage, source },
            other => other,
        }
    }

    /// Whether this is a failed solve (of any stage).
    pub fn is_solve(&self) -> bool {
        matches!(self, Self::Solve(_) | Self::SolveDuring { .. })
    }
}

/// `, where the contact line already lies at X % of R_f` for a tracked
/// contact radius (the split geometry), nothing where it is not (0, the
/// disc's).
fn contact_share(contact: f64, rf: f64) -> String {
    if contact > 0.0 {
        format!(
            ", where the contact line already lies at {:.0} % of R_f",
            contact / rf * 100.0
        )
    } else {
        String::new()
    }
}

/// A parameter outside the range where a model holds.
#[derive(Debug, Clone, PartialEq, Error)]
pub struct ParameterError {
    /// Parameter name as the user wrote it.
    pub name: String,
    /// The offending value.
    pub value: f64,
    /// The allowed range.
    pub range: String,
}

/// `name = value is outside range`, the value in exponent notation when it
/// is very large or very small (`1e308`, not 309 digits; `1e-308`): plain
/// for zero, non-finite values and 1e-4 ≤ |value| < 1e15 (at most 15
/// integer digits, about what an f64 carries).
impl std::fmt::Display for ParameterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (name, range) = (&self.name, &self.range);
        write!(f, "{name} = {} is outside {range}", readable(self.value))
    }
}

/// A value as messages show it: plain for zero, non-finite values and
/// 1e-4 ≤ |v| < 1e15, in exponent notation otherwise.
pub fn readable(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

impl ParameterError {
    /// A new error.
    pub fn new(name: impl Into<String>, value: f64, range: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            range: range.into(),
        }
    }
}

/// Check `lo < value < hi` (open) and finiteness.
///
/// # Errors
/// [`ParameterError`].
pub fn check_open(name: &str, value: f64, lo: f64, hi: f64) -> Result<f64, ParameterError> {
    if value.is_nan() || value <= lo || value >= hi {
        return Err(ParameterError::new(name, value, format!("({lo}, {hi})")));
    }
    Ok(value)
}

/// Check `value > 0` and finite.
///
/// # Errors
/// [`ParameterError`].
pub fn check_positive(name: &str, value: f64) -> Result<f64, ParameterError> {
    check_open(name, value, 0.0, f64::INFINITY)
}

/// Check `value ≥ 0` and finite.
///
/// # Errors
/// [`ParameterError`].
pub fn check_non_negative(name: &str, value: f64) -> Result<f64, ParameterError> {
    if value.is_nan() || value < 0.0 || value.is_infinite() {
        return Err(ParameterError::new(name, value, "[0, inf)"));
    }
    Ok(value)
}

/// A failure of a model computation.
#[derive(Debug, Clone, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// Bad input.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The BVP set-up was inconsistent (a bug, reported rather than panicking).
    #[error(transparent)]
    Setup(#[from] tabor_framework::error::SetupError),
    /// A solve failed.
    #[error(transparent)]
    Solve(#[from] tabor_framework::error::SolveError),
    /// A solve of a named stage of a computation failed.
    #[error("{source} (while {stage})")]
    SolveDuring {
        /// What was being computed.
        stage: Stage,
        /// The solve's failure.
        source: tabor_framework::error::SolveError,
    },
    /// A continuation failed; the branch so far is kept.
    #[error(transparent)]
    Continuation(#[from] Box<tabor_framework::continuation::ContinuationError>),
    /// The split geometry needs a contact line, and there is none.
    #[error("no contact line at delta = {delta}: the sphere does not reach the law's contact gap, where the split geometry cuts")]
    NoContact {
        /// The displacement asked for.
        delta: f64,
    },
    /// The contact line reached the clamped edge: the sphere covers the
    /// membrane, outside the range where the model (a free annulus between
    /// contact line and clamp) holds.
    #[error("contact radius {contact} reaches the clamped edge R_f = {rf}: the sphere covers the membrane (lambda too large for this R_f)")]
    ContactAtEdge {
        /// Contact radius reached.
        contact: f64,
        /// Membrane radius.
        rf: f64,
    },
    /// The force already falls from the first (most pressed-in) point of the
    /// retraction: the maximum lies deeper than the model's start, where the
    /// sphere covers much of the membrane (a small hole at large λ, or a
    /// stiff plate on one).
    #[error("the force is largest at the pressed-in start of the retraction (delta = {delta_start}, F = {force:.6}, contact radius {contact:.4} of R_f = {rf}): the pull-off lies deeper than the model's start H = -0.2{}", contact_share(*.contact, *.rf))]
    PeakBeforeStart {
        /// Displacement of the first point.
        delta_start: f64,
        /// Force there.
        force: f64,
        /// Contact radius there (0 where not tracked: the disc geometry).
        contact: f64,
        /// Membrane radius.
        rf: f64,
    },
    /// The start's tension homotopy did not bring `s` (ln of the added
    /// tension) to zero within its step budget.
    #[error("the start stalled: its tension homotopy lowered s = ln(added tension) from {from:.4} only to {reached:.4} (not 0) in {steps} pseudo-arclength steps; the film adheres too strongly for this start to unfold it")]
    StartStalled {
        /// `s` where the continuation began.
        from: f64,
        /// `s` at its last point.
        reached: f64,
        /// The steps taken (the budget).
        steps: usize,
    },
    /// A computed pull-off failed a check that must hold for it: not a
    /// result, a solver failure.
    #[error("the computed pull-off failed the check `{check}`: {detail}")]
    Unverified {
        /// The check.
        check: String,
        /// Its numbers.
        detail: String,
    },
    /// The error estimate could not be brought below the tolerance.
    #[error("the error estimate {estimate:.1e} of F_c = {f_c:.9} is above the tolerance {tolerance:.1e} (relative) on the finest mesh tried ({mesh_points} nodes)")]
    ToleranceNotMet {
        /// F_c on the finest mesh.
        f_c: f64,
        /// Its relative error estimate.
        estimate: f64,
        /// The tolerance asked for.
        tolerance: f64,
        /// Nodes of that mesh.
        mesh_points: usize,
    },
    /// No pull-off point was found on the branch.
    #[error("no force maximum found on the retraction branch up to delta = {delta_reached}")]
    NoPullOff {
        /// Largest displacement reached.
        delta_reached: f64,
    },
}

#[cfg(test)]
mod tests {
    use super::ModelError;

    #[test]
    fn a_peak_before_the_start_gives_the_contact_share_only_where_it_is_tracked() {
        let peak = |contact| ModelError::PeakBeforeStart {
            delta_start: 0.8,
            force: 0.626,
            contact,
            rf: 34.3,
        };
        assert!(peak(11.4041)
            .to_string()
            .ends_with("start H = -0.2, where the contact line already lies at 33 % of R_f"));
        assert!(peak(0.0).to_string().ends_with("start H = -0.2"));
    }
}
