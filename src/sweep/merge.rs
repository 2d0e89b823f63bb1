//! `boomdyn sweep merge DIR`: joins the shards `DIR/sweep.K-of-N.csv` (K = 0..N-1) into
//! `DIR/sweep.csv`, byte for byte the file one process writes: row `i` is the next row of
//! shard `i mod N` ([`super::Shard`]). Refused, before anything is written: no shard, a
//! missing or duplicated shard (a second spelling of the same K), shards of different N, a
//! shard whose spec or header differs from shard 0's, a shard short of its cases (still
//! running, or stopped: rerun it to resume), a row out of place, extra rows. Streams: one open
//! reader per shard, memory flat in the number of cases.

use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::shard::Shard;
use crate::error::{Error, InputError};

fn refuse(file: &Path, message: String) -> Error {
    InputError::Parse {
        file: file.display().to_string(),
        message,
    }
    .into()
}

/// What `merge` wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeReport {
    /// Shards joined (N).
    pub shards: u64,
    /// Rows written.
    pub rows: u64,
    /// The merged CSV.
    pub path: PathBuf,
}

fn cases_in_spec(spec: &str) -> Option<u64> {
    spec.lines()
        .find_map(|l| l.strip_prefix("cases = "))
        .and_then(|v| v.trim().parse().ok())
}

/// Merges the shards in `dir` into `dir/sweep.csv` (and `dir/sweep.spec`).
pub fn merge_shards(dir: &Path) -> Result<MergeReport, Error> {
    let entries = std::fs::read_dir(dir).map_err(|source| InputError::Read {
        file: dir.to_path_buf(),
        source,
    })?;
    let mut found: Vec<(Shard, String)> = Vec::new();
    for e in entries {
        let e = e.map_err(|source| InputError::Read {
            file: dir.to_path_buf(),
            source,
        })?;
        let name = e.file_name().to_string_lossy().into_owned();
        if !(name.starts_with("sweep.") && name.ends_with(".csv") && name.contains("-of-")) {
            continue;
        }
        match Shard::from_csv_name(&name) {
            Some(s) => found.push((s, name)),
            None => {
                return Err(refuse(
                    &dir.join(&name),
                    "not a shard name sweep.K-of-N.csv with 0 <= K < N written as plain \
                     integers (a duplicate of another shard?): remove or rename it"
                        .into(),
                ))
            }
        }
    }
    if found.is_empty() {
        return Err(refuse(dir, "no shards sweep.K-of-N.csv to merge".into()));
    }
    let n = found[0].0.count;
    if let Some((_, name)) = found.iter().find(|(s, _)| s.count != n) {
        return Err(refuse(
            &dir.join(name),
            format!("belongs to a split into another number of shards than {n}"),
        ));
    }
    found.sort_by_key(|(s, _)| s.index);
    for k in 0..n {
        if !found.iter().any(|(s, _)| s.index == k) {
            return Err(refuse(
                &dir.join(format!("sweep.{k}-of-{n}.csv")),
                format!("shard {k} of {n} is missing"),
            ));
        }
    }
    let spec_of = |k: u64| -> Result<(PathBuf, String), Error> {
        let p = dir.join(Shard { index: k, count: n }.spec_name(true));
        if !p.exists() {
            return Err(refuse(&p, format!("shard {k} of {n} has no spec file")));
        }
        let text =
            crate::bounded_read::read_text_capped(&p, super::output::SPEC_MAX_BYTES, "sweep spec")?;
        Ok((p, text))
    };
    let (_, spec0) = spec_of(0)?;
    for k in 1..n {
        let (p, text) = spec_of(k)?;
        if text != spec0 {
            return Err(refuse(
                &p,
                format!("shard {k} is of another sweep than shard 0 (the spec files differ)"),
            ));
        }
    }
    let total = cases_in_spec(&spec0).ok_or_else(|| {
        refuse(
            &dir.join(Shard { index: 0, count: n }.spec_name(true)),
            "no `cases = ` line".into(),
        )
    })?;
    // the method's columns; a spec without a `method = ` line is the closed form's
    let method = spec0
        .lines()
        .find_map(|l| l.strip_prefix("method = "))
        .unwrap_or("closed-form");
    let columns = crate::output::columns_of(method).ok_or_else(|| {
        refuse(
            &dir.join(Shard { index: 0, count: n }.spec_name(true)),
            format!("unknown method {method:?}"),
        )
    })?;
    let header = crate::output::header_of(columns);
    let mut readers = Vec::with_capacity(n as usize);
    let mut expected_header = csv::ByteRecord::new();
    csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(&header[..])
        .read_byte_record(&mut expected_header)
        .expect("the header parses");
    for k in 0..n {
        let shard = Shard { index: k, count: n };
        let p = dir.join(shard.csv_name(true));
        let mut r = open_shard(&p)?;
        let mut h = csv::ByteRecord::new();
        if !matches!(r.read_byte_record(&mut h), Ok(true)) || h != expected_header {
            return Err(refuse(&p, "its header is not the sweep header".into()));
        }
        readers.push((p, r));
    }
    // Check every shard completely before writing anything.
    let mut record = csv::ByteRecord::new();
    for pass in [false, true] {
        if pass {
            for reader in readers.iter_mut() {
                let p = reader.0.clone();
                let mut r = open_shard(&p)?;
                r.read_byte_record(&mut record).ok();
                reader.1 = r;
            }
        }
        let out_path = dir.join(".sweep.csv.partial");
        let mut out = if pass {
            let f = std::fs::File::create(&out_path).map_err(|source| Error::Write {
                path: out_path.clone(),
                source,
            })?;
            let mut w = BufWriter::new(f);
            w.write_all(&header).map_err(|source| Error::Write {
                path: out_path.clone(),
                source,
            })?;
            Some(crate::output::csv_writer(w))
        } else {
            None
        };
        for i in 0..total {
            let k = (i % n) as usize;
            let (p, r) = &mut readers[k];
            let ok = matches!(r.read_byte_record(&mut record), Ok(true));
            if !ok {
                return Err(refuse(
                    p,
                    format!(
                        "ends before case {i} ({} of the sweep's {total} cases are missing): \
                         is it still running? rerun the shard to resume it",
                        total - i
                    ),
                ));
            }
            let index = std::str::from_utf8(record.get(0).unwrap_or(b""))
                .ok()
                .and_then(|s| s.parse::<u64>().ok());
            if record.len() != columns.len() || index != Some(i) {
                return Err(refuse(
                    p,
                    format!("the row where case {i} belongs is not case {i}"),
                ));
            }
            if let Some(w) = out.as_mut() {
                w.write_byte_record(&record).map_err(|e| Error::Write {
                    path: out_path.clone(),
                    source: e.into(),
                })?;
            }
        }
        for (p, r) in readers.iter_mut() {
            if matches!(r.read_byte_record(&mut record), Ok(true)) {
                return Err(refuse(
                    p,
                    format!("holds rows beyond the sweep's {total} cases"),
                ));
            }
        }
        if let Some(w) = out {
            let mut w = w.into_inner().map_err(|e| Error::Write {
                path: out_path.clone(),
                source: std::io::Error::other(e.to_string()),
            })?;
            w.flush().map_err(|source| Error::Write {
                path: out_path.clone(),
                source,
            })?;
            let spec_path = dir.join("sweep.spec");
            std::fs::write(&spec_path, &spec0).map_err(|source| Error::Write {
                path: spec_path,
                source,
            })?;
            let path = dir.join("sweep.csv");
            std::fs::rename(&out_path, &path).map_err(|source| Error::Write {
                path: path.clone(),
                source,
            })?;
            return Ok(MergeReport {
                shards: n,
                rows: total,
                path,
            });
        }
    }
    unreachable!("the second pass returns")
}

/// A shard file opened as header-less, flexible CSV (the header is checked by the caller).
fn open_shard(p: &std::path::Path) -> Result<csv::Reader<BufReader<std::fs::File>>, InputError> {
    let f = std::fs::File::open(p).map_err(|source| InputError::Read {
        file: p.to_path_buf(),
        source,
    })?;
    Ok(csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(BufReader::new(f)))
}
