//! Output files that never destroy what they replace.
//!
//! A file is written as a hidden temporary beside its target (same folder,
//! `.NAME.<pid>.<n>.partial`) and renamed onto the target, atomically, only
//! when [`Partial::commit`] is called; dropped without a commit (a run that
//! failed, or Ctrl-C in a command that cannot stop early) the temporary is
//! removed and an existing target is left as it was. Creating the temporary
//! is also the writability check run before any solve
//! ([`check_writable`], [`check_dir`]): an output that cannot be written is
//! bad input (exit 2), reported before the user waits for a result.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::exit::JobError;

/// Temporaries not yet committed or removed, for the Ctrl-C handler.
static OPEN: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Distinguishes temporaries of one process.
static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// `key = "path"` (or just the path) cannot be written, as bad input.
fn unwritable(path: &Path, key: Option<&str>, reason: impl std::fmt::Display) -> JobError {
    JobError::Input(match key {
        Some(key) => format!("{key} = \"{}\" cannot be written: {reason}", path.display()),
        None => format!("{} cannot be written: {reason}", path.display()),
    })
}

/// A temporary file that becomes `target` on [`Partial::commit`].
#[derive(Debug)]
pub struct Partial {
    target: PathBuf,
    temp: PathBuf,
    committed: bool,
}

impl Partial {
    /// Create the temporary beside `target` (through a symbolic link, beside
    /// the file it points to); `key` is the user's name of the path (`--out`)
    /// for the message.
    ///
    /// # Errors
    /// [`JobError::Input`] if `target` is a folder or read-only, or its
    /// folder does not exist or takes no new file.
    pub fn create(target: &Path, key: Option<&str>) -> Result<(Self, File), JobError> {
        let fail = |reason: &dyn std::fmt::Display| unwritable(target, key, reason);
        let real = std::fs::canonicalize(target).unwrap_or_else(|_| target.to_path_buf());
        if let Ok(meta) = std::fs::metadata(&real) {
            if meta.is_dir() {
                return Err(fail(&"it is a folder"));
            }
            if meta.permissions().readonly() {
                return Err(fail(&"it is read-only"));
            }
        }
        let Some(name) = real.file_name() else {
            return Err(fail(&"it names no file"));
        };
        let dir = match real.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(fail(&format!(
                "the folder {} does not exist",
                dir.display()
            )));
        }
        let n = COUNTER.fetch_add(1, Ordering::SeqCst);
        let temp = dir.join(format!(
            ".{}.{}.{n}.partial",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file = File::create(&temp).map_err(|e| fail(&e))?;
        OPEN.lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(temp.clone());
        let partial = Self {
            target: real,
            temp,
            committed: false,
        };
        Ok((partial, file))
    }

    /// The temporary's path (for writers that open a path themselves).
    pub fn path(&self) -> &Path {
        &self.temp
    }

    /// Rename the temporary onto the target.
    ///
    /// # Errors
    /// [`JobError::Output`] if the rename fails (the temporary is removed).
    pub fn commit(mut self) -> Result<(), JobError> {
        std::fs::rename(&self.temp, &self.target)
            .map_err(|e| JobError::Output(format!("{}: {e}", self.target.display())))?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for Partial {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.temp);
        }
        OPEN.lock()
            .unwrap_or_else(|e| e.into_inner())
            .retain(|p| p != &self.temp);
    }
}

/// Remove every temporary not yet committed (on Ctrl-C, before exiting).
pub(crate) fn remove_open() {
    for path in OPEN.lock().unwrap_or_else(|e| e.into_inner()).drain(..) {
        let _ = std::fs::remove_file(path);
    }
}

/// Check that `target` can be written, without touching it.
///
/// # Errors
/// [`JobError::Input`] as for [`Partial::create`].
pub fn check_writable(target: &Path, key: Option<&str>) -> Result<(), JobError> {
    Partial::create(target, key).map(drop)
}

/// Create the folder `dir` (and its parents) and check that it takes files.
///
/// # Errors
/// [`JobError::Input`] if it cannot be created (a file is in the way, an
/// unwritable location) or written.
pub fn check_dir(dir: &Path, key: Option<&str>) -> Result<(), JobError> {
    if dir.exists() && !dir.is_dir() {
        return Err(unwritable(dir, key, "it is a file, not a folder"));
    }
    std::fs::create_dir_all(dir).map_err(|e| unwritable(dir, key, e))?;
    Partial::create(&dir.join(".tabor-probe"), None)
        .map(drop)
        .map_err(|_| unwritable(dir, key, "it takes no new files"))
}

/// A CSV file of serialized rows (header from the first row's field
/// names), written through a [`Partial`].
pub struct CsvOut {
    partial: Partial,
    writer: csv::Writer<File>,
}

impl CsvOut {
    /// Start writing `target`.
    ///
    /// # Errors
    /// As [`Partial::create`].
    pub fn create(target: &Path, key: Option<&str>) -> Result<Self, JobError> {
        let (partial, file) = Partial::create(target, key)?;
        Ok(Self {
            partial,
            writer: csv::Writer::from_writer(file),
        })
    }

    fn fail(&self, e: impl std::fmt::Display) -> JobError {
        JobError::Output(format!("{}: {e}", self.partial.target.display()))
    }

    /// Append one row.
    ///
    /// # Errors
    /// [`JobError::Output`].
    pub fn row(&mut self, row: &impl serde::Serialize) -> Result<(), JobError> {
        self.writer.serialize(row).map_err(|e| self.fail(e))
    }

    /// Push the rows so far to the temporary.
    ///
    /// # Errors
    /// [`JobError::Output`].
    pub fn flush(&mut self) -> Result<(), JobError> {
        self.writer.flush().map_err(|e| self.fail(e))
    }

    /// Flush and rename onto the target.
    ///
    /// # Errors
    /// [`JobError::Output`].
    pub fn commit(mut self) -> Result<(), JobError> {
        self.flush()?;
        self.partial.commit()
    }
}

/// Write `rows` to `target` as CSV, replacing it only once all are written.
///
/// # Errors
/// [`JobError::Input`] for an unwritable target, [`JobError::Output`] for a failed write.
pub fn write_csv<T: serde::Serialize>(
    target: &Path,
    rows: impl IntoIterator<Item = T>,
) -> Result<(), JobError> {
    let mut out = CsvOut::create(target, None)?;
    for row in rows {
        out.row(&row)?;
    }
    out.commit()
}
