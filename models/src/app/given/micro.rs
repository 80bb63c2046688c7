//! The micro-model parameters as given ([`RawInput`]) and their resolution
//! into an [`Input`], a [`SweepSpec`] or the SI input alone (a plate's
//! bending: `bending.rs`).

use super::table::table_scales;
use super::{at, exclusive, first, law, need, Spelling};
use crate::app::{check_points, AppError, Input, MapAxis, SweepSpec, Swept, DEFAULT_NU};
use crate::tabor::{Dimensionless, SiInput};

/// The physical parameters of a micro job as given, each absent unless
/// the caller gave it (SI values already in SI units).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RawInput {
    /// λ_E.
    pub lambda_e: Option<f64>,
    /// λ_T.
    pub lambda_t: Option<f64>,
    /// λ_p.
    pub lambda_p: Option<f64>,
    /// 𝓡_f.
    pub rf_bar: Option<f64>,
    /// Et, N/m.
    pub et: Option<f64>,
    /// γ, J/m².
    pub gamma: Option<f64>,
    /// R_s, m.
    pub rs: Option<f64>,
    /// R_f, m.
    pub rf: Option<f64>,
    /// z0, m.
    pub z0: Option<f64>,
    /// T_pre, N/m.
    pub t_pre: Option<f64>,
    /// p, Pa.
    pub p: Option<f64>,
    /// ν (default 0.165).
    pub nu: Option<f64>,
    /// The law's spelling (default `lj-3-9`).
    pub law: Option<String>,
    /// A plate's bending stiffness D, N·m (SI input).
    pub bending_stiffness: Option<f64>,
    /// A plate's thickness t, m (with `young`: D = E t³/12(1−ν²), Et = E t).
    pub thickness: Option<f64>,
    /// Young's modulus E, Pa (with `thickness`).
    pub young: Option<f64>,
    /// A plate's rescaled bending stiffness D̄ = D/(Et z0²).
    pub d_bar: Option<f64>,
    /// A plate's bending Tabor parameter λ_D = γR_s²/D (D̄ = λ_E²/λ_D).
    pub lambda_d: Option<f64>,
}

impl RawInput {
    fn dimensionless_keys(&self) -> [(&'static str, Option<f64>); 4] {
        [
            ("lambda_e", self.lambda_e),
            ("rf_bar", self.rf_bar),
            ("lambda_t", self.lambda_t),
            ("lambda_p", self.lambda_p),
        ]
    }

    fn si_keys(&self) -> [(&'static str, Option<f64>); 7] {
        [
            ("et", self.et),
            ("gamma", self.gamma),
            ("rs", self.rs),
            ("rf", self.rf),
            ("z0", self.z0),
            ("t_pre", self.t_pre),
            ("p", self.p),
        ]
    }

    /// The slot of the parameter named `name` (`lambda_e`, `t_pre`).
    fn slot(&mut self, name: &str) -> Option<&mut Option<f64>> {
        Some(match name {
            "lambda_e" => &mut self.lambda_e,
            "lambda_t" => &mut self.lambda_t,
            "lambda_p" => &mut self.lambda_p,
            "rf_bar" => &mut self.rf_bar,
            "et" => &mut self.et,
            "gamma" => &mut self.gamma,
            "rs" => &mut self.rs,
            "rf" => &mut self.rf,
            "z0" => &mut self.z0,
            "t_pre" => &mut self.t_pre,
            "p" => &mut self.p,
            "nu" => &mut self.nu,
            _ => return None,
        })
    }

    /// Refuse the swept parameter, or the SI input it replaces, given too.
    fn check_swept(&self, swept: Swept, spelling: &dyn Spelling) -> Result<(), AppError> {
        let keys: Vec<_> = self
            .dimensionless_keys()
            .into_iter()
            .chain(self.si_keys())
            .filter(|(k, _)| *k == swept.name() || Some(*k) == swept.si_name())
            .collect();
        match first(&keys) {
            Some(key) => Err(at(
                key,
                format!(
                    "{} and {} cannot be combined: the sweep sets {}",
                    spelling.swept(swept),
                    spelling.key(key),
                    swept.column()
                ),
            )),
            None => Ok(()),
        }
    }

    /// These parameters with the map's `axis` (`which`: `x` or `y`) set to
    /// `value`, standing in until the map sets it.
    ///
    /// # Errors
    /// [`AppError::Named`] for the axis' parameter given too.
    pub fn with_axis(
        &self,
        (which, axis): (&str, MapAxis),
        value: f64,
        spelling: &dyn Spelling,
    ) -> Result<Self, AppError> {
        self.check_bending_axis((which, axis), spelling)?;
        let mut raw = self.clone();
        let Some(slot) = raw.slot(axis.name()) else {
            return Err(AppError::Input(format!("no parameter {}", axis.name())));
        };
        if slot.is_some() {
            return Err(at(
                axis.name(),
                format!(
                    "{} and {} cannot be combined: the map sets {}",
                    spelling.axis(which, axis),
                    spelling.key(axis.name()),
                    axis.name()
                ),
            ));
        }
        *slot = Some(value);
        Ok(raw)
    }

    /// The job input, for a sweep of `swept` if given (its λ then comes
    /// from the sweep and may not be given here), on the plate of the
    /// bending input given (module `bending`) or the membrane. With SI input and a
    /// table in SI units (`g_m,traction_Pa`), z0 and γ are the table's own
    /// and may not be given; with dimensionless input such a table gives
    /// the law's shape.
    ///
    /// # Errors
    /// [`AppError::Named`] for conflicting or missing parameters or a bad
    /// law, [`AppError::Parameter`] (spelled) for a value out of range,
    /// [`AppError::Input`] for a λ derived from SI input out of range.
    pub fn resolve(
        &self,
        swept: Option<Swept>,
        spelling: &dyn Spelling,
    ) -> Result<Input, AppError> {
        let input = self.resolve_membrane(swept, spelling)?;
        let structure = self.structure(&input, swept, spelling)?;
        Ok(input.with_structure(structure))
    }

    /// [`RawInput::resolve`] without the bending (Et from a thickness and
    /// Young's modulus if given).
    fn resolve_membrane(
        &self,
        swept: Option<Swept>,
        spelling: &dyn Spelling,
    ) -> Result<Input, AppError> {
        let law = law(self.law.as_deref(), spelling)?;
        let et = self.in_plane_stiffness(spelling)?;
        let dimensionless = exclusive(&self.si_keys(), &self.dimensionless_keys(), spelling)?;
        if let Some(swept) = swept {
            self.check_swept(swept, spelling)?;
        }
        let nu = self.nu.unwrap_or(DEFAULT_NU);
        if let Some(d) = dimensionless {
            let with = format!("with {}", spelling.key(d));
            let need = |v, key| need(v, key, &with, spelling);
            let d = Dimensionless {
                // The swept λ is set by the sweep; 1 stands in until then.
                lambda_e: match swept {
                    Some(Swept::LambdaE) => 1.0,
                    _ => need(self.lambda_e, "lambda_e")?,
                },
                lambda_t: self.lambda_t.unwrap_or(f64::INFINITY),
                lambda_p: self.lambda_p.unwrap_or(f64::INFINITY),
                rf_bar: need(self.rf_bar, "rf_bar")?,
                nu,
            };
            let input = Input::from_dimensionless(d).map_err(|e| spelling.named(e))?;
            return Ok(input.with_law(law));
        }
        let n = |k: &str| spelling.key(k);
        let why = if swept == Some(Swept::LambdaE) {
            format!("(or give {})", n("rf_bar"))
        } else {
            format!("(or give {} and {})", n("lambda_e"), n("rf_bar"))
        };
        let (z0, gamma) = match table_scales(&law, spelling)? {
            Some(own) => {
                for (name, given) in [("gamma", self.gamma), ("z0", self.z0)] {
                    if given.is_some() {
                        own.refuse(name, &n(name), name)?;
                    }
                }
                (Some(own.z0), Some(own.gamma))
            }
            None => (self.z0, self.gamma),
        };
        let need = |v, key| need(v, key, &why, spelling);
        let si = SiInput {
            et: need(et, "et")?,
            gamma: need(gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            z0: need(z0, "z0")?,
            t_pre: self.t_pre.unwrap_or(0.0),
            p: self.p.unwrap_or(0.0),
            nu,
        };
        let input = Input::from_si_named(si, &n).map_err(|e| spelling.named(e))?;
        Ok(input.with_law(law))
    }

    /// The SI input alone (for the Tabor parameters, without a law's
    /// range of λ).
    ///
    /// # Errors
    /// [`AppError::Named`] for a missing value, [`AppError::Parameter`]
    /// (spelled) for one out of range.
    pub fn si(&self, spelling: &dyn Spelling) -> Result<SiInput, AppError> {
        let why = "for the Tabor parameters";
        let need = |v, key| need(v, key, why, spelling);
        let si = SiInput {
            et: need(self.et, "et")?,
            gamma: need(self.gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            z0: need(self.z0, "z0")?,
            t_pre: self.t_pre.unwrap_or(0.0),
            p: self.p.unwrap_or(0.0),
            nu: self.nu.unwrap_or(DEFAULT_NU),
        };
        si.validate().map_err(|e| spelling.named(e.into()))?;
        Ok(si)
    }

    /// The sweep of `parameter` over `(from, to, points)` from these
    /// parameters, checked before any solve.
    ///
    /// # Errors
    /// As [`RawInput::resolve`], and for a bad range (spelled).
    pub fn sweep(
        &self,
        parameter: Swept,
        (from, to, points): (f64, f64, usize),
        spelling: &dyn Spelling,
    ) -> Result<SweepSpec, AppError> {
        let input = self.resolve(Some(parameter), spelling)?;
        let spec = SweepSpec {
            base: input.dimensionless,
            structure: input.structure,
            law: input.law,
            parameter,
            from,
            to,
            points,
        };
        check_points(points, &spelling.key("points"))?;
        spec.inputs().map_err(|e| spelling.named(e))?;
        Ok(spec)
    }
}
