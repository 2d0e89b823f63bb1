//! Writes an output folder all at once: every file goes into a temporary sibling folder
//! first; when all are written, the folder is renamed into place (or, if the target folder
//! exists, each file is renamed into it), so a failure leaves no partial output behind.

use std::path::Path;

use crate::error::Error;

/// Writes `(file name, contents)` pairs as the folder `dir`.
pub fn write_folder(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), Error> {
    let werr = |path: &Path, source| Error::Write {
        path: path.to_path_buf(),
        source,
    };
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| werr(&parent, e))?;
    let name = dir
        .file_name()
        .map_or("out".into(), |n| n.to_string_lossy().into_owned());
    let tmp = parent.join(format!(".{name}.partial-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let result = (|| {
        std::fs::create_dir(&tmp).map_err(|e| werr(&tmp, e))?;
        for (file, bytes) in files {
            let p = tmp.join(file);
            std::fs::write(&p, bytes).map_err(|e| werr(&p, e))?;
        }
        if dir.is_dir() {
            for (file, _) in files {
                let to = dir.join(file);
                std::fs::rename(tmp.join(file), &to).map_err(|e| werr(&to, e))?;
            }
            std::fs::remove_dir(&tmp).map_err(|e| werr(&tmp, e))
        } else {
            std::fs::rename(&tmp, dir).map_err(|e| werr(dir, e))
        }
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    result
}
