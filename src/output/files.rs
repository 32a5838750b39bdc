//! Writing results to a folder: created when missing, refused when it is a file, cleared of
//! the files an earlier run wrote there (listed in its manifest) so that no stale result
//! sits beside a new one, and each file written whole (a temporary file, then a rename) so
//! that a killed run leaves complete files only.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use crate::error::Error;

/// The file in an output folder that lists what this tool wrote there.
pub const MANIFEST: &str = ".launcher-files";

fn file_error(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// An output folder.
pub struct OutputDir {
    path: PathBuf,
}

impl OutputDir {
    /// Open (create) a folder for a run's files, removing those an earlier run wrote.
    pub fn create(path: &Path) -> Result<OutputDir, Error> {
        if path.exists() && !path.is_dir() {
            return Err(file_error(path, "`out` names a file, not a folder"));
        }
        std::fs::create_dir_all(path).map_err(|e| file_error(path, e))?;
        let manifest = path.join(MANIFEST);
        if let Ok(list) = std::fs::read_to_string(&manifest) {
            for name in list.lines().filter(|l| !l.is_empty()) {
                // Only plain names this tool wrote; never a path out of the folder.
                if !name.contains('/') && !name.contains('\\') && name != ".." {
                    let _ = std::fs::remove_file(path.join(name));
                }
            }
            let _ = std::fs::remove_file(&manifest);
        }
        Ok(OutputDir {
            path: path.to_path_buf(),
        })
    }

    /// Open a folder for a study whose results are in `results` (`cases.csv`): refused when
    /// it holds an earlier run's, unless `overwrite` (or a resume goes on with them).
    pub fn create_run(path: &Path, results: &str, overwrite: bool) -> Result<OutputDir, Error> {
        let listed = std::fs::read_to_string(path.join(MANIFEST))
            .is_ok_and(|list| list.lines().any(|l| l == results));
        if listed && path.join(results).exists() && !overwrite {
            return Err(Error::usage(
                "out",
                format!(
                    "{} holds the results of an earlier run ({results}): `resume` goes on with it, `overwrite` replaces it",
                    path.display()
                ),
            ));
        }
        OutputDir::create(path)
    }

    /// Open a folder to go on with an earlier run's files (a resume): nothing is removed.
    pub fn resume(path: &Path) -> Result<OutputDir, Error> {
        if path.exists() && !path.is_dir() {
            return Err(file_error(path, "`out` names a file, not a folder"));
        }
        std::fs::create_dir_all(path).map_err(|e| file_error(path, e))?;
        Ok(OutputDir {
            path: path.to_path_buf(),
        })
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Record a file as this run's (before it is written, so a killed run's files are known).
    pub fn claim(&self, name: &str) -> Result<PathBuf, Error> {
        let manifest = self.path.join(MANIFEST);
        let listed = std::fs::read_to_string(&manifest).unwrap_or_default();
        if listed.lines().any(|l| l == name) {
            return Ok(self.path.join(name));
        }
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&manifest)
            .map_err(|e| file_error(&manifest, e))?;
        writeln!(f, "{name}").map_err(|e| file_error(&manifest, e))?;
        Ok(self.path.join(name))
    }

    /// Write a whole file.
    pub fn write(&self, name: &str, content: &[u8]) -> Result<PathBuf, Error> {
        let path = self.claim(name)?;
        write_atomic(&path, content)?;
        Ok(path)
    }
}

/// Write a file whole: to a temporary file beside it, then renamed over it.
pub fn write_atomic(path: &Path, content: &[u8]) -> Result<(), Error> {
    let tmp = path.with_extension(format!(
        "{}.partial",
        path.extension().and_then(|e| e.to_str()).unwrap_or("tmp")
    ));
    std::fs::write(&tmp, content).map_err(|e| file_error(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| file_error(path, e))
}

/// Read a text file.
pub fn read_text(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| file_error(path, e))
}

/// Print to standard output, reporting a failed write (a full disk) as an error.
pub fn print(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .map_err(|e| Error::File {
            path: "standard output".into(),
            reason: e.to_string(),
        })
}
