//! `tabor run FILE.toml`: the same quantities as the command line, with
//! explicit units (`et = "340 N/m"`, `rs = "400 nm"`, `p = "2 kPa"`), or
//! dimensionless (`lambda_e`, `rf_bar`, …), and an optional sweep.

use serde::Deserialize;
use tabor_models::tabor::SiInput;

use crate::run::{Input, JobError, Swept};

/// The commented template printed by `tabor example-config`.
pub const EXAMPLE: &str = r#"# tabor configuration. Quantities carry units; give either the SI block
# (et, gamma, rs, rf, z0 and optionally t_pre, p, nu) or the dimensionless
# one (lambda_e, rf_bar and optionally lambda_t, lambda_p, nu).

et = "340 N/m"        # in-plane stiffness Et (N/m, mN/m)
gamma = "0.2125 J/m2" # adhesion energy (J/m2, mJ/m2, N/m)
rs = "400 nm"         # sphere radius (m, mm, um, nm)
rf = "2 um"           # membrane (hole) radius
z0 = "1 nm"           # LJ equilibrium spacing
t_pre = "0 N/m"       # pretension (optional)
p = "0 Pa"            # pressure (Pa, kPa, MPa; optional)
nu = 0.165            # Poisson ratio (optional, graphene)

# lambda_e = 10.0     # dimensionless input instead of the block above
# rf_bar = 100.0
# lambda_t = 100.0
# lambda_p = 10.0

# [sweep]             # optional: F_c along a log-spaced range
# parameter = "lambda-e"   # lambda-e, lambda-t or lambda-p
# from = 0.01
# to = 1.0
# points = 11
# out = "sweep.csv"
# jobs = 2                 # optional: parallel pieces (default: all cores)
"#;

/// A parsed configuration file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    et: Option<String>,
    gamma: Option<String>,
    rs: Option<String>,
    rf: Option<String>,
    z0: Option<String>,
    t_pre: Option<String>,
    p: Option<String>,
    nu: Option<f64>,
    lambda_e: Option<f64>,
    lambda_t: Option<f64>,
    lambda_p: Option<f64>,
    rf_bar: Option<f64>,
    /// Optional sweep.
    pub sweep: Option<SweepConfig>,
}

/// The `[sweep]` table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepConfig {
    /// `lambda-e`, `lambda-t` or `lambda-p`.
    pub parameter: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points.
    pub points: usize,
    /// CSV output.
    pub out: String,
    /// Parallel jobs (default: all cores).
    #[serde(default)]
    pub jobs: Option<usize>,
}

/// Units accepted for each kind of quantity, with their factor to SI.
const LENGTH: &[(&str, f64)] = &[
    ("m", 1.0),
    ("mm", 1e-3),
    ("um", 1e-6),
    ("µm", 1e-6),
    ("nm", 1e-9),
];
const TENSION: &[(&str, f64)] = &[
    ("N/m", 1.0),
    ("mN/m", 1e-3),
    ("J/m2", 1.0),
    ("J/m^2", 1.0),
    ("mJ/m2", 1e-3),
    ("mJ/m^2", 1e-3),
];
const PRESSURE: &[(&str, f64)] = &[("Pa", 1.0), ("kPa", 1e3), ("MPa", 1e6), ("GPa", 1e9)];

/// Parse `"<number> <unit>"` for field `name`.
///
/// # Errors
/// [`JobError::Input`] naming the field, the text and the allowed units.
pub fn quantity(name: &str, text: &str, units: &[(&str, f64)]) -> Result<f64, JobError> {
    let allowed = units.iter().map(|u| u.0).collect::<Vec<_>>().join(", ");
    let mut parts = text.split_whitespace();
    let (Some(number), Some(unit), None) = (parts.next(), parts.next(), parts.next()) else {
        return Err(JobError::Input(format!(
            "{name} = \"{text}\" must be \"<number> <unit>\" (units: {allowed})"
        )));
    };
    let value: f64 = number
        .parse()
        .map_err(|_| JobError::Input(format!("{name} = \"{text}\": `{number}` is not a number")))?;
    let factor = units
        .iter()
        .find(|u| u.0 == unit)
        .map(|u| u.1)
        .ok_or_else(|| {
            JobError::Input(format!(
                "{name} = \"{text}\": unknown unit `{unit}` (allowed: {allowed})"
            ))
        })?;
    Ok(value * factor)
}

impl Config {
    /// Read and parse a file.
    ///
    /// # Errors
    /// [`JobError::Input`] for an unreadable file or malformed TOML.
    pub fn read(path: &std::path::Path) -> Result<Self, JobError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| JobError::Input(format!("{}: {e}", path.display())))?;
        toml::from_str(&text)
            .map_err(|e| JobError::Input(format!("{}: {}", path.display(), e.message())))
    }

    /// The job input.
    ///
    /// # Errors
    /// [`JobError::Input`] for a missing field, a bad unit or a value out of range.
    pub fn input(&self) -> Result<Input, JobError> {
        let nu = self.nu.unwrap_or(0.165);
        if let Some(lambda_e) = self.lambda_e {
            let si = [&self.et, &self.gamma, &self.rs, &self.rf, &self.z0];
            return Input::from_lambdas(
                lambda_e,
                self.lambda_t,
                self.lambda_p,
                self.rf_bar,
                nu,
                ("rf_bar", "lambda_e"),
                si.iter().any(|v| v.is_some()),
            );
        }
        let need =
            |v: &Option<String>, name: &str, units: &[(&str, f64)]| -> Result<f64, JobError> {
                let text = v.as_deref().ok_or_else(|| {
                    JobError::Input(format!("{name} is required (or give lambda_e and rf_bar)"))
                })?;
                quantity(name, text, units)
            };
        let optional =
            |v: &Option<String>, name: &str, units: &[(&str, f64)]| -> Result<f64, JobError> {
                v.as_deref().map_or(Ok(0.0), |t| quantity(name, t, units))
            };
        Input::from_si(SiInput {
            et: need(&self.et, "et", TENSION)?,
            gamma: need(&self.gamma, "gamma", TENSION)?,
            rs: need(&self.rs, "rs", LENGTH)?,
            rf: need(&self.rf, "rf", LENGTH)?,
            z0: need(&self.z0, "z0", LENGTH)?,
            t_pre: optional(&self.t_pre, "t_pre", TENSION)?,
            p: optional(&self.p, "p", PRESSURE)?,
            nu,
        })
    }
}

impl SweepConfig {
    /// The swept parameter.
    ///
    /// # Errors
    /// [`JobError::Input`] for an unknown name.
    pub fn swept(&self) -> Result<Swept, JobError> {
        match self.parameter.as_str() {
            "lambda-e" => Ok(Swept::LambdaE),
            "lambda-t" => Ok(Swept::LambdaT),
            "lambda-p" => Ok(Swept::LambdaP),
            other => Err(JobError::Input(format!(
                "sweep.parameter = \"{other}\" is not one of lambda-e, lambda-t, lambda-p"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn example_parses_to_the_graphene_case() {
        let config: Config = toml::from_str(EXAMPLE).unwrap();
        let input = config.input().unwrap();
        assert!((input.dimensionless.lambda_e - 10.0).abs() < 1e-9);
        assert!((input.dimensionless.rf_bar - 100.0).abs() < 1e-9);
    }

    #[test]
    fn units_convert_and_errors_name_the_field() {
        assert_eq!(quantity("p", "2 kPa", PRESSURE).unwrap(), 2e3);
        assert!((quantity("rs", "400 nm", LENGTH).unwrap() - 4e-7).abs() < 1e-20);
        let e = quantity("rs", "4 furlong", LENGTH).unwrap_err().to_string();
        assert!(
            e.contains("rs") && e.contains("furlong") && e.contains("nm"),
            "{e}"
        );
        assert!(quantity("rs", "400nm", LENGTH).is_err());
    }
}
