//! The measurements of `tabor infer --batch FILE.csv`: one row per
//! measured pull-off force, the inputs in columns named `<quantity>_<unit>`
//! (`force_nN`, `Rs_nm`, `Et_N_per_m`, `tpre_N_per_m`, `p_Pa`, `z0_nm`;
//! `_per_` reads as `/`, the units those of [`config`], the quantity's name
//! case-insensitive) and `nu`; inputs without a column come from the flags.
//!
//! * `force_<unit>` is the tensile magnitude (> 0); `Fout_<unit>`, as the
//!   Yu et al. file stores it, is negative when pulling and is negated;
//! * `group` (optional) groups the rows of the summary; `used` (optional)
//!   skips rows marked 0;
//! * the unknown's own column (`gamma_N_per_m` in the Yu et al. file, the
//!   value the authors assumed) is not used in the solve: it is carried to
//!   the output as the assumed value.

use std::path::Path;

use tabor_models::app::infer::Field;
use tabor_models::app::{Measurement, Unknown};
use tabor_models::tabor::SiInput;

use crate::exit::JobError;
use crate::infer_input::units;
use crate::units::FORCE;

/// What a column holds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Column {
    /// A tensile force magnitude, times the unit's factor.
    Force(f64),
    /// A force stored negative when pulling (`Fout`), times the factor.
    Fout(f64),
    /// An input, times its unit's factor.
    Input(Field, f64),
    /// The group label.
    Group,
    /// 0 to skip the row.
    Used,
    /// Anything else (ignored).
    Other,
}

/// Names a column may start with, for each input.
const ALIASES: &[(Field, &[&str])] = &[
    (Field::Et, &["et"]),
    (Field::Gamma, &["gamma"]),
    (Field::Rs, &["rs"]),
    (Field::Rf, &["rf"]),
    (Field::Z0, &["z0"]),
    (Field::TPre, &["t_pre", "tpre"]),
    (Field::P, &["p"]),
];

/// The unit of `header` after the prefix `alias_`, if it has it.
fn unit_after<'a>(header: &'a str, alias: &str) -> Option<&'a str> {
    let n = alias.len();
    let head = header.get(..n)?;
    (head.eq_ignore_ascii_case(alias) && header[n..].starts_with('_')).then(|| &header[n + 1..])
}

/// The factor of `unit` (`_per_` as `/`) in `table`.
fn factor(file: &Path, header: &str, unit: &str, table: &[(&str, f64)]) -> Result<f64, JobError> {
    let unit = unit.replace("_per_", "/");
    table
        .iter()
        .find(|u| u.0 == unit)
        .map(|u| u.1)
        .ok_or_else(|| {
            let allowed = table.iter().map(|u| u.0).collect::<Vec<_>>().join(", ");
            JobError::Input(format!(
                "{}: column `{header}`: unknown unit `{unit}` (allowed: {allowed})",
                file.display()
            ))
        })
}

/// What `header` holds.
fn column(file: &Path, header: &str) -> Result<Column, JobError> {
    let lower = header.to_ascii_lowercase();
    match lower.as_str() {
        "group" => return Ok(Column::Group),
        "used" => return Ok(Column::Used),
        "nu" => return Ok(Column::Input(Field::Nu, 1.0)),
        _ => {}
    }
    if let Some(unit) = unit_after(header, "force") {
        return Ok(Column::Force(factor(file, header, unit, FORCE)?));
    }
    if let Some(unit) = unit_after(header, "fout") {
        return Ok(Column::Fout(factor(file, header, unit, FORCE)?));
    }
    for (field, aliases) in ALIASES {
        for alias in *aliases {
            if let Some(unit) = unit_after(header, alias) {
                return Ok(Column::Input(
                    *field,
                    factor(file, header, unit, units(*field))?,
                ));
            }
        }
    }
    Ok(Column::Other)
}

/// The measurements of `file`: each row's inputs from its columns, the
/// others from `defaults` (`given` lists the fields the flags gave).
///
/// # Errors
/// [`JobError::Input`] (exit 2) for an unreadable or empty file, a file
/// without a force column or without a column or flag for a required
/// input, a bad unit, a value that is not a number, a force that is not a
/// pull.
pub fn read(
    file: &Path,
    unknown: Unknown,
    defaults: &SiInput,
    given: &[Field],
) -> Result<Vec<Measurement>, JobError> {
    let name = file.display();
    let bad = |m: String| JobError::Input(format!("{name}: {m}"));
    let text = std::fs::read_to_string(file).map_err(|e| bad(e.to_string()))?;
    if text.trim().is_empty() {
        return Err(bad(
            "the file is empty (expected a header and one row per measurement)".into(),
        ));
    }
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader.headers().map_err(|e| bad(e.to_string()))?.clone();
    let columns = headers
        .iter()
        .map(|h| column(file, h))
        .collect::<Result<Vec<_>, _>>()?;
    if !columns
        .iter()
        .any(|c| matches!(c, Column::Force(_) | Column::Fout(_)))
    {
        return Err(bad(format!(
            "no force column (force_N, force_nN, … or Fout_nN as the Yu et al. file); columns: {}",
            headers.iter().collect::<Vec<_>>().join(", ")
        )));
    }
    let has = |f: Field| {
        columns
            .iter()
            .any(|c| matches!(c, Column::Input(g, _) if *g == f))
    };
    let required = [Field::Et, Field::Gamma, Field::Rs, Field::Rf, Field::Z0];
    for f in required.into_iter().filter(|f| *f != unknown.field()) {
        if !has(f) && !given.contains(&f) {
            return Err(bad(format!(
                "no column for {} (e.g. {}_<unit>) and no --{} given",
                f.name(),
                f.name(),
                f.name().replace('_', "-")
            )));
        }
    }
    let mut out = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let line = k + 2;
        let record = record.map_err(|e| bad(format!("line {line}: {e}")))?;
        let (mut known, mut force, mut group, mut assumed) = (*defaults, None, None, None);
        let mut used = true;
        for ((text, header), col) in record.iter().zip(headers.iter()).zip(&columns) {
            let number = || {
                text.parse::<f64>().map_err(|_| {
                    bad(format!(
                        "line {line}, column `{header}`: `{text}` is not a number"
                    ))
                })
            };
            match *col {
                Column::Force(f) => force = Some((number()? * f, header)),
                Column::Fout(f) => force = Some((-number()? * f, header)),
                Column::Input(field, f) if field == unknown.field() => {
                    assumed = Some(number()? * f)
                }
                Column::Input(field, f) => known = field.with(&known, number()? * f),
                Column::Group => group = Some(text.to_string()),
                Column::Used => used = number()? != 0.0,
                Column::Other => {}
            }
        }
        if !used {
            continue;
        }
        let Some((force, header)) = force else {
            return Err(bad(format!("line {line}: no force")));
        };
        if !(force > 0.0 && force.is_finite()) {
            let sign = if header.to_ascii_lowercase().starts_with("fout") {
                "Fout must be negative (pulling)"
            } else {
                "forces are tensile magnitudes"
            };
            return Err(bad(format!(
                "line {line}, column `{header}`: the pull-off force {force} N is outside (0, inf): {sign}"
            )));
        }
        out.push(Measurement {
            group: group.unwrap_or_else(|| "all".into()),
            force,
            known,
            assumed,
        });
    }
    if out.is_empty() {
        return Err(bad(
            "no measurements (only a header, or every row has used = 0)".into(),
        ));
    }
    Ok(out)
}
