//! What every figure tabor draws shares: the colour-blind-safe palette,
//! decade labels of log axes, SVG text escaping and writing a finished
//! SVG (or HTML) text safely. [`heatmap`] draws maps (with [`contour`]'s
//! level lines); [`crate::plot`] draws line plots; [`html`] writes the
//! one-page reports; [`plate`] is `tabor figure plate`.

pub mod contour;
pub mod heatmap;
pub mod html;
pub mod plate;
mod ticks;

pub use ticks::{decade_label, log_tick_label};

use std::io::Write;
use std::path::Path;

use crate::exit::JobError;

/// The Okabe–Ito palette (Okabe & Ito 2008, "Color universal design"),
/// without its black and yellow: distinguishable under every common colour
/// vision deficiency and readable on white.
pub const OKABE_ITO: [(u8, u8, u8); 6] = [
    (0, 114, 178),   // blue
    (213, 94, 0),    // vermillion
    (0, 158, 115),   // bluish green
    (204, 121, 167), // reddish purple
    (86, 180, 233),  // sky blue
    (230, 159, 0),   // orange
];

/// Colour `k` of [`OKABE_ITO`] (cycling).
pub fn palette(k: usize) -> (u8, u8, u8) {
    OKABE_ITO[k % OKABE_ITO.len()]
}

/// A plain-text name as the paper writes it: `lambda_E`, `lambdaE` → `λ_E`,
/// `Rf` → `𝓡_f`, `Gamma` → `Γ`, `pi gamma R_s` → `πγR_s`; others unchanged.
pub fn symbol(name: &str) -> String {
    let known: &[(&str, &str)] = &[
        ("lambdaE", "λ_E"),
        ("lambda_E", "λ_E"),
        ("lambdaT", "λ_T"),
        ("lambda_T", "λ_T"),
        ("lambdap", "λ_p"),
        ("lambda_p", "λ_p"),
        ("lambda", "λ"),
        ("Rf", "𝓡_f"),
        ("rf_bar", "𝓡_f"),
        ("Rs", "R̄_s"),
        ("T", "𝒯_pre"),
        ("P", "P"),
        ("Gamma", "Γ"),
        ("alpha", "α"),
        ("T_pre", "𝒯_pre"),
    ];
    known
        .iter()
        .find(|(k, _)| *k == name)
        .map_or_else(|| name.to_string(), |(_, v)| v.to_string())
}

/// The parameters a reference file's name gives after its x quantity
/// (`fig6a_Fc_vs_lambdaT_lambdaE_10_Rf_100_Rs_20.csv` → `[("λ_E", "10"),
/// ("𝓡_f", "100"), ("R̄_s", "20")]`).
pub fn file_parameters(file: &str) -> Vec<(String, String)> {
    let stem = file.trim_end_matches(".csv");
    let after = stem.split("_vs_").nth(1).unwrap_or(stem);
    pairs(after.split_once('_').map_or("", |(_, rest)| rest))
}

/// `key_value_key_value` as `[(symbol(key), value), …]`.
pub fn pairs(text: &str) -> Vec<(String, String)> {
    let tokens: Vec<&str> = text.split('_').collect();
    tokens
        .chunks(2)
        .filter(|pair| pair.len() == 2)
        .map(|pair| (symbol(pair[0]), pair[1].to_string()))
        .collect()
}

/// `key_value_…` as `λ_E = 1, 𝓡_f = 100`.
pub fn pairs_label(text: &str) -> String {
    pairs(text)
        .iter()
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Legend labels for several files: the parameters that tell them apart
/// (`𝓡_f = 100`), those they share left out (`tabor` where nothing differs).
pub fn distinguishing_labels(files: &[&str]) -> Vec<String> {
    let all: Vec<Vec<(String, String)>> = files.iter().map(|f| file_parameters(f)).collect();
    all.iter()
        .map(|params| {
            let differing: Vec<String> = params
                .iter()
                .filter(|p| all.iter().any(|other| !other.contains(p)))
                .map(|(k, v)| format!("{k} = {v}"))
                .collect();
            if differing.is_empty() {
                "tabor".into()
            } else {
                differing.join(", ")
            }
        })
        .collect()
}

/// Text escaped for SVG and HTML.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Write `text` to `path` through a temporary renamed onto it once
/// complete (an existing file is replaced only then).
///
/// # Errors
/// [`JobError::Input`] for an unwritable path, [`JobError::Output`] for a failed write.
pub fn write_text(path: &Path, text: &str) -> Result<(), JobError> {
    let (partial, mut file) = crate::output::Partial::create(path, None)?;
    file.write_all(text.as_bytes())
        .and_then(|()| file.flush())
        .map_err(|e| JobError::Output(format!("{}: {e}", path.display())))?;
    drop(file);
    partial.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legends_name_what_differs() {
        let files = [
            "fig4a_Fc_vs_lambdaE_Rf_100_Rs_20.csv",
            "fig4a_Fc_vs_lambdaE_Rf_20_Rs_20.csv",
        ];
        assert_eq!(distinguishing_labels(&files), ["𝓡_f = 100", "𝓡_f = 20"]);
    }

    #[test]
    fn decades_read_as_powers_of_ten() {
        assert_eq!(decade_label(-3), "10⁻³");
        assert_eq!(decade_label(0), "10⁰");
        assert_eq!(decade_label(12), "10¹²");
    }
}
