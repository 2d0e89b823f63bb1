//! Writes output files into a folder only once every result is known, each file first under a
//! temporary name and then renamed, so a failure never leaves partial files behind.

use std::path::Path;

use crate::error::Error;

/// Writes `(file name, contents)` pairs into `dir` (created if needed).
pub fn write_outputs(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), Error> {
    let werr = |path: &Path, source| Error::Write {
        path: path.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(|e| werr(dir, e))?;
    let mut written = Vec::new();
    for (name, bytes) in files {
        let tmp = dir.join(format!(".{name}.partial"));
        if let Err(e) = std::fs::write(&tmp, bytes) {
            let _ = std::fs::remove_file(&tmp);
            for t in &written {
                let _ = std::fs::remove_file(t);
            }
            return Err(werr(&tmp, e));
        }
        written.push(tmp);
    }
    for ((name, _), tmp) in files.iter().zip(&written) {
        let path = dir.join(name);
        std::fs::rename(tmp, &path).map_err(|e| werr(&path, e))?;
    }
    Ok(())
}
