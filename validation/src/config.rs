//! `tabor run FILE.toml`: the same quantities as the command line, with
//! explicit units (`et = "340 N/m"`, `rs = "400 nm"`, `p = "2 kPa"`), or
//! dimensionless (`lambda_e`, `rf_bar`, …), and an optional sweep.

use std::path::Path;

use serde::Deserialize;

use tabor_models::app::{Input, Swept};

use crate::exit::JobError;
use crate::jobs::{pulloff, sweep};
use crate::naming::Naming;
use crate::units::{quantity, BENDING, LENGTH, MODULUS, PRESSURE, TENSION};
use tabor_models::app::given::RawInput;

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
law = "lj-3-9"        # traction law (optional): lj-3-9, lj:N,M, morse:RANGE,
                      # rydberg:RANGE or table:FILE.csv
# tol = 1e-6          # relative tolerance on F_c (optional; not with [sweep])

# force = "279.6 nN"  # a measured pull-off force: infer gamma instead (drop the
#                     # gamma line); values may carry an uncertainty,
#                     # et = "340 ± 20 N/m", z0 = "1 ± 5% nm"
# unknown = "gamma"   # or "et", "t-pre" (that key then omitted, gamma given)

# bending_stiffness = "1.4 eV"  # a plate instead of the membrane (N m, J, eV;
#                     # graphene's measured value); or thickness = "0.335 nm"
#                     # with young = "1 TPa" (D = E t^3/12(1-nu^2), Et = E t),
#                     # or dimensionless d_bar = D/(Et z0^2), lambda_d = gamma Rs^2/D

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
    et: Option<Quantity>,
    gamma: Option<Quantity>,
    rs: Option<Quantity>,
    rf: Option<Quantity>,
    z0: Option<Quantity>,
    t_pre: Option<Quantity>,
    p: Option<Quantity>,
    nu: Option<f64>,
    lambda_e: Option<f64>,
    lambda_t: Option<f64>,
    lambda_p: Option<f64>,
    rf_bar: Option<f64>,
    law: Option<String>,
    tol: Option<f64>,
    /// A plate's bending stiffness (`"1.4 eV"`, `"2.2e-19 N m"`).
    bending_stiffness: Option<Quantity>,
    /// A plate's thickness, with `young`.
    thickness: Option<Quantity>,
    /// Young's modulus, with `thickness`.
    young: Option<Quantity>,
    /// A plate's D̄ = D/(Et z0²).
    d_bar: Option<f64>,
    /// A plate's λ_D = γR_s²/D.
    lambda_d: Option<f64>,
    /// A measured pull-off force (`"279.6 nN"`): the file is an inversion.
    force: Option<Quantity>,
    /// What the inversion infers (`gamma`, `et`, `t-pre`).
    unknown: Option<String>,
    /// Optional sweep.
    pub sweep: Option<SweepConfig>,
}

/// The text of a quantity with its unit (`"340 N/m"`); anything else is
/// refused while parsing, with an example in the message.
#[derive(Debug)]
struct Quantity(String);

impl<'de> Deserialize<'de> for Quantity {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Text;
        impl serde::de::Visitor<'_> for Text {
            type Value = Quantity;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a quantity string such as \"340 N/m\"")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Quantity, E> {
                Ok(Quantity(v.to_string()))
            }
        }
        d.deserialize_str(Text)
    }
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

/// A TOML error as `FILE line L: KEY: message`, with serde's
/// "invalid type: integer `340`, expected a string" turned round into
/// "expected a string, found integer 340".
fn parse_error(path: &std::path::Path, text: &str, e: &toml::de::Error) -> String {
    let mut message = e.message().trim().to_string();
    if let Some(rest) = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))
    {
        if let Some((found, expected)) = rest.split_once(", expected ") {
            let expected = match expected {
                "f64" => "a number",
                "usize" => "a whole number",
                other => other,
            };
            message = format!("expected {expected}, found {}", found.replace('`', ""));
        }
    }
    let Some(span) = e.span() else {
        return format!("{}: {message}", path.display());
    };
    let start = span.start.min(text.len());
    let line = text[..start].matches('\n').count() + 1;
    let line_start = text[..start].rfind('\n').map_or(0, |k| k + 1);
    let line_text = text[line_start..].lines().next().unwrap_or("");
    let key = line_text
        .split_once('=')
        .map(|(k, _)| k.trim().to_string())
        .filter(|k| !k.is_empty() && !k.starts_with('[') && !message.contains(&format!("`{k}`")));
    // The table the line belongs to, from the last header above it.
    let table = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('[') && l.ends_with(']'))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    match (key, table) {
        (Some(k), Some(t)) => format!("{} line {line}: {t}.{k}: {message}", path.display()),
        (Some(k), None) => format!("{} line {line}: {k}: {message}", path.display()),
        (None, _) => format!("{} line {line}: {message}", path.display()),
    }
}

impl Config {
    /// Read and parse a file.
    ///
    /// # Errors
    /// [`JobError::Input`] for an unreadable file or malformed TOML (naming
    /// the line and the key).
    pub fn read(path: &std::path::Path) -> Result<Self, JobError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| JobError::Input(format!("{}: {e}", path.display())))?;
        toml::from_str(&text).map_err(|e| JobError::Input(parse_error(path, &text, &e)))
    }

    /// The parameters as given, converted from their units.
    ///
    /// # Errors
    /// [`JobError::Input`] for a bad unit.
    fn raw(&self) -> Result<RawInput, JobError> {
        let q = |v: &Option<Quantity>, name: &str, units: &[(&str, f64)]| {
            v.as_ref().map(|t| quantity(name, &t.0, units)).transpose()
        };
        Ok(RawInput {
            lambda_e: self.lambda_e,
            lambda_t: self.lambda_t,
            lambda_p: self.lambda_p,
            rf_bar: self.rf_bar,
            et: q(&self.et, "et", TENSION)?,
            gamma: q(&self.gamma, "gamma", TENSION)?,
            rs: q(&self.rs, "rs", LENGTH)?,
            rf: q(&self.rf, "rf", LENGTH)?,
            z0: q(&self.z0, "z0", LENGTH)?,
            t_pre: q(&self.t_pre, "t_pre", TENSION)?,
            p: q(&self.p, "p", PRESSURE)?,
            nu: self.nu,
            law: self.law.clone(),
            bending_stiffness: q(&self.bending_stiffness, "bending_stiffness", BENDING)?,
            thickness: q(&self.thickness, "thickness", LENGTH)?,
            young: q(&self.young, "young", MODULUS)?,
            d_bar: self.d_bar,
            lambda_d: self.lambda_d,
        })
    }

    /// The inversion of a file with `force`: every quantity with its unit
    /// and optionally an uncertainty (`et = "340 ± 20 N/m"`).
    ///
    /// # Errors
    /// [`JobError::Input`] for an unknown `unknown` or a dimensionless key.
    fn infer(&self) -> Result<crate::infer_input::RawInfer, JobError> {
        use tabor_models::app::infer::Field;
        let dimensionless = [
            ("lambda_e", self.lambda_e),
            ("lambda_t", self.lambda_t),
            ("lambda_p", self.lambda_p),
            ("rf_bar", self.rf_bar),
        ];
        if let Some((key, _)) = dimensionless.iter().find(|(_, v)| v.is_some()) {
            return Err(JobError::Input(format!(
                "force and {key} cannot be combined: an inversion takes SI quantities with units"
            )));
        }
        let unknown = self
            .unknown
            .as_deref()
            .map(str::parse)
            .transpose()
            .map_err(|e| JobError::Input(format!("unknown = {e}")))?;
        let texts = [
            (Field::Et, &self.et),
            (Field::Gamma, &self.gamma),
            (Field::Rs, &self.rs),
            (Field::Rf, &self.rf),
            (Field::Z0, &self.z0),
            (Field::TPre, &self.t_pre),
            (Field::P, &self.p),
        ];
        let mut values: Vec<(Field, String)> = texts
            .into_iter()
            .filter_map(|(f, q)| q.as_ref().map(|q| (f, q.0.clone())))
            .collect();
        if let Some(nu) = self.nu {
            values.push((Field::Nu, nu.to_string()));
        }
        Ok(crate::infer_input::RawInfer {
            force: self.force.as_ref().map(|q| q.0.clone()),
            values,
            unknown,
            law: self.law.clone(),
            tol: self.tol,
            unit_optional: false,
            bending_stiffness: self.bending_stiffness.as_ref().map(|q| q.0.clone()),
        })
    }

    /// The pull-off input of a file without `[sweep]`.
    ///
    /// # Errors
    /// [`JobError::Input`] for a missing or conflicting key, a bad unit or
    /// law, [`JobError::Parameter`] under its key's name for a value out of
    /// range.
    pub fn input(&self) -> Result<Input, JobError> {
        let input = self.raw()?.resolve(None, &Naming::Toml)?;
        match self.tol {
            None => Ok(input),
            Some(tol) => Ok(input
                .with_tolerance(tol)
                .map_err(|e| JobError::from(e).named(Naming::Toml))?),
        }
    }
}

impl SweepConfig {
    /// The swept parameter.
    ///
    /// # Errors
    /// [`JobError::Input`] for an unknown name.
    pub fn swept(&self) -> Result<Swept, JobError> {
        self.parameter
            .parse()
            .map_err(|e| JobError::Input(format!("sweep.parameter = {e}")))
    }
}

/// `tabor run FILE`: the pull-off (table, or JSON), or the file's sweep;
/// bad input is reported as `FILE: message`, under the file's key names.
///
/// # Errors
/// [`JobError`] as for the command line's jobs.
pub fn run_file(path: &Path, json: bool) -> Result<(), JobError> {
    let config = Config::read(path)?;
    let in_file = |e: JobError| match e.named(Naming::Toml) {
        JobError::Input(m) => JobError::Input(format!("{}: {m}", path.display())),
        JobError::Parameter(p) => JobError::Input(format!("{}: {p}", path.display())),
        other => other,
    };
    if config.force.is_some() {
        if config.sweep.is_some() {
            return Err(in_file(JobError::Input(
                "force and [sweep] cannot be combined: a file is an inversion or a sweep".into(),
            )));
        }
        let raw = config.infer().map_err(in_file)?;
        return crate::jobs::infer::run(&raw, (None, None), json, Naming::Toml).map_err(in_file);
    }
    if config.unknown.is_some() {
        return Err(in_file(JobError::Input(
            "unknown needs force (the measured pull-off force to invert)".into(),
        )));
    }
    let Some(s) = &config.sweep else {
        let input = config.input().map_err(in_file)?;
        return match json {
            true => pulloff::json(&input),
            false => pulloff::table(&input).map(drop),
        };
    };
    if config.tol.is_some() {
        return Err(in_file(JobError::Input(
            "tol and [sweep] cannot be combined: sweeps run at the default tolerance".into(),
        )));
    }
    let raw = config.raw().map_err(in_file)?;
    let spec = raw
        .sweep(
            s.swept().map_err(in_file)?,
            (s.from, s.to, s.points),
            &Naming::Toml,
        )
        .map_err(|e| in_file(e.into()))?;
    let out = Path::new(&s.out);
    sweep::checked(&spec, out, (s.jobs, json), Naming::Toml).map_err(in_file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn example_parses_to_the_graphene_case() {
        let config: Config = toml::from_str(EXAMPLE).unwrap();
        let input = config.input().unwrap();
        assert_eq!(input.law, tabor_models::traction::LawSpec::Lj39);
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
        // A bending stiffness in eV, J or N m (units of two words).
        let ev = quantity("bending_stiffness", "1.4 eV", BENDING).unwrap();
        assert!((ev - 2.243_047_287_6e-19).abs() < 1e-28, "{ev}");
        assert_eq!(
            quantity("bending_stiffness", "2.2e-19 J", BENDING).unwrap(),
            2.2e-19
        );
        assert_eq!(
            quantity("bending_stiffness", "2.2e-19 N m", BENDING).unwrap(),
            2.2e-19
        );
        let e = quantity("bending_stiffness", "1.4 kcal", BENDING)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bending_stiffness") && e.contains("kcal") && e.contains("eV"),
            "{e}"
        );
    }
}
