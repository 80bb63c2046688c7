//! Quantities as users write them: a number with a unit (`"400 nm"`,
//! `"279.6 nN"`), optionally with a standard uncertainty (`"340 ± 20"`,
//! `"340 ± 5%"`), read into SI values. Used by the TOML files, `tabor infer`
//! and its batch CSV.

use crate::exit::JobError;

/// Units accepted for each kind of quantity, with their factor to SI: lengths.
pub const LENGTH: &[(&str, f64)] = &[
    ("m", 1.0),
    ("mm", 1e-3),
    ("um", 1e-6),
    ("µm", 1e-6),
    ("nm", 1e-9),
];
/// Tensions, stiffnesses and adhesion energies (N/m = J/m²).
pub const TENSION: &[(&str, f64)] = &[
    ("N/m", 1.0),
    ("mN/m", 1e-3),
    ("J/m2", 1.0),
    ("J/m^2", 1.0),
    ("mJ/m2", 1e-3),
    ("mJ/m^2", 1e-3),
];
/// Pressures.
pub const PRESSURE: &[(&str, f64)] = &[("Pa", 1.0), ("kPa", 1e3), ("MPa", 1e6), ("GPa", 1e9)];

/// Young's moduli (a plate's `young`).
pub const MODULUS: &[(&str, f64)] = &[("Pa", 1.0), ("MPa", 1e6), ("GPa", 1e9), ("TPa", 1e12)];

/// Bending stiffnesses (N·m = J; graphene's is quoted as 1.4 eV).
pub const BENDING: &[(&str, f64)] = &[
    ("N m", 1.0),
    ("N·m", 1.0),
    ("Nm", 1.0),
    ("J", 1.0),
    ("eV", tabor_models::app::ELECTRONVOLT),
];

/// Forces (the measured pull-off force of `tabor infer`).
pub const FORCE: &[(&str, f64)] = &[
    ("N", 1.0),
    ("mN", 1e-3),
    ("uN", 1e-6),
    ("µN", 1e-6),
    ("nN", 1e-9),
    ("pN", 1e-12),
];

pub use tabor_models::app::given::Uncertain;

/// Parse `"<number> [± <number>[%]] [<unit>]"` for field `name`: the
/// uncertainty as `±` or `+-` (`"340 ± 20 N/m"`, `"340+-20"`), absolute in
/// the value's unit or relative with `%` (`"340 ± 5% N/m"`); the unit one
/// of `units`, required unless `unit_optional` (a bare number is then SI).
///
/// # Errors
/// [`JobError::Input`] naming the field, the text and the allowed units.
pub fn uncertain(
    name: &str,
    text: &str,
    units: &[(&str, f64)],
    unit_optional: bool,
) -> Result<Uncertain, JobError> {
    let allowed = units.iter().map(|u| u.0).collect::<Vec<_>>().join(", ");
    let shape = if unit_optional {
        "<number> [± <number>[%]] [<unit>]"
    } else {
        "<number> [± <number>[%]] <unit>"
    };
    let spaced = text
        .replace("+-", " ± ")
        .replace('±', " ± ")
        .replace('%', " % ");
    let tokens: Vec<&str> = spaced.split_whitespace().collect();
    let bad = || {
        JobError::Input(format!(
            "{name} = \"{text}\" must be \"{shape}\" (units: {allowed})"
        ))
    };
    let number = |t: &str| {
        t.parse::<f64>()
            .map_err(|_| JobError::Input(format!("{name} = \"{text}\": `{t}` is not a number")))
    };
    let (&first, mut rest) = tokens.split_first().ok_or_else(bad)?;
    let value = number(first)?;
    let mut sigma = (0.0, false);
    if let ["±", s, tail @ ..] = rest {
        sigma.0 = number(s)?;
        rest = tail;
        if let ["%", tail @ ..] = rest {
            sigma.1 = true;
            rest = tail;
        }
    }
    // A unit may have words (`N m`).
    let unit = rest.join(" ");
    let factor = match rest {
        [] if unit_optional => 1.0,
        [_, ..] => units
            .iter()
            .find(|u| u.0 == unit)
            .map(|u| u.1)
            .ok_or_else(|| {
                JobError::Input(format!(
                    "{name} = \"{text}\": unknown unit `{unit}` (allowed: {allowed})"
                ))
            })?,
        _ => return Err(bad()),
    };
    if !(sigma.0 >= 0.0 && sigma.0.is_finite()) {
        return Err(JobError::Input(format!(
            "{name} = \"{text}\": the uncertainty {} is outside [0, inf)",
            sigma.0
        )));
    }
    let sigma = if sigma.1 {
        (value * factor).abs() * sigma.0 / 100.0
    } else {
        sigma.0 * factor
    };
    Ok(Uncertain {
        value: value * factor,
        sigma,
    })
}

/// Parse `"<number> <unit>"` for field `name` (no uncertainty: only
/// `tabor infer` reads one, see [`uncertain`]).
///
/// # Errors
/// [`JobError::Input`] naming the field, the text and the allowed units.
pub fn quantity(name: &str, text: &str, units: &[(&str, f64)]) -> Result<f64, JobError> {
    let q = uncertain(name, text, units, false)?;
    if q.sigma != 0.0 {
        return Err(JobError::Input(format!(
            "{name} = \"{text}\": an uncertainty is only read by infer (a file with `force`)"
        )));
    }
    Ok(q.value)
}
