//! The forward model of an inversion: the checked pull-off force in
//! newtons of an SI input, each evaluation warm-started from the last
//! ([`WarmStart`]).

use tabor_framework::prelude::Scheme;

use crate::app::{AppError, Input};
use crate::micro::{Geometry, WarmStart, DEFAULT_SPACING};
use crate::structure::Membrane;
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
    /// The combined λ (4.18).
    pub lambda: f64,
    /// λ_E, λ_T, λ_p.
    pub sub: [f64; 3],
    /// Layout of the mesh.
    pub geometry: Geometry,
}

/// Pull-offs of SI inputs under one law and tolerance, warm-started.
#[derive(Clone, Debug)]
pub struct Forward {
    warm: WarmStart<AnyLaw, Membrane>,
    law: LawSpec,
    tolerance: f64,
    /// Pull-offs computed so far.
    pub evaluations: usize,
}

impl Forward {
    /// A forward model for `law` at relative tolerance `tolerance` on F_c.
    ///
    /// # Errors
    /// [`AppError`] for a law that cannot be built.
    pub fn new(law: &LawSpec, tolerance: f64) -> Result<Self, AppError> {
        let mut warm = WarmStart::new(law.build()?, Membrane, DEFAULT_SPACING, Scheme::Collocation);
        warm.tolerance = tolerance;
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
        let point = self.warm.next(&d)?;
        let p = &point.pull_off;
        Ok(Evaluation {
            si: *si,
            f_c: p.f_c,
            f_c_error: p.f_c_error,
            force: p.f_c * std::f64::consts::PI * si.gamma * si.rs,
            lambda: point.lambda,
            sub: [d.lambda_e, d.lambda_t, d.lambda_p],
            geometry: p.geometry,
        })
    }
}
