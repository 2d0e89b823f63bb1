//! A sampled signal, linear between its samples: a measured or simulated axle force
//! (`t,force`) or root acceleration (`t,accel`).
//!
//! Times must be non-decreasing. Two samples at the same time make a jump (the value just
//! before and just after). The signal is zero before its first sample and holds its last
//! value after its last sample.

use std::path::Path;

use serde::Serialize;

use crate::error::InputError;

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
        let text = std::fs::read_to_string(path).map_err(|source| InputError::Read {
            file: path.to_path_buf(),
            source,
        })?;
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
        for row in reader.records() {
            let row = row.map_err(|e| {
                let line = e.position().map(|p| p.line() as usize).unwrap_or(0);
                rec_err(line, format!("malformed row: {e}"))
            })?;
            let line = row.position().map(|p| p.line() as usize).unwrap_or(0);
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
}
