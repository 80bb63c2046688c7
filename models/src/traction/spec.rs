//! Choosing a law by name: the spelling users write (`lj-3-9`, `lj:4,10`,
//! `morse:0.5`, `rydberg:0.5`, `table:FILE.csv`) and [`AnyLaw`], which runs
//! whichever was chosen.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use tabor_framework::Scalar;

use super::table::TableError;
use super::{Lj39, LjNm, Morse, Rydberg, Table, TractionLaw};
use crate::error::ParameterError;

/// The laws that can be chosen by name, with their parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum LawSpec {
    /// `lj-3-9`: Lennard-Jones 3–9, eq. (2.3) (the default).
    #[default]
    Lj39,
    /// `lj:N,M`: Lennard-Jones N–M.
    LjNm {
        /// Attractive exponent N.
        n: i32,
        /// Repulsive exponent M.
        m: i32,
    },
    /// `morse:RANGE`: the Morse law of range RANGE (in units of z0).
    Morse {
        /// Range ρ.
        range: f64,
    },
    /// `rydberg:RANGE`: the Rydberg (universal binding-energy) law of range RANGE.
    Rydberg {
        /// Range ℓ.
        range: f64,
    },
    /// `table:FILE.csv`: a tabulated law (see [`Table`]), read by
    /// [`LawSpec::build`], not while parsing the name.
    Table {
        /// The CSV file.
        path: PathBuf,
    },
}

/// The accepted spellings, for error messages.
pub const LAW_SPELLINGS: &str = "lj-3-9, lj:N,M, morse:RANGE, rydberg:RANGE, table:FILE.csv";

impl fmt::Display for LawSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Lj39 => write!(f, "lj-3-9"),
            Self::LjNm { n, m } => write!(f, "lj:{n},{m}"),
            Self::Morse { range } => write!(f, "morse:{range}"),
            Self::Rydberg { range } => write!(f, "rydberg:{range}"),
            Self::Table { path } => write!(f, "table:{}", path.display()),
        }
    }
}

/// Why a law's name could not be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LawSpecError {
    /// Not one of [`LAW_SPELLINGS`].
    #[error("law = {0:?} is not one of {LAW_SPELLINGS}")]
    Unknown(String),
    /// A parameter of a known law out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// A table that cannot be read or is not a traction law.
    #[error(transparent)]
    Table(#[from] TableError),
}

impl FromStr for LawSpec {
    type Err = LawSpecError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let unknown = || LawSpecError::Unknown(text.to_string());
        let (kind, args) = text.split_once(':').unwrap_or((text, ""));
        let spec = match (kind.trim(), args.trim()) {
            ("lj-3-9", "") => Self::Lj39,
            ("lj", args) => {
                let (n, m) = args.split_once(',').ok_or_else(unknown)?;
                let n = n.trim().parse().map_err(|_| unknown())?;
                let m = m.trim().parse().map_err(|_| unknown())?;
                Self::LjNm { n, m }
            }
            ("morse", range) => Self::Morse {
                range: range.parse().map_err(|_| unknown())?,
            },
            ("rydberg", range) => Self::Rydberg {
                range: range.parse().map_err(|_| unknown())?,
            },
            // The file is read by `build`, not while the name is parsed.
            ("table", path) if !path.is_empty() => return Ok(Self::Table { path: path.into() }),
            _ => return Err(unknown()),
        };
        spec.build()?;
        Ok(spec)
    }
}

impl LawSpec {
    /// The law itself (for a table: its file read and checked).
    ///
    /// # Errors
    /// [`LawSpecError::Parameter`] for parameters out of range,
    /// [`LawSpecError::Table`] for a table that is not a law.
    pub fn build(&self) -> Result<AnyLaw, LawSpecError> {
        Ok(match self {
            Self::Lj39 => AnyLaw::Lj39(Lj39),
            Self::LjNm { n, m } => AnyLaw::LjNm(LjNm::new(*n, *m)?),
            Self::Morse { range } => AnyLaw::Morse(Morse::new(*range)?),
            Self::Rydberg { range } => AnyLaw::Rydberg(Rydberg::new(*range)?),
            Self::Table { path } => AnyLaw::Table(Table::read(path)?),
        })
    }
}

impl serde::Serialize for LawSpec {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for LawSpec {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

/// Whichever law a [`LawSpec`] chose.
#[derive(Clone, Debug)]
pub enum AnyLaw {
    /// LJ 3–9.
    Lj39(Lj39),
    /// LJ N–M.
    LjNm(LjNm),
    /// Morse.
    Morse(Morse),
    /// Rydberg.
    Rydberg(Rydberg),
    /// A table.
    Table(Table),
}

/// Forward a call to the law inside.
macro_rules! each {
    ($law:expr, $l:ident => $call:expr) => {
        match $law {
            AnyLaw::Lj39($l) => $call,
            AnyLaw::LjNm($l) => $call,
            AnyLaw::Morse($l) => $call,
            AnyLaw::Rydberg($l) => $call,
            AnyLaw::Table($l) => $call,
        }
    };
}

impl TractionLaw for AnyLaw {
    fn name(&self) -> String {
        each!(self, l => l.name())
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        each!(self, l => l.traction(gap))
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        each!(self, l => l.potential(gap))
    }
    fn contact_gap(&self) -> f64 {
        each!(self, l => l.contact_gap())
    }
    fn intrinsic_range(&self) -> f64 {
        each!(self, l => l.intrinsic_range())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_round_trip_and_bad_ones_are_refused() {
        for text in [
            "lj-3-9",
            "lj:4,10",
            "morse:0.5",
            "rydberg:0.7",
            "table:data/lj.csv",
        ] {
            let spec: LawSpec = text.parse().unwrap();
            assert_eq!(spec.to_string(), text);
        }
        assert!(matches!(
            "lj:9,3".parse::<LawSpec>(),
            Err(LawSpecError::Parameter(_))
        ));
        assert!(matches!(
            "morse:-1".parse::<LawSpec>(),
            Err(LawSpecError::Parameter(_))
        ));
        assert!(matches!(
            "hertz".parse::<LawSpec>(),
            Err(LawSpecError::Unknown(_))
        ));
    }
}
