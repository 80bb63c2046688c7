//! Reading a traction table from a CSV file.

use std::path::Path;

use super::{Columns, Table, TableDefect, TableError};

impl Table {
    /// The table in the CSV file `path` (see the [module docs](super)),
    /// named `table-FILENAME`.
    ///
    /// # Errors
    /// [`TableError`] naming the file, with the defect and its row.
    pub fn read(path: impl AsRef<Path>) -> Result<Self, TableError> {
        let path = path.as_ref();
        let failed = |defect| TableError {
            file: path.to_path_buf(),
            defect,
        };
        let (columns, rows) = read_rows(path).map_err(failed)?;
        let file_name = path.file_name().unwrap_or(path.as_os_str());
        let name = format!("table-{}", file_name.to_string_lossy());
        Self::from_rows(name, columns, &rows).map_err(failed)
    }
}

/// The columns named by the header and the rows of `path`.
fn read_rows(path: &Path) -> Result<(Columns, Vec<(f64, f64)>), TableDefect> {
    let io = |e: csv::Error| TableDefect::Io(e.to_string());
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .flexible(true)
        .from_path(path)
        .map_err(io)?;
    let header = reader.headers().map_err(io)?.clone();
    let columns = [Columns::Scaled, Columns::Physical]
        .into_iter()
        .find(|c| header.iter().eq(c.names()))
        .ok_or_else(|| TableDefect::Header {
            found: header.iter().collect::<Vec<_>>().join(","),
        })?;
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(io)?;
        let parse = |text: &str| text.parse::<f64>().ok();
        match (
            record.len(),
            record.get(0).and_then(parse),
            record.get(1).and_then(parse),
        ) {
            (2, Some(gap), Some(traction)) => rows.push((gap, traction)),
            _ => {
                return Err(TableDefect::Parse {
                    row: i + 1,
                    text: record.iter().collect::<Vec<_>>().join(","),
                })
            }
        }
    }
    Ok((columns, rows))
}
