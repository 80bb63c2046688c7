//! The parameters of a job as the user gave them (flags or TOML keys), the
//! checks that they do not conflict, and messages that name them as written.

use tabor_models::error::ParameterError;
use tabor_models::tabor::{Dimensionless, SiInput};

use crate::run::{Input, JobError, Swept};

/// How the user wrote the parameters: command-line flags (`--lambda-e`,
/// `--from`) or TOML keys (`lambda_e`, `sweep.from`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Naming {
    /// Command-line flags.
    Cli,
    /// Keys of a configuration file.
    Toml,
}

/// Keys of the `[sweep]` table (flags of `tabor sweep`).
const SWEEP_KEYS: &[&str] = &["parameter", "from", "to", "points", "out", "jobs"];
/// Every other key the user can write, under its library name.
const KEYS: &[&str] = &[
    "lambda_e", "lambda_t", "lambda_p", "rf_bar", "et", "gamma", "rs", "rf", "z0", "t_pre", "p",
    "nu", "alpha", "a_max", "h_max",
];

impl Naming {
    /// The user's name of the library's parameter `name` (`lambda_e` →
    /// `--lambda-e` or `lambda_e`, `from` → `--from` or `sweep.from`);
    /// other names are returned unchanged.
    pub fn key(self, name: &str) -> String {
        let sweep = SWEEP_KEYS.contains(&name);
        if !sweep && !KEYS.contains(&name) {
            return name.to_string();
        }
        match self {
            Self::Cli => format!("--{}", name.replace('_', "-")),
            Self::Toml if sweep => format!("sweep.{name}"),
            Self::Toml => name.to_string(),
        }
    }

    /// `p` under the user's name of its parameter.
    pub fn parameter(self, p: ParameterError) -> ParameterError {
        ParameterError {
            name: self.key(&p.name),
            ..p
        }
    }

    /// How the user chose the swept parameter.
    fn swept(self, swept: Swept) -> String {
        match self {
            Self::Cli => format!("sweep {}", swept.flag()),
            Self::Toml => format!("sweep.parameter = \"{}\"", swept.flag()),
        }
    }
}

/// A value as the messages of [`ParameterError`] show it: plain for zero,
/// non-finite values and 1e-4 ≤ |v| < 1e15, in exponent notation otherwise.
pub fn readable(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// The physical parameters as given, each absent unless the user wrote it
/// (SI values already converted from their units).
#[derive(Clone, Copy, Debug, Default)]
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
}

/// Default Poisson ratio (graphene).
pub const DEFAULT_NU: f64 = 0.165;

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

    /// The job input, for a sweep of `swept` if given (its λ then comes
    /// from the sweep and may not be given here).
    ///
    /// # Errors
    /// [`JobError::Input`] for conflicting or missing parameters, a named
    /// [`JobError::Parameter`] for a value out of range.
    pub fn resolve(&self, swept: Option<Swept>, naming: Naming) -> Result<Input, JobError> {
        let n = |k: &str| naming.key(k);
        let list = |keys: &[(&str, Option<f64>)]| {
            keys.iter()
                .map(|(k, _)| n(k))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let first = |keys: &[(&'static str, Option<f64>)]| {
            keys.iter().find(|(_, v)| v.is_some()).map(|(k, _)| *k)
        };
        let (dimensionless, si) = (self.dimensionless_keys(), self.si_keys());
        if let (Some(s), Some(d)) = (first(&si), first(&dimensionless)) {
            return Err(JobError::Input(format!(
                "{} and {} cannot be combined: give either the SI input ({}) or the dimensionless one ({})",
                n(s),
                n(d),
                list(&si),
                list(&dimensionless)
            )));
        }
        if let Some(swept) = swept {
            let (own, si_key) = match swept {
                Swept::LambdaE => ("lambda_e", None),
                Swept::LambdaT => ("lambda_t", Some("t_pre")),
                Swept::LambdaP => ("lambda_p", Some("p")),
            };
            let given = |k: &str| {
                dimensionless
                    .iter()
                    .chain(&si)
                    .any(|(key, v)| *key == k && v.is_some())
            };
            for key in std::iter::once(own).chain(si_key) {
                if given(key) {
                    return Err(JobError::Input(format!(
                        "{} and {} cannot be combined: the sweep sets {}",
                        naming.swept(swept),
                        n(key),
                        swept.column()
                    )));
                }
            }
        }
        let nu = self.nu.unwrap_or(DEFAULT_NU);
        if let Some(d) = first(&dimensionless) {
            let swept_e = swept == Some(Swept::LambdaE);
            let need = |v: Option<f64>, key: &str| {
                v.ok_or_else(|| JobError::Input(format!("{} is required with {}", n(key), n(d))))
            };
            let d = Dimensionless {
                // The swept λ is set by the sweep; 1 stands in until then.
                lambda_e: if swept_e {
                    1.0
                } else {
                    need(self.lambda_e, "lambda_e")?
                },
                lambda_t: self.lambda_t.unwrap_or(f64::INFINITY),
                lambda_p: self.lambda_p.unwrap_or(f64::INFINITY),
                rf_bar: need(self.rf_bar, "rf_bar")?,
                nu,
            };
            return Input::from_dimensionless(d).map_err(|e| e.named(naming));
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
        si.validate()
            .map_err(|p| JobError::Parameter(naming.parameter(p)))?;
        si.to_dimensionless()
            .map_err(|p| JobError::Input(derived(&si, p, naming)))?;
        Input::from_si(si)
    }
}

/// Reference SI values (the graphene example, with a pretension and a
/// pressure) against which the input that pushed a derived λ out of range
/// is picked.
const REFERENCE: [(&str, f64); 7] = [
    ("et", 340.0),
    ("gamma", 0.2125),
    ("rs", 400e-9),
    ("rf", 2e-6),
    ("z0", 1e-9),
    ("t_pre", 0.1),
    ("p", 1e4),
];

/// The message for a dimensionless parameter derived from valid SI input
/// but out of range: its name, the inputs it comes from, and the one whose
/// departure from the [`REFERENCE`] moves it furthest that way.
fn derived(si: &SiInput, p: ParameterError, naming: Naming) -> String {
    // Exponents of the inputs in (4.15)–(4.17) and 𝓡_f = R_f/√(z0 R_s).
    let (name, powers): (&str, &[(&str, f64)]) = match p.name.as_str() {
        "lambda_e" => (
            "lambda_E",
            &[("et", -0.5), ("gamma", 0.5), ("rs", 1.0), ("z0", -1.0)],
        ),
        "lambda_t" => (
            "lambda_T",
            &[("gamma", 1.0), ("rs", 1.0), ("t_pre", -1.0), ("z0", -1.0)],
        ),
        "lambda_p" => (
            "lambda_p",
            &[
                ("et", -1.0 / 3.0),
                ("gamma", 1.0),
                ("rs", 1.0),
                ("rf", -2.0 / 3.0),
                ("z0", -1.0),
                ("p", -2.0 / 3.0),
            ],
        ),
        "rf_bar" => ("rf_bar", &[("rf", 1.0), ("z0", -0.5), ("rs", -0.5)]),
        _ => return naming.parameter(p).to_string(),
    };
    let value = |key: &str| match key {
        "et" => si.et,
        "gamma" => si.gamma,
        "rs" => si.rs,
        "rf" => si.rf,
        "z0" => si.z0,
        "t_pre" => si.t_pre,
        _ => si.p,
    };
    let reference = |key: &str| REFERENCE.iter().find(|r| r.0 == key).map_or(1.0, |r| r.1);
    // Too large (or NaN) is pushed up by a positive contribution, too small by a negative one.
    let up = p.value.is_nan() || p.value > 1.0;
    let pushes = |(key, power): &(&str, f64)| {
        let c = power * (value(key) / reference(key)).ln();
        if up {
            c
        } else {
            -c
        }
    };
    let culprit = powers
        .iter()
        .max_by(|a, b| pushes(a).total_cmp(&pushes(b)))
        .map_or("", |(k, _)| *k);
    let from = powers
        .iter()
        .map(|(k, _)| naming.key(k))
        .collect::<Vec<_>>()
        .join(", ");
    let message = ParameterError {
        name: format!("{name} (derived from {from})"),
        ..p
    };
    format!(
        "{message}; check {} = {}",
        naming.key(culprit),
        readable(value(culprit))
    )
}
