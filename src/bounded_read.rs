//! Reading an input file (a model, a record) with a stated size limit, so that a huge file or
//! an unbounded stream (`/dev/zero`, a FIFO) is refused with a message instead of being read
//! until memory runs out.
//!
//! The file's length is checked first when the file system knows it (a regular file); then at
//! most `limit + 1` bytes are read, which catches streams whose length is unknown. Memory is
//! therefore bounded by `limit + 1` bytes whatever the file is.

use std::io::Read;
use std::path::Path;

use crate::error::InputError;

/// One mebibyte, bytes.
pub const MIB: u64 = 1 << 20;

/// Reads the UTF-8 text of `path`, refusing more than `limit_bytes` bytes; `what` names the
/// kind of file in the message (`model file`, `record`).
pub fn read_text_capped(path: &Path, limit_bytes: u64, what: &str) -> Result<String, InputError> {
    let read_err = |source| InputError::Read {
        file: path.to_path_buf(),
        source,
    };
    let too_large = || InputError::TooLarge {
        file: path.to_path_buf(),
        what: what.to_string(),
        limit_bytes,
    };
    let file = std::fs::File::open(path).map_err(read_err)?;
    if let Ok(meta) = file.metadata() {
        if meta.is_file() && meta.len() > limit_bytes {
            return Err(too_large());
        }
    }
    let mut bytes = Vec::new();
    file.take(limit_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(read_err)?;
    if bytes.len() as u64 > limit_bytes {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        read_err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limit_is_enforced_on_files_and_on_streams() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("f.txt");
        std::fs::write(&p, "12345").unwrap();
        assert_eq!(read_text_capped(&p, 5, "test file").unwrap(), "12345");
        let e = read_text_capped(&p, 4, "test file").unwrap_err();
        assert!(
            matches!(e, InputError::TooLarge { limit_bytes: 4, .. }),
            "{e}"
        );
        if Path::new("/dev/zero").exists() {
            let e = read_text_capped(Path::new("/dev/zero"), 1000, "test file").unwrap_err();
            assert!(e.to_string().contains("1000 bytes"), "{e}");
        }
    }
}
