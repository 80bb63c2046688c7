//! The forward model of an inversion: the checked pull-off force in
//! newtons of an SI input, each evaluation warm-started from the last
//! ([`WarmStart`]), on the membrane or on a plate of a given SI bending
//! stiffness D (its `D̄ = D/(Et z0²)` following each input's Et and z0).

use tabor_framework::prelude::Scheme;

use crate::app::{d_bar_of, AppError, Input, StructureChoice};
use crate::micro::{Geometry, SweepPoint, WarmStart, DEFAULT_SPACING};
use crate::structure::{Membrane, Plate};
use crate::tabor::SiInput;
use crate::traction::{AnyLaw, LawSpec};

/// One checked pull-off of the forward model.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    /// The input.
    pub si: SiInput,
    /// F_c in units of πγR_s.
    pub f_c: f64,
    /// Its error estimate.
    pub f_c_error: f64,
    /// The pull-off force πγR_s F_c in N.
    pub force: f64,
    /// The combined λ (4.18; for a plate with bending).
    pub lambda: f64,
    /// λ_D of a plate.
    pub lambda_d: Option<f64>,
    /// λ_E, λ_T, λ_p.
    pub sub: [f64; 3],
    /// Layout of the mesh.
    pub geometry: Geometry,
}

/// The warm start of a membrane, or of a plate with its D in N·m.
#[derive(Clone, Debug)]
enum Warm {
    Membrane(WarmStart<AnyLaw, Membrane>),
    Plate(WarmStart<AnyLaw, Plate>, f64),
}

/// Pull-offs of SI inputs under one law and tolerance, warm-started.
#[derive(Clone, Debug)]
pub struct Forward {
    warm: Warm,
    law: LawSpec,
    tolerance: f64,
    /// Pull-offs computed so far.
    pub evaluations: usize,
}

impl Forward {
    /// A forward model of the membrane for `law` at relative tolerance
    /// `tolerance` on F_c.
    ///
    /// # Errors
    /// [`AppError`] for a law that cannot be built.
    pub fn new(law: &LawSpec, tolerance: f64) -> Result<Self, AppError> {
        Self::with_bending(law, tolerance, None)
    }

    /// [`Forward::new`], of a plate of bending stiffness `bending` (N·m)
    /// if given.
    ///
    /// # Errors
    /// [`AppError`] for a law that cannot be built or a bending stiffness
    /// that is not positive and finite.
    pub fn with_bending(
        law: &LawSpec,
        tolerance: f64,
        bending: Option<f64>,
    ) -> Result<Self, AppError> {
        let (built, scheme) = (law.build()?, Scheme::Collocation);
        let warm = match bending {
            None => {
                let mut warm = WarmStart::new(built, Membrane, DEFAULT_SPACING, scheme);
                warm.tolerance = tolerance;
                Warm::Membrane(warm)
            }
            Some(d) => {
                let bending = crate::error::check_positive("bending_stiffness", d)?;
                // Set for each input before its pull-off.
                let mut warm = WarmStart::new(built, Plate { bending }, DEFAULT_SPACING, scheme);
                warm.tolerance = tolerance;
                Warm::Plate(warm, d)
            }
        };
        Ok(Self {
            warm,
            law: law.clone(),
            tolerance,
            evaluations: 0,
        })
    }

    /// The checked pull-off of `si`.
    ///
    /// # Errors
    /// [`AppError`] for input out of range or a failed solve.
    pub fn eval(&mut self, si: &SiInput) -> Result<Evaluation, AppError> {
        let input = Input::from_si(*si)?
            .with_law(self.law.clone())
            .with_tolerance(self.tolerance)?;
        let d = input.dimensionless;
        self.evaluations += 1;
        let (point, structure): (&SweepPoint, _) = match &mut self.warm {
            Warm::Membrane(warm) => (warm.next(&d)?, StructureChoice::Membrane),
            Warm::Plate(warm, bending) => {
                let d_bar = d_bar_of(*bending, si.et, si.z0);
                warm.structure = Plate::new(d_bar)?;
                (warm.next(&d)?, StructureChoice::plate(d_bar)?)
            }
        };
        let p = &point.pull_off;
        Ok(Evaluation {
            si: *si,
            f_c: p.f_c,
            f_c_error: p.f_c_error,
            force: p.f_c * std::f64::consts::PI * si.gamma * si.rs,
            lambda: structure.lambda(&d),
            lambda_d: structure.lambda_d(d.lambda_e),
            sub: [d.lambda_e, d.lambda_t, d.lambda_p],
            geometry: p.geometry,
        })
    }
}
