//! Reading the authors' published figure data (`validation/reference/`,
//! copied from the paper's supplementary `.mat` files; see the README there).

use std::path::{Path, PathBuf};

/// Directory holding the reference CSVs.
pub fn reference_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference")
}

/// A reference table: column names and rows (`nan` kept as NaN).
#[derive(Clone, Debug)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows of numbers.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Read `name` from the reference directory.
    ///
    /// # Errors
    /// I/O or parse errors with the file name.
    pub fn read(name: &str) -> Result<Self, String> {
        let path = reference_dir().join(name);
        let mut reader =
            csv::Reader::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let columns = reader
            .headers()
            .map_err(|e| format!("{}: {e}", path.display()))?
            .iter()
            .map(String::from)
            .collect();
        let mut rows = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| format!("{}: {e}", path.display()))?;
            rows.push(
                record
                    .iter()
                    .map(|v| v.trim().parse::<f64>().unwrap_or(f64::NAN))
                    .collect(),
            );
        }
        Ok(Self { columns, rows })
    }

    /// A column by name.
    ///
    /// # Errors
    /// If there is no such column.
    pub fn column(&self, name: &str) -> Result<Vec<f64>, String> {
        let i = self
            .columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| format!("no column {name}"))?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }
}
