//! How the user named the parameters (flags or TOML keys), and their
//! library names turned into those: the command line's [`Spelling`].

use tabor_models::app::given::Spelling;
use tabor_models::app::{MapAxis, Swept};
use tabor_models::error::ParameterError;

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
    // a plate's bending
    "bending_stiffness",
    "thickness",
    "young",
    "d_bar",
    "lambda_d",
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
        Spelling::parameter(&self, p)
    }
}

impl Spelling for Naming {
    fn key(&self, name: &str) -> String {
        Naming::key(*self, name)
    }

    /// `sweep --lambda-e` or `sweep.parameter = "lambda-e"`.
    fn swept(&self, swept: Swept) -> String {
        match self {
            Self::Cli => format!("sweep {}", swept.flag()),
            Self::Toml => format!("sweep.parameter = \"{}\"", swept.flag()),
        }
    }

    /// `--x lambda-e` (maps are command-line only).
    fn axis(&self, which: &str, axis: MapAxis) -> String {
        format!("--{which} {}", axis.flag())
    }
}
