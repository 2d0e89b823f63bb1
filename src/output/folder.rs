//! Writes an output folder all at once, so that a folder only ever holds the files of one run:
//! every file goes into a fresh temporary sibling folder (`.NAME.partial-PID`); when all are
//! written, the temporary folder is renamed into place. A target folder that already exists is
//! replaced (renamed aside to `.NAME.old-PID`, then removed) only if it holds nothing but files
//! of the same command (the names it writes); a folder holding anything else (another
//! command's outputs, a user's files) is refused before anything is computed into it.
//!
//! A write that fails removes its temporary folder. One that is killed (no destructor runs)
//! leaves its hidden temporary sibling; the next write next to the same target removes every
//! such sibling whose process no longer runs.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, InputError};

/// What one output file holds.
pub enum FileContents<'a> {
    /// Bytes already in memory (a summary).
    Bytes(&'a [u8]),
    /// Written row by row (a long time series), so the whole text is never in memory.
    Stream(&'a dyn Fn(&mut dyn Write) -> std::io::Result<()>),
}

/// Checks that `dir` is absent, empty, or holds only names in `own` (hidden leftovers of an
/// interrupted write, `.NAME.partial`, count as own); the error names the first foreign entry.
pub fn check_folder(dir: &Path, own: &[&str]) -> Result<(), Error> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        if dir.exists() && !dir.is_dir() {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "out",
                dir.display(),
                "the output path exists and is not a folder",
            )
            .into());
        }
        return Ok(());
    };
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let leftover = name.starts_with('.') && name.ends_with(".partial");
        if !own.contains(&name.as_str()) && !leftover {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "out",
                dir.display(),
                format!(
                    "the folder holds `{name}`, which this command does not write (another \
                     command's output or someone's file): give a new or empty folder, or one \
                     holding only {}",
                    own.join(", ")
                ),
            )
            .into());
        }
    }
    Ok(())
}

/// Writes `(file name, contents)` pairs as the folder `dir`, all or nothing (module doc).
pub fn write_folder_with(dir: &Path, files: &[(&str, FileContents<'_>)]) -> Result<(), Error> {
    let own: Vec<&str> = files.iter().map(|(n, _)| *n).collect();
    check_folder(dir, &own)?;
    let werr = |path: &Path, source| Error::Write {
        path: path.to_path_buf(),
        source,
    };
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| werr(&parent, e))?;
    let name = dir
        .file_name()
        .map_or("out".into(), |n| n.to_string_lossy().into_owned());
    remove_stale_siblings(&parent, &name);
    let pid = std::process::id();
    let tmp = parent.join(format!(".{name}.partial-{pid}"));
    let old = parent.join(format!(".{name}.old-{pid}"));
    let _ = std::fs::remove_dir_all(&tmp);
    let result = (|| {
        std::fs::create_dir(&tmp).map_err(|e| werr(&tmp, e))?;
        for (file, contents) in files {
            let p = tmp.join(file);
            let write = || -> std::io::Result<()> {
                let mut w = std::io::BufWriter::new(std::fs::File::create(&p)?);
                match contents {
                    FileContents::Bytes(b) => w.write_all(b)?,
                    FileContents::Stream(f) => f(&mut w)?,
                }
                w.into_inner().map_err(|e| e.into_error())?.sync_all()
            };
            write().map_err(|e| werr(&p, e))?;
        }
        if dir.exists() {
            std::fs::rename(dir, &old).map_err(|e| werr(dir, e))?;
            if let Err(e) = std::fs::rename(&tmp, dir) {
                let _ = std::fs::rename(&old, dir);
                return Err(werr(dir, e));
            }
            std::fs::remove_dir_all(&old).map_err(|e| werr(&old, e))
        } else {
            std::fs::rename(&tmp, dir).map_err(|e| werr(dir, e))
        }
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    result
}

/// Writes `(file name, contents)` pairs as the folder `dir`, all or nothing (module doc).
pub fn write_folder(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), Error> {
    let files: Vec<(&str, FileContents<'_>)> = files
        .iter()
        .map(|(n, b)| (*n, FileContents::Bytes(b)))
        .collect();
    write_folder_with(dir, &files)
}

/// Removes `.NAME.partial-PID` and `.NAME.old-PID` siblings left by a killed write (their
/// process is gone: no `/proc/PID`). Where `/proc` does not exist nothing is removed.
fn remove_stale_siblings(parent: &Path, name: &str) {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let entry_name = entry.file_name().to_string_lossy().into_owned();
        for kind in ["partial", "old"] {
            let prefix = format!(".{name}.{kind}-");
            if let Some(pid) = entry_name.strip_prefix(&prefix) {
                if pid.parse::<u32>().is_ok() && !Path::new("/proc").join(pid).exists() {
                    let _ = std::fs::remove_dir_all(entry.path());
                }
            }
        }
    }
}

/// The former name of [`write_folder`] (same behaviour), kept for the commands that call it.
pub fn write_outputs(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), Error> {
    write_folder(dir, files)
}
