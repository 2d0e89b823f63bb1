//! The output files of a sweep (or of one shard) in its folder: the CSV and, beside it, the
//! spec (`sweep.spec`, `sweep.K-of-N.spec`): the text that identifies the sweep
//! ([`super::SweepSpec::describe`] plus method and grid). Every shard of one sweep writes the
//! same spec text, so `merge` can check them against each other.
//!
//! Resume: rows are written in the shard's case order, so a sweep stopped part way has a
//! prefix of its rows on disk (perhaps with a last, partial line). A rerun with the same spec
//! and header checks that the rows are that prefix (their `case` indices), cuts a partial last
//! row, and continues at the next case; another spec or header is refused.

use std::fs::{File, OpenOptions};
use std::io::{Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use super::shard::Shard;
use crate::error::{Error, InputError};

/// An output CSV opened for appending, with the number of rows already in it.
#[derive(Debug)]
pub struct OpenedOutput {
    /// The CSV, positioned at its end.
    pub file: File,
    /// Its path.
    pub path: PathBuf,
    /// Rows of the shard already present (the next position to run).
    pub done: u64,
}

fn write_err(path: &Path, source: std::io::Error) -> Error {
    Error::Write {
        path: path.to_path_buf(),
        source,
    }
}

/// Checks the folder's existing output against `spec_text` and `header` without writing:
/// `Ok(done)` with the rows already there (0 when there is no output yet), an error when it
/// belongs to another sweep or is not a prefix of this one. `expected_rows` is the shard's
/// total.
pub fn check_existing(
    dir: &Path,
    shard: Shard,
    sharded: bool,
    spec_text: &str,
    header: &[u8],
    expected_rows: u64,
) -> Result<u64, Error> {
    let csv_path = dir.join(shard.csv_name(sharded));
    let spec_path = dir.join(shard.spec_name(sharded));
    let (csv_exists, spec_exists) = (csv_path.exists(), spec_path.exists());
    if !csv_exists && !spec_exists {
        return Ok(0);
    }
    let refuse = |file: &Path, message: String| -> Error {
        InputError::Parse {
            file: file.display().to_string(),
            message,
        }
        .into()
    };
    if !spec_exists {
        return Err(refuse(
            &csv_path,
            format!(
                "exists without {} (not written by this sweep): remove it or choose another --out",
                spec_path.display()
            ),
        ));
    }
    let on_disk = crate::bounded_read::read_text_capped(&spec_path, SPEC_MAX_BYTES, "sweep spec")?;
    if on_disk != spec_text {
        return Err(refuse(
            &spec_path,
            "another sweep's output (its lists, model, method or grid differ): \
             not resumed; remove the folder or choose another --out"
                .into(),
        ));
    }
    if !csv_exists {
        return Ok(0);
    }
    let bytes_len = std::fs::metadata(&csv_path)
        .map_err(|e| write_err(&csv_path, e))?
        .len();
    if bytes_len == 0 {
        return Ok(0);
    }
    let (done, _) = scan_rows(&csv_path, shard, header, expected_rows)?;
    Ok(done)
}

/// Most bytes of a spec file (a few lines per list value; lists of 10^5 values fit).
pub const SPEC_MAX_BYTES: u64 = 64 << 20;

/// Reads the CSV's rows: checks the header and that row `j` holds case `shard.case_index(j)`;
/// returns the complete rows and the byte length they end at (a partial last row excluded).
fn scan_rows(
    csv_path: &Path,
    shard: Shard,
    header: &[u8],
    expected_rows: u64,
) -> Result<(u64, u64), Error> {
    let refuse = |message: String| -> Error {
        InputError::Parse {
            file: csv_path.display().to_string(),
            message,
        }
        .into()
    };
    let file = File::open(csv_path).map_err(|source| InputError::Read {
        file: csv_path.to_path_buf(),
        source,
    })?;
    let total_len = file.metadata().map(|m| m.len()).unwrap_or(0);
    let last_is_newline = ends_with_newline(csv_path, total_len)?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(std::io::BufReader::new(file));
    let mut record = csv::ByteRecord::new();
    let mut expected_header = csv::ByteRecord::new();
    {
        let mut r = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(header);
        r.read_byte_record(&mut expected_header)
            .expect("the header parses");
    }
    let columns = expected_header.len();
    match reader.read_byte_record(&mut record) {
        Ok(true)
            if record == expected_header && reader.position().byte() == header.len() as u64 => {}
        _ => {
            return Err(refuse(
                "its header is not this sweep's header: not resumed".into(),
            ))
        }
    }
    let mut done = 0u64;
    let mut good_end = reader.position().byte();
    loop {
        let start = reader.position().byte();
        match reader.read_byte_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {
                let end = reader.position().byte();
                let complete_line = end < total_len || last_is_newline;
                if record.len() != columns || !complete_line {
                    if end >= total_len {
                        // the last row, cut short by an interrupted run
                        good_end = start;
                        break;
                    }
                    return Err(refuse(format!(
                        "row {} has {} fields, not {columns}",
                        done + 1,
                        record.len()
                    )));
                }
                let expected = shard.case_index(done);
                let index = std::str::from_utf8(&record[0])
                    .ok()
                    .and_then(|s| s.parse::<u64>().ok());
                if index != Some(expected) || done >= expected_rows {
                    return Err(refuse(format!(
                        "row {} holds case {}, expected case {expected} (rows must be this \
                         sweep's cases in order): not resumed",
                        done + 1,
                        String::from_utf8_lossy(&record[0])
                    )));
                }
                done += 1;
                good_end = end;
            }
            Err(e) => {
                if start >= total_len || reader.position().byte() >= total_len {
                    good_end = start;
                    break;
                }
                return Err(refuse(format!("not CSV: {e}")));
            }
        }
    }
    Ok((done, good_end))
}

fn ends_with_newline(path: &Path, end: u64) -> Result<bool, Error> {
    use std::io::Read;
    if end == 0 {
        return Ok(false);
    }
    let mut f = File::open(path).map_err(|source| InputError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    f.seek(SeekFrom::Start(end - 1))
        .map_err(|e| write_err(path, e))?;
    let mut b = [0u8; 1];
    f.read_exact(&mut b).map_err(|e| write_err(path, e))?;
    Ok(b[0] == b'\n')
}

/// Opens (creating the folder) the shard's CSV for appending after [`check_existing`]:
/// writes the spec and header of a new output, or cuts a partial last row of an existing one.
pub fn open_output(
    dir: &Path,
    shard: Shard,
    sharded: bool,
    spec_text: &str,
    header: &[u8],
    expected_rows: u64,
) -> Result<OpenedOutput, Error> {
    std::fs::create_dir_all(dir).map_err(|e| write_err(dir, e))?;
    let path = dir.join(shard.csv_name(sharded));
    let spec_path = dir.join(shard.spec_name(sharded));
    let existing = path.exists()
        && std::fs::metadata(&path)
            .map(|m| m.len() > 0)
            .unwrap_or(false);
    if !existing {
        std::fs::write(&spec_path, spec_text).map_err(|e| write_err(&spec_path, e))?;
        let mut file = File::create(&path).map_err(|e| write_err(&path, e))?;
        file.write_all(header).map_err(|e| write_err(&path, e))?;
        return Ok(OpenedOutput {
            file,
            path,
            done: 0,
        });
    }
    let (done, good_end) = scan_rows(&path, shard, header, expected_rows)?;
    let mut file = OpenOptions::new()
        .write(true)
        .open(&path)
        .map_err(|e| write_err(&path, e))?;
    file.set_len(good_end).map_err(|e| write_err(&path, e))?;
    file.seek(SeekFrom::End(0))
        .map_err(|e| write_err(&path, e))?;
    Ok(OpenedOutput { file, path, done })
}
