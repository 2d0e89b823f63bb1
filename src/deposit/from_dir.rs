//! Reads the nozzle motion that `boomdyn drive --out DIR` writes (the drive contract):
//! `DIR/nozzles.csv` (`t`, then one column `y=<m>` per nozzle, increasing y: each nozzle's
//! vertical displacement from static equilibrium, m, up positive) and `DIR/summary.json`
//! (`speed_m_s`); for one component of the motion ([`super::components`]) also
//! `DIR/drive.csv`'s `frame_z` (mount heave, m) and `frame_roll` (rad) on the same times.

use std::path::Path;

use super::components::MotionParts;
use super::motion::NozzleMotion;
use crate::error::InputError;

/// Reads `dir/nozzles.csv` and the speed from `dir/summary.json`.
pub fn read_nozzle_motion(dir: &Path) -> Result<NozzleMotion, InputError> {
    let csv_path = dir.join("nozzles.csv");
    let text = std::fs::read_to_string(&csv_path).map_err(|source| InputError::Read {
        file: csv_path.clone(),
        source,
    })?;
    let (lateral_positions_m, time_s, displacement_m) = parse_nozzles_csv(&text, &csv_path)?;
    let summary_path = dir.join("summary.json");
    let summary = std::fs::read_to_string(&summary_path).map_err(|source| InputError::Read {
        file: summary_path.clone(),
        source,
    })?;
    let speed_m_s = read_speed(&summary, &summary_path)?;
    Ok(NozzleMotion {
        source: csv_path.display().to_string(),
        lateral_positions_m,
        time_s,
        displacement_m,
        speed_m_s,
    })
}

/// Largest difference between `drive.csv`'s and `nozzles.csv`'s times, s (both are written
/// from the same samples at 10 significant digits: equal in a drive folder).
pub const TIME_MATCH_S: f64 = 1e-9;

/// Reads the folder's nozzle motion and, if `with_frame`, the frame's heave and roll from
/// `dir/drive.csv` (they must be sampled at the nozzle record's times).
pub fn read_motion_parts(dir: &Path, with_frame: bool) -> Result<MotionParts, InputError> {
    let full = read_nozzle_motion(dir)?;
    if !with_frame {
        return Ok(MotionParts {
            full,
            heave_m: None,
            roll_rad: None,
        });
    }
    let path = dir.join("drive.csv");
    let text = std::fs::read_to_string(&path).map_err(|source| InputError::Read {
        file: path.clone(),
        source,
    })?;
    let columns = parse_named_columns(&text, &path, &["t", "frame_z", "frame_roll"])?;
    let err = |line: usize, message: String| InputError::Record {
        file: path.clone(),
        line,
        message,
    };
    if columns[0].len() != full.time_s.len() {
        return Err(err(
            1,
            format!(
                "{} samples, nozzles.csv has {}: both must hold the same drive",
                columns[0].len(),
                full.time_s.len()
            ),
        ));
    }
    for (k, (a, b)) in columns[0].iter().zip(&full.time_s).enumerate() {
        if (a - b).abs() > TIME_MATCH_S {
            return Err(err(
                k + 2,
                format!("t = {a} s, nozzles.csv has t = {b} s: both must hold the same drive"),
            ));
        }
    }
    let mut columns = columns.into_iter().skip(1);
    Ok(MotionParts {
        full,
        heave_m: columns.next(),
        roll_rad: columns.next(),
    })
}

/// The columns `wanted` (by header name, in that order) of a CSV with a header line.
pub fn parse_named_columns(
    text: &str,
    path: &Path,
    wanted: &[&str],
) -> Result<Vec<Vec<f64>>, InputError> {
    let err = |line: usize, message: String| InputError::Record {
        file: path.to_path_buf(),
        line,
        message,
    };
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim()).unwrap_or_default();
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let index: Vec<usize> = wanted
        .iter()
        .map(|w| {
            names
                .iter()
                .position(|n| n == w)
                .ok_or_else(|| err(1, format!("no column `{w}` in the header `{header}`")))
        })
        .collect::<Result<_, _>>()?;
    let mut columns = vec![Vec::new(); wanted.len()];
    for (i, line) in lines {
        let Some(fields) = data_row(path, i, line, names.len())? else {
            continue;
        };
        for (c, &j) in index.iter().enumerate() {
            match fields[j].parse::<f64>() {
                Ok(v) if v.is_finite() => columns[c].push(v),
                _ => {
                    return Err(err(
                        i + 1,
                        format!("`{}` = `{}` is not a finite number", wanted[c], fields[j]),
                    ))
                }
            }
        }
    }
    Ok(columns)
}

/// The trimmed fields of data line `index` (0-based) of a CSV whose header has `width`
/// columns; `None` for a blank line.
fn data_row<'a>(
    path: &Path,
    index: usize,
    line: &'a str,
    width: usize,
) -> Result<Option<Vec<&'a str>>, InputError> {
    if line.trim().is_empty() {
        return Ok(None);
    }
    let fields: Vec<&str> = line.split(',').map(str::trim).collect();
    if fields.len() != width {
        return Err(InputError::Record {
            file: path.to_path_buf(),
            line: index + 1,
            message: format!("expected {width} fields, found {}", fields.len()),
        });
    }
    Ok(Some(fields))
}

/// `speed_m_s` of a `summary.json`.
pub fn read_speed(text: &str, path: &Path) -> Result<f64, InputError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| InputError::Parse {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    match value.get("speed_m_s").and_then(serde_json::Value::as_f64) {
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        other => Err(InputError::invalid(
            path.display().to_string(),
            "speed_m_s",
            other.map_or("missing".to_string(), |v| v.to_string()),
            "a finite number > 0 m/s is needed",
        )),
    }
}

/// Nozzle positions, times and per-nozzle displacement histories of a `nozzles.csv` text.
#[allow(clippy::type_complexity)]
pub fn parse_nozzles_csv(
    text: &str,
    path: &Path,
) -> Result<(Vec<f64>, Vec<f64>, Vec<Vec<f64>>), InputError> {
    let err = |line: usize, message: String| InputError::Record {
        file: path.to_path_buf(),
        line,
        message,
    };
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim()).unwrap_or_default();
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names.first() != Some(&"t") || names.len() < 2 {
        return Err(err(
            1,
            format!("header must be `t,y=<m>,...`, found `{header}`"),
        ));
    }
    let mut positions = Vec::with_capacity(names.len() - 1);
    for name in &names[1..] {
        match name.strip_prefix("y=").map(str::parse::<f64>) {
            Some(Ok(y)) if y.is_finite() => {
                if positions.last().is_some_and(|&p| y <= p) {
                    return Err(err(1, format!("column `{name}` is not in increasing y")));
                }
                positions.push(y);
            }
            _ => return Err(err(1, format!("column `{name}` is not `y=<metres>`"))),
        }
    }
    let mut time = Vec::new();
    let mut histories = vec![Vec::new(); positions.len()];
    for (i, line) in lines {
        let Some(fields) = data_row(path, i, line, names.len())? else {
            continue;
        };
        for (c, f) in fields.iter().enumerate() {
            let v: f64 = match f.parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    return Err(err(
                        i + 1,
                        format!("`{}` = `{f}` is not a finite number", names[c]),
                    ))
                }
            };
            if c == 0 {
                if time.last().is_some_and(|&t| v <= t) {
                    return Err(err(i + 1, format!("t = {v} s is not after the previous")));
                }
                time.push(v);
            } else {
                histories[c - 1].push(v);
            }
        }
    }
    if time.len() < 2 {
        return Err(err(
            1,
            format!("needs at least 2 samples, found {}", time.len()),
        ));
    }
    Ok((positions, time, histories))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_contract_layout() {
        let text = "t,y=-0.500,y=0.000,y=0.500\n0,0,0,0\n0.001,-0.01,0,0.02\n";
        let (y, t, d) = parse_nozzles_csv(text, Path::new("n.csv")).unwrap();
        assert_eq!(y, vec![-0.5, 0.0, 0.5]);
        assert_eq!(t, vec![0.0, 0.001]);
        assert_eq!(d[2], vec![0.0, 0.02]);
        for bad in [
            "x,y=0\n0,0\n1,0\n",
            "t,z=0\n0,0\n1,0\n",
            "t,y=0,y=0\n0,0,0\n1,0,0\n",
            "t,y=0\n0,0\n0,0\n",
            "t,y=0\n0,0\n1\n",
            "t,y=0\n0,nan\n1,0\n",
        ] {
            assert!(parse_nozzles_csv(bad, Path::new("n.csv")).is_err(), "{bad}");
        }
        assert!(read_speed("{\"speed_m_s\": 0}", Path::new("s.json")).is_err());
        assert_eq!(
            read_speed("{\"speed_m_s\": 2}", Path::new("s.json")).unwrap(),
            2.0
        );
    }
}
