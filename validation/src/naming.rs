//! How the user named the parameters (flags or TOML keys), and their
//! library names turned into those.

use tabor_models::app::Swept;
use tabor_models::error::ParameterError;
use tabor_models::traction::{LawSpec, LawSpecError, LAW_SPELLINGS};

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
    "lambda_e",
    "lambda_t",
    "lambda_p",
    "rf_bar",
    "et",
    "gamma",
    "rs",
    "rf",
    "z0",
    "t_pre",
    "p",
    "nu",
    "gamma_bar",
    "t_pre_bar",
    "p_bar",
    "alpha",
    "a_max",
    "h_max",
    "law",
    // tabor infer
    "force",
    "unknown",
    "batch",
    "svg",
];

impl Naming {
    /// The user's name of the library's parameter `name` (`lambda_e` →
    /// `--lambda-e` or `lambda_e`, `from` → `--from` or `sweep.from`,
    /// `tolerance` → `--tol` or `tol`); other names are returned unchanged.
    pub fn key(self, name: &str) -> String {
        let name = if name == "tolerance" { "tol" } else { name };
        let sweep = SWEEP_KEYS.contains(&name);
        if !sweep && !KEYS.contains(&name) && name != "tol" {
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
    pub fn swept(self, swept: Swept) -> String {
        match self {
            Self::Cli => format!("sweep {}", swept.flag()),
            Self::Toml => format!("sweep.parameter = \"{}\"", swept.flag()),
        }
    }

    /// The law spelled `text`.
    ///
    /// # Errors
    /// The message naming the flag or key, the text and the accepted
    /// spellings, or the law's parameter out of range.
    pub fn law(self, text: &str) -> Result<LawSpec, String> {
        let key = self.key("law");
        text.parse().map_err(|e| match e {
            LawSpecError::Unknown(_) => format!("{key} = {text:?} is not one of {LAW_SPELLINGS}"),
            LawSpecError::Parameter(p) => format!("{key} = {text:?}: {p}"),
            LawSpecError::Table(t) => format!("{key} = {text:?}: {t}"),
        })
    }
}
