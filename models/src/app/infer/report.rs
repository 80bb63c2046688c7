//! The result of one inversion and its JSON: the unknown's keys carry its
//! name (`gamma`, `gamma_error`, `gamma_sigma`, `dgamma_dz0`; `et…` or
//! `t_pre…` when another unknown is inferred).

use serde::ser::{SerializeMap, Serializer};

use super::sensitivity::Sensitivity;
use super::solve::Solved;
use super::{InferSpec, Unknown};
use crate::micro::Geometry;
use crate::tabor::Regime;
use crate::traction::LawSpec;

/// The inferred unknown with its errors and the pull-off at the root.
#[derive(Clone, Debug)]
pub struct InferReport {
    /// What was inferred.
    pub unknown: Unknown,
    /// Its value (SI).
    pub value: f64,
    /// Its numerical error (F_c's error bar and the root's bracket).
    pub value_error: f64,
    /// Its standard uncertainty propagated from the inputs' σ (linearised).
    pub value_sigma: f64,
    /// Its derivative with respect to z0 (per m).
    pub dvalue_dz0: f64,
    /// Derivatives with respect to the inputs with a σ (and z0, force).
    pub sensitivities: Vec<Sensitivity>,
    /// `F/(2πR_s)`, the DMT/Bradley γ of the same force.
    pub gamma_dmt: f64,
    /// `F/(πR_s)`, the JKR-type γ of the same force.
    pub gamma_jkr: f64,
    /// The combined λ at the root.
    pub lambda: f64,
    /// λ_E, λ_T, λ_p at the root (infinite: absent).
    pub sub: [f64; 3],
    /// λ_D at the root, for a plate.
    pub lambda_d: Option<f64>,
    /// The regime label of λ.
    pub regime: &'static str,
    /// F_c at the root, in units of πγR_s.
    pub f_c: f64,
    /// Its error estimate.
    pub f_c_error: f64,
    /// The mesh layout at the root.
    pub geometry: Geometry,
    /// The measured force, N, and its σ.
    pub force: (f64, f64),
    /// The law.
    pub law: LawSpec,
    /// The tolerance on F_c.
    pub tolerance: f64,
    /// Pull-offs computed.
    pub pull_offs: usize,
    /// Wall time, s.
    pub seconds: f64,
}

impl InferReport {
    /// The report of `solved` for `spec`.
    pub fn new(
        spec: &InferSpec,
        solved: &Solved,
        sensitivities: Vec<Sensitivity>,
        pull_offs: usize,
        started: std::time::Instant,
    ) -> Self {
        let sigma = sensitivities
            .iter()
            .map(|s| s.contribution * s.contribution)
            .sum::<f64>()
            .sqrt();
        let dvalue_dz0 = sensitivities
            .iter()
            .find(|s| s.input == "z0")
            .map_or(f64::NAN, |s| s.derivative);
        let at = &solved.at;
        let classical = spec.force / (std::f64::consts::PI * spec.known.rs);
        Self {
            unknown: spec.unknown,
            value: solved.value,
            value_error: solved.value_error,
            value_sigma: sigma,
            dvalue_dz0,
            sensitivities,
            gamma_dmt: classical / 2.0,
            gamma_jkr: classical,
            lambda: at.lambda,
            lambda_d: at.lambda_d,
            sub: at.sub,
            regime: Regime::of(at.lambda).label(),
            f_c: at.f_c,
            f_c_error: at.f_c_error,
            geometry: at.geometry,
            force: (spec.force, spec.force_sigma),
            law: spec.law.clone(),
            tolerance: spec.tolerance,
            pull_offs,
            seconds: started.elapsed().as_secs_f64(),
        }
    }

    /// The unknown's name in keys (`gamma`, `et`, `t_pre`).
    pub fn name(&self) -> &'static str {
        self.unknown.field().name()
    }
}

impl serde::Serialize for InferReport {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let name = self.name();
        let finite = |v: f64| v.is_finite().then_some(v);
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("unknown", name)?;
        m.serialize_entry(name, &self.value)?;
        m.serialize_entry(&format!("{name}_error"), &self.value_error)?;
        m.serialize_entry(&format!("{name}_sigma"), &self.value_sigma)?;
        m.serialize_entry(&format!("d{name}_dz0"), &finite(self.dvalue_dz0))?;
        m.serialize_entry("gamma_dmt", &self.gamma_dmt)?;
        m.serialize_entry("gamma_jkr", &self.gamma_jkr)?;
        let structure = if self.lambda_d.is_some() {
            "plate"
        } else {
            "membrane"
        };
        m.serialize_entry("structure", structure)?;
        m.serialize_entry("lambda", &self.lambda)?;
        m.serialize_entry("lambda_E", &self.sub[0])?;
        m.serialize_entry("lambda_T", &finite(self.sub[1]))?;
        m.serialize_entry("lambda_p", &finite(self.sub[2]))?;
        m.serialize_entry("lambda_D", &self.lambda_d)?;
        m.serialize_entry("regime", self.regime)?;
        m.serialize_entry("F_c", &self.f_c)?;
        m.serialize_entry("F_c_error", &self.f_c_error)?;
        m.serialize_entry("geometry", &self.geometry)?;
        m.serialize_entry("force_N", &self.force.0)?;
        m.serialize_entry("force_sigma_N", &self.force.1)?;
        m.serialize_entry("sensitivities", &self.sensitivities)?;
        m.serialize_entry("law", &self.law)?;
        m.serialize_entry("tolerance", &self.tolerance)?;
        m.serialize_entry("pull_offs", &self.pull_offs)?;
        m.serialize_entry("seconds", &self.seconds)?;
        m.end()
    }
}
