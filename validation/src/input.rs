//! The parameters of a job as the user gave them (flags or TOML keys) and
//! the checks that they do not conflict, in messages that name them as
//! written ([`Naming`]).

use tabor_models::app::{Input, MacroJob, MacroSi, SweepSpec, Swept, DEFAULT_NU};
use tabor_models::jkr::MacroInput;
use tabor_models::tabor::{Dimensionless, SiInput};
use tabor_models::traction::LawSpec;

use crate::exit::JobError;
use crate::naming::Naming;

/// The first key of `keys` given a value.
fn first(keys: &[(&'static str, Option<f64>)]) -> Option<&'static str> {
    keys.iter().find(|(_, v)| v.is_some()).map(|(k, _)| *k)
}

/// Refuse SI and dimensionless keys given together, naming one of each
/// and listing both sets; the first dimensionless key given, if any.
fn exclusive(
    si: &[(&'static str, Option<f64>)],
    dimensionless: &[(&'static str, Option<f64>)],
    naming: Naming,
) -> Result<Option<&'static str>, JobError> {
    let list = |keys: &[(&str, Option<f64>)]| {
        keys.iter()
            .map(|(k, _)| naming.key(k))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let (Some(s), Some(d)) = (first(si), first(dimensionless)) {
        return Err(JobError::Input(format!(
            "{} and {} cannot be combined: give either the SI input ({}) or the dimensionless one ({})",
            naming.key(s),
            naming.key(d),
            list(si),
            list(dimensionless)
        )));
    }
    Ok(first(dimensionless))
}

/// The physical parameters of a micro job as given, each absent unless
/// the user wrote it (SI values already converted from their units).
#[derive(Clone, Debug, Default)]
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

    /// Refuse the swept parameter, or the SI input it replaces, given too.
    fn check_swept(&self, swept: Swept, naming: Naming) -> Result<(), JobError> {
        let given = |k: &str| {
            self.dimensionless_keys()
                .iter()
                .chain(&self.si_keys())
                .any(|(key, v)| *key == k && v.is_some())
        };
        match std::iter::once(swept.name())
            .chain(swept.si_name())
            .find(|k| given(k))
        {
            Some(key) => Err(JobError::Input(format!(
                "{} and {} cannot be combined: the sweep sets {}",
                naming.swept(swept),
                naming.key(key),
                swept.column()
            ))),
            None => Ok(()),
        }
    }

    /// The job input, for a sweep of `swept` if given (its λ then comes
    /// from the sweep and may not be given here).
    ///
    /// # Errors
    /// [`JobError::Input`] for conflicting or missing parameters or a bad
    /// law, a named [`JobError::Parameter`] for a value out of range.
    pub fn resolve(&self, swept: Option<Swept>, naming: Naming) -> Result<Input, JobError> {
        let n = |k: &str| naming.key(k);
        let law = match &self.law {
            Some(text) => naming.law(text).map_err(JobError::Input)?,
            None => LawSpec::default(),
        };
        let dimensionless = exclusive(&self.si_keys(), &self.dimensionless_keys(), naming)?;
        if let Some(swept) = swept {
            self.check_swept(swept, naming)?;
        }
        let nu = self.nu.unwrap_or(DEFAULT_NU);
        if let Some(d) = dimensionless {
            let need = |v: Option<f64>, key: &str| {
                v.ok_or_else(|| JobError::Input(format!("{} is required with {}", n(key), n(d))))
            };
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
            let input =
                Input::from_dimensionless(d).map_err(|e| JobError::from(e).named(naming))?;
            return Ok(input.with_law(law));
        }
        let alternative = if swept == Some(Swept::LambdaE) {
            format!("or give {}", n("rf_bar"))
        } else {
            format!("or give {} and {}", n("lambda_e"), n("rf_bar"))
        };
        let need = |v: Option<f64>, key: &str| {
            v.ok_or_else(|| JobError::Input(format!("{} is required ({alternative})", n(key))))
        };
        let si = SiInput {
            et: need(self.et, "et")?,
            gamma: need(self.gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            z0: need(self.z0, "z0")?,
            t_pre: self.t_pre.unwrap_or(0.0),
            p: self.p.unwrap_or(0.0),
            nu,
        };
        let input = Input::from_si_named(si, &n).map_err(|e| JobError::from(e).named(naming))?;
        Ok(input.with_law(law))
    }

    /// The sweep of `parameter` over `(from, to, points)` from these
    /// parameters, checked before any solve.
    ///
    /// # Errors
    /// As [`RawInput::resolve`], and for a bad range, named as the user wrote it.
    pub fn sweep(
        &self,
        parameter: Swept,
        (from, to, points): (f64, f64, usize),
        naming: Naming,
    ) -> Result<SweepSpec, JobError> {
        let input = self.resolve(Some(parameter), naming)?;
        let spec = SweepSpec {
            base: input.dimensionless,
            law: input.law,
            parameter,
            from,
            to,
            points,
        };
        tabor_models::app::check_points(points, &naming.key("points"))?;
        spec.inputs().map_err(|e| JobError::from(e).named(naming))?;
        Ok(spec)
    }
}

/// The parameters of a macro job as given: the dimensionless groups
/// (`gamma_bar`, `t_pre_bar`, `p_bar`, `alpha`) or SI quantities.
#[derive(Clone, Copy, Debug, Default)]
pub struct RawMacro {
    /// Γ = γ/Et.
    pub gamma_bar: Option<f64>,
    /// 𝒯_pre = T_pre/Et.
    pub t_pre_bar: Option<f64>,
    /// P = pR_s/Et.
    pub p_bar: Option<f64>,
    /// α = R_s/R_f.
    pub alpha: Option<f64>,
    /// Et, N/m.
    pub et: Option<f64>,
    /// γ, J/m².
    pub gamma: Option<f64>,
    /// R_s, m.
    pub rs: Option<f64>,
    /// R_f, m.
    pub rf: Option<f64>,
    /// T_pre, N/m.
    pub t_pre: Option<f64>,
    /// p, Pa.
    pub p: Option<f64>,
    /// ν (default 0.165).
    pub nu: Option<f64>,
}

impl RawMacro {
    /// The macro job.
    ///
    /// # Errors
    /// [`JobError::Input`] for conflicting or missing parameters, a named
    /// [`JobError::Parameter`] for a value out of range.
    pub fn resolve(&self, naming: Naming) -> Result<MacroJob, JobError> {
        let n = |k: &str| naming.key(k);
        let named = |e: tabor_models::app::AppError| JobError::from(e).named(naming);
        let dimensionless = [
            ("gamma_bar", self.gamma_bar),
            ("alpha", self.alpha),
            ("t_pre_bar", self.t_pre_bar),
            ("p_bar", self.p_bar),
        ];
        let si = [
            ("et", self.et),
            ("gamma", self.gamma),
            ("rs", self.rs),
            ("rf", self.rf),
            ("t_pre", self.t_pre),
            ("p", self.p),
        ];
        let nu = self.nu.unwrap_or(DEFAULT_NU);
        if let Some(d) = exclusive(&si, &dimensionless, naming)? {
            let need = |v: Option<f64>, key: &str| {
                v.ok_or_else(|| JobError::Input(format!("{} is required with {}", n(key), n(d))))
            };
            let input = MacroInput {
                gamma: need(self.gamma_bar, "gamma_bar")?,
                t_pre: self.t_pre_bar.unwrap_or(0.0),
                pressure: self.p_bar.unwrap_or(0.0),
                alpha: need(self.alpha, "alpha")?,
                nu,
            };
            return MacroJob::from_dimensionless(input).map_err(named);
        }
        let alternative = format!("or give {} and {}", n("gamma_bar"), n("alpha"));
        let need = |v: Option<f64>, key: &str| {
            v.ok_or_else(|| JobError::Input(format!("{} is required ({alternative})", n(key))))
        };
        let si = MacroSi {
            et: need(self.et, "et")?,
            gamma: need(self.gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            t_pre: self.t_pre.unwrap_or(0.0),
            p: self.p.unwrap_or(0.0),
            nu,
        };
        MacroJob::from_si_named(si, &n).map_err(named)
    }
}
