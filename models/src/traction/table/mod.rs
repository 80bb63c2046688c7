//! A tabulated traction–separation law (from DFT, MD or experiment),
//! `table:FILE.csv`.
//!
//! The file has a header and two columns, either
//!
//! * `G,t`: gap and traction in the paper's scaling, or
//! * `g_m,traction_Pa`: the gap in metres and the traction in pascals
//!   (attractive positive), from which the table's own zero crossing is z0
//!   and its own work of separation `∫_{z0}^∞ σ dg` is γ
//!   ([`Table::z0`], [`Table::gamma`]). With SI input these are the
//!   problem's z0 and γ, and giving either as well is refused
//!   ([`RawInput::resolve`](crate::app::given::RawInput::resolve)); with
//!   dimensionless input only the table's shape (below) is used.
//!
//! Lines starting with `#` are comments. Gaps increase strictly and are
//! positive; the traction is repulsive (negative) on the first rows, changes
//! sign once, and has its maximum before the last row; at least
//! [`MIN_ROWS`] rows.
//!
//! The interpolant (module `spline`) is a cubic spline through
//! the rows, continued below the first row by its tangent line and beyond
//! the last row by a power-law tail `t_N (G/G_N)⁻ᵏ`, C² everywhere; `k` is
//! fixed by the last rows and must exceed 1 for the work to be finite.
//! Then the law is normalised: gaps are divided by the interpolant's zero
//! crossing and tractions multiplied by that crossing over the work beyond
//! it, so that `t(1) = 0` and `∫₁^∞ t = 1` hold exactly
//! ([`Table::normalisation`]). For a `G,t` table already in the paper's
//! scaling both factors are 1 up to the table's own accuracy.

mod error;
mod read;
mod spline;
#[cfg(test)]
mod tests;

pub use error::{TableDefect, TableError};

use std::sync::Arc;

use tabor_framework::Scalar;

use self::spline::Spline;
use super::{numerical_contact_gap, TractionLaw};

/// Fewest rows accepted.
pub const MIN_ROWS: usize = 8;

/// The columns of a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Columns {
    /// `G,t`: the paper's scaling.
    Scaled,
    /// `g_m,traction_Pa`: SI units.
    Physical,
}

impl Columns {
    /// The header names of the two columns.
    pub fn names(self) -> [&'static str; 2] {
        match self {
            Self::Scaled => ["G", "t"],
            Self::Physical => ["g_m", "traction_Pa"],
        }
    }
}

/// The factors that normalised a table, in its own units.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Normalisation {
    /// The interpolant's zero crossing: tabulated gaps are divided by it.
    pub gap_scale: f64,
    /// Crossing over the work beyond it: tabulated tractions are multiplied by it.
    pub traction_scale: f64,
}

/// A tabulated law, normalised (module docs).
#[derive(Clone)]
pub struct Table {
    name: String,
    columns: Columns,
    rows: usize,
    spline: Arc<Spline>,
    /// Zero crossing of the interpolant, in the table's gap unit.
    crossing: f64,
    /// `∫` of the interpolant beyond the crossing, in the table's units.
    work: f64,
    contact_gap: f64,
}

impl std::fmt::Debug for Table {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Table")
            .field("name", &self.name)
            .field("columns", &self.columns)
            .field("rows", &self.rows)
            .field("normalisation", &self.normalisation())
            .field("tail_exponent", &self.tail_exponent())
            .field("contact_gap", &self.contact_gap)
            .finish()
    }
}

impl Table {
    /// The law of `rows` (gap, traction) in `columns`' units, named `name`.
    ///
    /// # Errors
    /// The first [`TableDefect`] of the rows (module docs).
    pub fn from_rows(
        name: impl Into<String>,
        columns: Columns,
        rows: &[(f64, f64)],
    ) -> Result<Self, TableDefect> {
        let [gap_name, traction_name] = columns.names();
        let mut previous = 0.0;
        for (i, &(gap, traction)) in rows.iter().enumerate() {
            let row = i + 1;
            for (column, value) in [(gap_name, gap), (traction_name, traction)] {
                if !value.is_finite() {
                    return Err(TableDefect::NotFinite { row, column, value });
                }
            }
            if gap <= previous {
                return Err(TableDefect::NotIncreasing { row, gap, previous });
            }
            previous = gap;
        }
        if rows.len() < MIN_ROWS {
            return Err(TableDefect::TooFewRows {
                rows: rows.len(),
                min: MIN_ROWS,
            });
        }
        let crossing_row = match rows.iter().position(|&(_, t)| t >= 0.0) {
            Some(c) if c > 0 => c,
            _ => return Err(TableDefect::NoZeroCrossing),
        };
        if let Some(i) = (crossing_row + 1..rows.len()).find(|&i| rows[i].1 <= 0.0) {
            return Err(TableDefect::SecondZeroCrossing {
                row: i + 1,
                traction: rows[i].1,
                crossing: crossing_row + 1,
            });
        }
        let peak = (crossing_row..rows.len())
            .max_by(|&a, &b| rows[a].1.total_cmp(&rows[b].1))
            .unwrap_or(crossing_row);
        if peak + 1 == rows.len() {
            return Err(TableDefect::NoMaximum);
        }
        let spline =
            Spline::new(rows).map_err(|exponent| TableDefect::TailDiverges { exponent })?;
        let crossing = if rows[crossing_row].1 == 0.0 {
            rows[crossing_row].0
        } else {
            spline.root(rows[crossing_row - 1].0, rows[crossing_row].0)
        };
        let work = spline.integral_from(crossing);
        let mut table = Self {
            name: name.into(),
            columns,
            rows: rows.len(),
            spline: Arc::new(spline),
            crossing,
            work,
            contact_gap: f64::NAN,
        };
        table.contact_gap = numerical_contact_gap(&table);
        if table.contact_gap.is_nan() {
            return Err(TableDefect::NoMaximum);
        }
        Ok(table)
    }

    /// The columns the table was given in.
    pub fn columns(&self) -> Columns {
        self.columns
    }

    /// Rows of the table.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The factors that normalised the table.
    pub fn normalisation(&self) -> Normalisation {
        Normalisation {
            gap_scale: self.crossing,
            traction_scale: self.crossing / self.work,
        }
    }

    /// Exponent `k` of the tail `t_N (G/G_N)⁻ᵏ` beyond the last row.
    pub fn tail_exponent(&self) -> f64 {
        self.spline.exponent()
    }

    /// z0 in metres, the table's zero crossing, for an SI table (`None` for
    /// a `G,t` table, whose z0 is given with the problem).
    pub fn z0(&self) -> Option<f64> {
        (self.columns == Columns::Physical).then_some(self.crossing)
    }

    /// γ in J/m², the table's work of separation beyond its zero crossing,
    /// for an SI table (`None` for a `G,t` table).
    pub fn gamma(&self) -> Option<f64> {
        (self.columns == Columns::Physical).then_some(self.work)
    }
}

impl TractionLaw for Table {
    fn name(&self) -> String {
        self.name.clone()
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        let scale = self.normalisation();
        self.spline.value(gap * scale.gap_scale) * scale.traction_scale
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        self.spline.integral_from(gap * self.crossing) * self.work.recip()
    }
    /// The first maximum of the interpolant, found once when it was built.
    fn contact_gap(&self) -> f64 {
        self.contact_gap
    }
}
