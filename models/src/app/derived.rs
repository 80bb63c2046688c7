//! The message for a dimensionless parameter derived from valid SI input
//! but out of range: which inputs it comes from, and which one to check.

use crate::error::{readable, ParameterError};
use crate::tabor::SiInput;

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

/// Exponents of the SI inputs in (4.15)–(4.17) and 𝓡_f = R_f/√(z0 R_s),
/// with the name the message gives the derived parameter.
fn powers(name: &str) -> Option<(&'static str, &'static [(&'static str, f64)])> {
    Some(match name {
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
        _ => return None,
    })
}

/// The SI value of `key` in `si`.
fn value(si: &SiInput, key: &str) -> f64 {
    match key {
        "et" => si.et,
        "gamma" => si.gamma,
        "rs" => si.rs,
        "rf" => si.rf,
        "z0" => si.z0,
        "t_pre" => si.t_pre,
        _ => si.p,
    }
}

/// `p` (a λ or 𝓡_f derived from `si`) as a message naming the inputs it
/// comes from and the one whose departure from the [`REFERENCE`] moves it
/// furthest the wrong way; `key` gives the caller's name of an SI input.
pub(super) fn derived(si: &SiInput, p: ParameterError, key: &dyn Fn(&str) -> String) -> String {
    let Some((name, powers)) = powers(&p.name) else {
        return ParameterError {
            name: key(&p.name),
            ..p
        }
        .to_string();
    };
    let reference = |k: &str| REFERENCE.iter().find(|r| r.0 == k).map_or(1.0, |r| r.1);
    // Too large (or NaN) is pushed up by a positive contribution, too small by a negative one.
    let up = p.value.is_nan() || p.value > 1.0;
    let pushes = |(k, power): &(&str, f64)| {
        let c = power * (value(si, k) / reference(k)).ln();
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
        .map(|(k, _)| key(k))
        .collect::<Vec<_>>()
        .join(", ");
    let message = ParameterError {
        name: format!("{name} (derived from {from})"),
        ..p
    };
    format!(
        "{message}; check {} = {}",
        key(culprit),
        readable(value(si, culprit))
    )
}
