//! A traction table in SI units (`g_m,traction_Pa`) defines z0 and γ (its
//! zero crossing and work of separation): with SI input they are the
//! table's, and giving either as well is refused, naming both.

use super::{at, Spelling};
use crate::app::AppError;
use crate::error::readable;
use crate::traction::{AnyLaw, LawSpec};

/// The z0 and γ of an SI table, and how the caller spells the law.
pub(super) struct TableScales {
    /// z0, m.
    pub z0: f64,
    /// γ, J/m².
    pub gamma: f64,
    /// `--law table:FILE` as the caller spells it.
    law: String,
}

impl TableScales {
    /// The refusal of `quantity` (`z0` or `gamma`) given as `what` (the
    /// parameter as the caller spells it, or `--unknown gamma`).
    ///
    /// # Errors
    /// Always: [`AppError::Named`] `parameter`, with the table's own value.
    pub fn refuse(&self, quantity: &str, what: &str, parameter: &str) -> Result<(), AppError> {
        let (own, value, unit) = match quantity {
            "gamma" => ("work of separation is γ", self.gamma, "J/m²"),
            _ => ("zero crossing is z0", self.z0, "m"),
        };
        // Six significant digits.
        let shown = readable(format!("{value:.5e}").parse().unwrap_or(value));
        Err(at(
            parameter,
            format!(
                "{what} and {} cannot be combined: the table's own {own} = {shown} {unit}",
                self.law
            ),
        ))
    }
}

/// The z0 and γ of `law` if it is a table in SI units.
///
/// # Errors
/// [`AppError::Named`] `law` for a table that cannot be read.
pub(super) fn table_scales(
    law: &LawSpec,
    spelling: &dyn Spelling,
) -> Result<Option<TableScales>, AppError> {
    let LawSpec::Table { .. } = law else {
        return Ok(None);
    };
    let key = spelling.key("law");
    let table = match law.build() {
        Ok(AnyLaw::Table(table)) => table,
        Ok(_) => return Ok(None),
        Err(e) => return Err(at("law", format!("{key} = \"{law}\": {e}"))),
    };
    Ok(table
        .z0()
        .zip(table.gamma())
        .map(|(z0, gamma)| TableScales {
            z0,
            gamma,
            law: format!("{key} {law}"),
        }))
}
