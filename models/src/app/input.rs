//! The input of the micro-model jobs (pull-off, sweep, curve, Bradley):
//! dimensionless or SI parameters, the structure (membrane or plate), the
//! traction law and the tolerance.

use tabor_framework::prelude::Scheme;

use super::derived::derived;
use super::{AppError, StructureChoice};
use crate::error::ParameterError;
use crate::micro::{MicroProblem, DEFAULT_SPACING, DEFAULT_TOLERANCE};
use crate::structure::{Membrane, Structure};
use crate::tabor::{Dimensionless, SiInput};
use crate::traction::{AnyLaw, LawSpec};

/// Dimensionless parameters, optionally with the SI quantities they came
/// from, the structure, the law and the relative tolerance on F_c.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Input {
    /// Dimensionless parameters.
    pub dimensionless: Dimensionless,
    /// SI input, if given.
    pub si: Option<SiInput>,
    /// The structure (default the membrane).
    #[serde(default)]
    pub structure: StructureChoice,
    /// The traction law (default LJ 3–9).
    #[serde(default)]
    pub law: LawSpec,
    /// Relative tolerance on F_c (default [`DEFAULT_TOLERANCE`]).
    pub tolerance: f64,
}

/// Tolerances on F_c accepted: below 1e-10 the two-mesh difference is
/// rounding, above 1e-2 it no longer estimates the error.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-10, 1e-2);

/// Default Poisson ratio (graphene).
pub const DEFAULT_NU: f64 = 0.165;

/// The built-in example: monolayer graphene over a 2 µm-radius hole, probed
/// by a 400 nm sphere, with the γ of the paper's Fig 5 middle case (λ_E = 10).
pub fn graphene_example() -> SiInput {
    SiInput {
        et: 340.0,
        gamma: 0.2125,
        rs: 400e-9,
        rf: 2000e-9,
        z0: 1e-9,
        t_pre: 0.0,
        p: 0.0,
        nu: DEFAULT_NU,
    }
}

impl Input {
    /// From SI quantities, under the library's names in messages.
    ///
    /// # Errors
    /// As [`Input::from_si_named`].
    pub fn from_si(si: SiInput) -> Result<Self, AppError> {
        Self::from_si_named(si, &str::to_string)
    }

    /// From SI quantities; `key` gives the caller's name of an SI input
    /// (`rs` → `--rs`) for the message of a derived λ out of range.
    ///
    /// # Errors
    /// [`AppError::Parameter`] for an SI value out of range,
    /// [`AppError::Input`] for a λ derived from valid SI values but out of
    /// range, naming the inputs it comes from and the one to check.
    pub fn from_si_named(si: SiInput, key: &dyn Fn(&str) -> String) -> Result<Self, AppError> {
        si.validate()?;
        let dimensionless = si
            .to_dimensionless()
            .map_err(|p| AppError::Input(derived(&si, p, key)))?;
        Ok(Self {
            dimensionless,
            si: Some(si),
            structure: StructureChoice::Membrane,
            law: LawSpec::default(),
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// From dimensionless quantities.
    ///
    /// # Errors
    /// [`AppError::Parameter`] naming the parameter out of range.
    pub fn from_dimensionless(d: Dimensionless) -> Result<Self, AppError> {
        d.validate()?;
        Ok(Self {
            dimensionless: d,
            si: None,
            structure: StructureChoice::Membrane,
            law: LawSpec::default(),
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// The same input with relative tolerance `tolerance` on F_c.
    ///
    /// # Errors
    /// [`AppError::Parameter`] named `tolerance` outside [`TOLERANCE_RANGE`].
    pub fn with_tolerance(self, tolerance: f64) -> Result<Self, AppError> {
        if !(TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&tolerance) {
            return Err(ParameterError::new(
                "tolerance",
                tolerance,
                format!("[{:e}, {:e}]", TOLERANCE_RANGE.0, TOLERANCE_RANGE.1),
            )
            .into());
        }
        Ok(Self { tolerance, ..self })
    }

    /// The same input with the traction law `law`.
    pub fn with_law(self, law: LawSpec) -> Self {
        Self { law, ..self }
    }

    /// The same input on `structure`.
    pub fn with_structure(self, structure: StructureChoice) -> Self {
        Self { structure, ..self }
    }

    /// The combined λ of this input on its structure
    /// ([`StructureChoice::lambda`]).
    pub fn lambda(&self) -> f64 {
        self.structure.lambda(&self.dimensionless)
    }

    /// The membrane's micro problem of this input, on the default mesh.
    ///
    /// # Errors
    /// [`AppError::Input`] for a plate input (use [`Input::problem_on`]),
    /// else as [`Input::problem_on`].
    pub fn problem(&self) -> Result<MicroProblem<AnyLaw>, AppError> {
        if self.structure != StructureChoice::Membrane {
            return Err(AppError::Input(format!(
                "the input is a {}: build its problem with Input::problem_on",
                self.structure.name()
            )));
        }
        self.problem_on(Membrane)
    }

    /// The micro problem of this input on `structure` (the one its
    /// [`StructureChoice`] names), on the default mesh.
    ///
    /// # Errors
    /// [`AppError`] for input out of range or a failed set-up.
    pub fn problem_on<S: Structure>(
        &self,
        structure: S,
    ) -> Result<MicroProblem<AnyLaw, S>, AppError> {
        let law = self.law.build()?;
        let mut problem = MicroProblem::rescaled_with(
            law,
            structure,
            &self.dimensionless,
            DEFAULT_SPACING,
            Scheme::Collocation,
        )?;
        problem.tolerance = self.tolerance;
        Ok(problem)
    }
}
