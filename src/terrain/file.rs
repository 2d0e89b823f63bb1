//! A road profile from a CSV file: header `x_m,left_m,right_m`, then one sample a line (m),
//! x non-decreasing (a repeated x is a vertical step), linear between samples, the end values
//! held outside. Blank lines and lines starting with `#` are skipped.
//!
//! Every malformed line is an [`InputError::Record`] naming the file, the 1-based line, the
//! field, the value and the rule.

use std::path::Path;

use super::sampled::SampledTracks;
use crate::error::InputError;

/// The required header fields, in order.
const HEADER: [&str; 3] = ["x_m", "left_m", "right_m"];

/// Reads and checks a profile file.
pub fn read_profile_csv(path: &Path) -> Result<SampledTracks, InputError> {
    let text = std::fs::read_to_string(path).map_err(|source| InputError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    parse_profile_csv(&text, path)
}

/// Parses and checks profile text; `path` names it in errors.
pub fn parse_profile_csv(text: &str, path: &Path) -> Result<SampledTracks, InputError> {
    let err = |line: usize, message: String| InputError::Record {
        file: path.to_path_buf(),
        line,
        message,
    };
    let mut header_seen = false;
    let (mut x, mut left, mut right) = (Vec::new(), Vec::new(), Vec::new());
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = trimmed.split(',').map(str::trim).collect();
        if !header_seen {
            if fields != HEADER {
                return Err(err(
                    line,
                    format!("header `{trimmed}`: must be `{}`", HEADER.join(",")),
                ));
            }
            header_seen = true;
            continue;
        }
        if fields.len() != HEADER.len() {
            return Err(err(
                line,
                format!(
                    "`{trimmed}`: has {} fields, must have 3 ({})",
                    fields.len(),
                    HEADER.join(",")
                ),
            ));
        }
        let mut values = [0.0; 3];
        for ((v, &name), &field) in values.iter_mut().zip(&HEADER).zip(&fields) {
            let parsed: f64 = field.parse().map_err(|_| {
                err(
                    line,
                    format!("field `{name}` = `{field}`: must be a number"),
                )
            })?;
            if !parsed.is_finite() {
                return Err(err(
                    line,
                    format!("field `{name}` = `{field}`: must be finite"),
                ));
            }
            *v = parsed;
        }
        if let Some(&prev) = x.last() {
            if values[0] < prev {
                return Err(err(
                    line,
                    format!(
                        "field `x_m` = `{}`: x must not decrease (previous sample {prev})",
                        fields[0]
                    ),
                ));
            }
        }
        x.push(values[0]);
        left.push(values[1]);
        right.push(values[2]);
    }
    if !header_seen {
        return Err(err(
            1,
            format!("empty file: needs the header `{}`", HEADER.join(",")),
        ));
    }
    if x.is_empty() {
        return Err(err(
            text.lines().count().max(1),
            "no samples after the header: needs at least one".into(),
        ));
    }
    SampledTracks::new(x, left, right)
}
