//! A sampled signal, linear between its samples: a measured or simulated axle force
//! (`t,force`) or root acceleration (`t,accel`).
//!
//! Times must be non-decreasing. Two samples at the same time make a jump (the value just
//! before and just after). The signal is zero before its first sample and holds its last
//! value after its last sample.
//!
//! A record that starts after the simulated window ends (logger timestamps, first sample at
//! t = 1000 s) would drive nothing at all: [`PiecewiseLinear::check_overlap`] detects it and
//! [`RecordStart::Zero`] shifts the record so that its first sample is at t = 0.
//!
//! Record files are read with a size limit ([`RECORD_FILE_LIMIT_BYTES`]); line numbers in
//! errors count every line of the file (header, comments, blank lines, `\n` or `\r\n`).

use std::path::Path;

use serde::Serialize;

use crate::error::InputError;

/// Largest record file read, bytes (256 MiB, about 15 million `t,value` rows; the text and
/// the parsed samples then take about 0.7 GB).
pub const RECORD_FILE_LIMIT_BYTES: u64 = 256 * crate::bounded_read::MIB;

/// Where a record's time axis starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RecordStart {
    /// Times as written in the file.
    #[default]
    AsIs,
    /// Shifted so that the first sample is at t = 0 (for logger timestamps).
    Zero,
}

/// Piecewise-linear signal through samples `(times[k], values[k])`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PiecewiseLinear {
    times: Vec<f64>,
    values: Vec<f64>,
}

/// Why a set of samples is not a valid record, with the 0-based sample index.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    /// No samples.
    #[error("the record has no samples")]
    Empty,
    /// Lengths differ.
    #[error("{times} times but {values} values")]
    LengthMismatch {
        /// Number of times.
        times: usize,
        /// Number of values.
        values: usize,
    },
    /// A time or value is NaN or infinite.
    #[error("sample {index}: non-finite number")]
    NonFinite {
        /// Sample index.
        index: usize,
    },
    /// Time goes backwards.
    #[error("sample {index}: time {time} s is before the previous sample's {previous} s (times must not decrease)")]
    NonMonotonic {
        /// Sample index.
        index: usize,
        /// Its time.
        time: f64,
        /// The previous time.
        previous: f64,
    },
    /// More than two samples at one time.
    #[error("sample {index}: a third sample at time {time} s (a jump takes exactly two)")]
    TripleTime {
        /// Sample index.
        index: usize,
        /// The time.
        time: f64,
    },
    /// The record starts after the simulated window ends, so the input would be zero
    /// throughout.
    #[error(
        "the record starts at t = {first_time} s, after the simulated window [0, {window_end}] s \
         ends: the input would be zero throughout (shift the record to start at t = 0, or \
         simulate past its start)"
    )]
    OutsideWindow {
        /// Time of the first sample, s.
        first_time: f64,
        /// End of the simulated window, s.
        window_end: f64,
    },
    /// Negative time.
    #[error("sample {index}: time {time} s is negative (records start at t >= 0)")]
    NegativeTime {
        /// Sample index.
        index: usize,
        /// The time.
        time: f64,
    },
}

impl PiecewiseLinear {
    /// Builds a record, checking every rule of the module doc.
    pub fn new(times: Vec<f64>, values: Vec<f64>) -> Result<Self, RecordError> {
        if times.len() != values.len() {
            return Err(RecordError::LengthMismatch {
                times: times.len(),
                values: values.len(),
            });
        }
        if times.is_empty() {
            return Err(RecordError::Empty);
        }
        for (index, (&t, &v)) in times.iter().zip(&values).enumerate() {
            if !t.is_finite() || !v.is_finite() {
                return Err(RecordError::NonFinite { index });
            }
            if t < 0.0 {
                return Err(RecordError::NegativeTime { index, time: t });
            }
            if index > 0 {
                let previous = times[index - 1];
                if t < previous {
                    return Err(RecordError::NonMonotonic {
                        index,
                        time: t,
                        previous,
                    });
                }
                if index > 1 && t == previous && t == times[index - 2] {
                    return Err(RecordError::TripleTime { index, time: t });
                }
            }
        }
        Ok(Self { times, values })
    }

    /// Sample times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Sample values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Time of the first sample, s.
    pub fn start_time(&self) -> f64 {
        self.times[0]
    }

    /// Whether the record has a sample inside the simulated window `[0, window_end]` before
    /// its end, i.e. its first sample is earlier than `window_end` (s).
    pub fn overlaps_window(&self, window_end: f64) -> bool {
        self.start_time() < window_end
    }

    /// [`RecordError::OutsideWindow`] unless [`Self::overlaps_window`].
    pub fn check_overlap(&self, window_end: f64) -> Result<(), RecordError> {
        if self.overlaps_window(window_end) {
            Ok(())
        } else {
            Err(RecordError::OutsideWindow {
                first_time: self.start_time(),
                window_end,
            })
        }
    }

    /// The record with its time axis as `start` says: unchanged, or shifted by minus its
    /// first time so that it starts at t = 0. The shift keeps the order of the times
    /// (rounding is monotone), and the result is checked again.
    pub fn with_start(self, start: RecordStart) -> Result<Self, RecordError> {
        match start {
            RecordStart::AsIs => Ok(self),
            RecordStart::Zero => {
                let t0 = self.start_time();
                let times = self.times.iter().map(|t| t - t0).collect();
                Self::new(times, self.values)
            }
        }
    }

    /// Time of the last sample, s.
    pub fn end_time(&self) -> f64 {
        *self.times.last().expect("non-empty")
    }

    /// Value just after `t` (right limit).
    pub fn value_right(&self, t: f64) -> f64 {
        // first index with times[k] > t
        let k = self.times.partition_point(|&x| x <= t);
        self.interpolate(k, t, true)
    }

    /// Value just before `t` (left limit).
    pub fn value_left(&self, t: f64) -> f64 {
        // first index with times[k] >= t
        let k = self.times.partition_point(|&x| x < t);
        self.interpolate(k, t, false)
    }

    /// A cursor for samples at non-decreasing times ([`RecordCursor`]).
    pub fn cursor(&self) -> RecordCursor<'_> {
        RecordCursor {
            record: self,
            hints: [0; 3],
        }
    }

    /// Value at `t`; at a jump, the value after it.
    pub fn value(&self, t: f64) -> f64 {
        self.value_right(t)
    }

    fn interpolate(&self, k: usize, t: f64, right: bool) -> f64 {
        let n = self.times.len();
        if k == 0 {
            // before (or, for the left limit, at) the first sample
            return if !right && t > self.times[0] {
                self.values[0]
            } else {
                0.0
            };
        }
        if k >= n {
            return self.values[n - 1];
        }
        let (t0, t1) = (self.times[k - 1], self.times[k]);
        let (v0, v1) = (self.values[k - 1], self.values[k]);
        if t1 == t0 {
            return if right { v1 } else { v0 };
        }
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }

    /// Reads a two-column CSV with header `t,<value_column>` (SI units).
    pub fn read_csv(path: &Path, value_column: &str) -> Result<Self, InputError> {
        let text = crate::bounded_read::read_text_capped(path, RECORD_FILE_LIMIT_BYTES, "record")?;
        Self::parse_csv(&text, path, value_column)
    }

    /// Parses CSV text; `path` names it in errors.
    pub fn parse_csv(text: &str, path: &Path, value_column: &str) -> Result<Self, InputError> {
        let rec_err = |line: usize, message: String| InputError::Record {
            file: path.to_path_buf(),
            line,
            message,
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| rec_err(1, format!("unreadable header: {e}")))?
            .clone();
        let cols: Vec<&str> = header.iter().collect();
        if cols != ["t", value_column] {
            return Err(rec_err(
                1,
                format!(
                    "header must be `t,{value_column}`, found `{}`",
                    cols.join(",")
                ),
            ));
        }
        let mut times = Vec::new();
        let mut values = Vec::new();
        let mut lines = Vec::new();
        let mut line_of = LineCounter::new(text.as_bytes());
        // one record reused for every row (no allocation per row)
        let mut row = csv::StringRecord::new();
        loop {
            let more = reader.read_record(&mut row).map_err(|e| {
                let line = e.position().map_or(0, |p| line_of.line_at(p.byte()));
                rec_err(line, format!("malformed row: {e}"))
            })?;
            if !more {
                break;
            }
            let line = row.position().map_or(0, |p| line_of.line_at(p.byte()));
            if row.len() != 2 {
                return Err(rec_err(
                    line,
                    format!("expected 2 fields, found {}", row.len()),
                ));
            }
            let parse = |s: &str, what: &str| {
                s.parse::<f64>()
                    .map_err(|_| rec_err(line, format!("{what} `{s}` is not a number")))
            };
            times.push(parse(&row[0], "t")?);
            values.push(parse(&row[1], value_column)?);
            lines.push(line);
        }
        Self::new(times, values).map_err(|e| {
            let line = match &e {
                RecordError::NonFinite { index }
                | RecordError::NonMonotonic { index, .. }
                | RecordError::TripleTime { index, .. }
                | RecordError::NegativeTime { index, .. } => lines[*index],
                _ => 2,
            };
            rec_err(line, e.to_string())
        })
    }
}

/// 1-based line numbers of byte offsets met in increasing order, counted from the text
/// itself (the CSV reader's own line count is off with `\r\n` and blank lines).
struct LineCounter<'a> {
    text: &'a [u8],
    offset: usize,
    line: usize,
}

impl<'a> LineCounter<'a> {
    fn new(text: &'a [u8]) -> Self {
        Self {
            text,
            offset: 0,
            line: 1,
        }
    }

    /// Line of the row starting at byte `offset`, past any line ends and `#` comment lines
    /// there (the reader may put a row's start on the `\n` of a `\r\n`, a blank line or a
    /// comment before it); offsets must not decrease between calls (each byte is scanned
    /// once or twice: linear time in all).
    fn line_at(&mut self, offset: u64) -> usize {
        let text = self.text;
        let mut end = (offset as usize).min(text.len());
        while end < text.len() && matches!(text[end], b'\r' | b'\n' | b'#') {
            if text[end] == b'#' {
                // a comment runs to its line end
                while end < text.len() && text[end] != b'\n' {
                    end += 1;
                }
            } else {
                end += 1;
            }
        }
        if end > self.offset {
            self.line += self.text[self.offset..end]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            self.offset = end;
        }
        self.line
    }
}

/// Samples of a [`PiecewiseLinear`] at non-decreasing times: the values of
/// [`PiecewiseLinear::value_right`] and [`PiecewiseLinear::value_left`], bit for bit, from
/// indices that only move forward, so that sampling a record of `S` samples at `N` times
/// costs `O(N + S)` instead of `O(N log S)` bisections (whose branches a processor cannot
/// predict). A query before the previous one falls back to the bisection.
#[derive(Debug, Clone)]
pub struct RecordCursor<'a> {
    record: &'a PiecewiseLinear,
    /// The last answers: right limit, left limit, [`RecordCursor::partition_point`].
    hints: [usize; 3],
}

/// `times.partition_point(before)` searched forward from `*hint` (moved to the answer).
fn partition_from(times: &[f64], hint: &mut usize, before: impl Fn(f64) -> bool) -> usize {
    let mut k = (*hint).min(times.len());
    if k > 0 && !before(times[k - 1]) {
        k = times.partition_point(|&x| before(x));
    } else {
        while k < times.len() && before(times[k]) {
            k += 1;
        }
    }
    *hint = k;
    k
}

impl RecordCursor<'_> {
    /// [`PiecewiseLinear::value_right`].
    pub fn value_right(&mut self, t: f64) -> f64 {
        let k = partition_from(&self.record.times, &mut self.hints[0], |x| x <= t);
        self.record.interpolate(k, t, true)
    }

    /// [`PiecewiseLinear::value_left`].
    pub fn value_left(&mut self, t: f64) -> f64 {
        let k = partition_from(&self.record.times, &mut self.hints[1], |x| x < t);
        self.record.interpolate(k, t, false)
    }

    /// The record's times.
    pub fn times(&self) -> &[f64] {
        &self.record.times
    }

    /// `times().partition_point(before)` for a predicate true on a prefix of the times that
    /// does not shrink from one call to the next.
    pub fn partition_point(&mut self, before: impl Fn(f64) -> bool) -> usize {
        partition_from(&self.record.times, &mut self.hints[2], before)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_jumps() {
        let r = PiecewiseLinear::new(vec![0.0, 1.0, 1.0, 2.0], vec![0.0, 2.0, 5.0, 5.0]).unwrap();
        assert_eq!(r.value(0.5), 1.0);
        assert_eq!(r.value_left(1.0), 2.0);
        assert_eq!(r.value_right(1.0), 5.0);
        assert_eq!(r.value(3.0), 5.0);
        assert_eq!(r.value(-1.0), 0.0);
    }

    /// The cursor's samples are the bisection's, bit for bit, at non-decreasing times (with
    /// repeats and the jump's own time) and after a step back (the fallback).
    #[test]
    fn the_cursor_samples_as_the_bisection_does() {
        let r = PiecewiseLinear::new(
            vec![0.0, 0.3, 1.0, 1.0, 2.0, 2.5],
            vec![0.0, -1.0, 2.0, 5.0, 5.0, 0.5],
        )
        .unwrap();
        let mut c = r.cursor();
        for t in [
            -1.0, 0.0, 0.1, 0.3, 0.3, 0.7, 1.0, 1.0, 1.5, 2.0, 2.2, 3.0, 0.2, 1.0, 4.0,
        ] {
            assert_eq!(
                c.value_right(t).to_bits(),
                r.value_right(t).to_bits(),
                "t = {t}"
            );
            assert_eq!(
                c.value_left(t).to_bits(),
                r.value_left(t).to_bits(),
                "t = {t}"
            );
            let k = c.partition_point(|x| x < t);
            assert_eq!(k, r.times().partition_point(|&x| x < t), "t = {t}");
        }
    }

    #[test]
    fn rejects_decreasing_time() {
        let e = PiecewiseLinear::new(vec![0.0, 1.0, 0.5], vec![0.0; 3]).unwrap_err();
        assert!(matches!(e, RecordError::NonMonotonic { index: 2, .. }));
    }

    #[test]
    fn csv_names_line() {
        let text = "t,force\n0,1\n0.1,x\n";
        let e = PiecewiseLinear::parse_csv(text, Path::new("f.csv"), "force").unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("f.csv, line 3"), "{msg}");
    }

    #[test]
    fn line_numbers_count_crlf_blank_and_comment_lines() {
        for (text, line) in [
            ("t,force\r\n0,1\r\n0.1,x\r\n", 3),
            ("t,force\n\n0,1\n\n\n0.1,x\n", 6),
            ("t,force\r\n\r\n0,1\r\n# note\r\n0.1,x\r\n", 5),
            ("# header note\nt,force\n0,1\n0.1,x\n", 4),
        ] {
            let e = PiecewiseLinear::parse_csv(text, Path::new("f.csv"), "force").unwrap_err();
            let msg = e.to_string();
            assert!(
                msg.contains(&format!("f.csv, line {line}:")),
                "{text:?}: {msg}"
            );
        }
        // a rule broken after parsing (time going back) names the row's line too
        let text = "t,force\r\n\r\n0,1\r\n1,1\r\n\r\n0.5,1\r\n";
        let msg = PiecewiseLinear::parse_csv(text, Path::new("f.csv"), "force")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("f.csv, line 6:"), "{msg}");
    }

    #[test]
    fn window_overlap_and_shift_to_zero() {
        let r = PiecewiseLinear::new(vec![1000.0, 1000.5, 1001.0], vec![1.0, 2.0, 3.0]).unwrap();
        assert!(!r.overlaps_window(5.0));
        assert!(matches!(
            r.check_overlap(5.0),
            Err(RecordError::OutsideWindow {
                first_time: 1000.0,
                window_end: 5.0
            })
        ));
        let z = r.clone().with_start(RecordStart::Zero).unwrap();
        assert_eq!(z.times(), [0.0, 0.5, 1.0]);
        assert_eq!(z.values(), r.values());
        assert!(z.check_overlap(5.0).is_ok());
        assert_eq!(r.clone().with_start(RecordStart::AsIs).unwrap(), r);
    }
}
