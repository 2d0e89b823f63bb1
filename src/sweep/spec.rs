//! What a sweep varies: a Cartesian product of parameter lists, from a sweep file (TOML) or
//! from command-line lists.
//!
//! ```toml
//! speeds_kmh = [4.0, 6.0, 8.0]
//! lengths_m = [4.0, 5.0, 6.0]
//! fixed_end_mass_kg = [50.0, 100.0, 200.0]
//! suspension_stiffness_n_per_m = [84000.0]
//! suspension_damping_n_s_per_m = [472.4]
//! sections = ["A", "B"]          # the paper's Table 2 sections, or named ones below
//! [[custom_sections]]
//! name = "C"
//! area_m2 = 1.8e-3
//! second_moment_of_area_m4 = 1.5e-7
//! ```
//!
//! An absent list keeps the base model's value. Speeds need a pulse force: inside the model's
//! table it is interpolated, outside it `pulse_force_n` must be given.

use std::path::Path;

use serde::Deserialize;

use crate::error::InputError;
use crate::model::{
    parse_model, ForwardSpeed, Model, DEFAULT_MODEL_TOML, DEFAULT_MODEL_TYPE_B_TOML,
};

/// Most cases a sweep may have: 2^53, so that every index is exact in the CSV's `case`
/// column (read back as a number). Cases are enumerated lazily, so this bounds no memory.
pub const MAX_CASES: u64 = 1 << 53;

/// A named cross-section (area and second moment; material from the model).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedSection {
    /// Label.
    pub name: String,
    /// Area, m^2.
    pub area_m2: f64,
    /// Second moment of area, m^4.
    pub second_moment_of_area_m4: f64,
}

/// The sweep file, as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Forward speeds, km/h.
    #[serde(default)]
    pub speeds_kmh: Vec<f64>,
    /// Pulse force for every case, N (overrides the model's table).
    pub pulse_force_n: Option<f64>,
    /// One-side boom lengths, m.
    #[serde(default)]
    pub lengths_m: Vec<f64>,
    /// Fixed-end masses m2, kg.
    #[serde(default)]
    pub fixed_end_mass_kg: Vec<f64>,
    /// Suspension stiffnesses k2, N/m.
    #[serde(default)]
    pub suspension_stiffness_n_per_m: Vec<f64>,
    /// Suspension dampings c2, N s/m.
    #[serde(default)]
    pub suspension_damping_n_s_per_m: Vec<f64>,
    /// Section names: "A", "B" (paper Table 2) or names of `custom_sections`.
    #[serde(default)]
    pub sections: Vec<String>,
    /// Extra named sections.
    #[serde(default)]
    pub custom_sections: Vec<NamedSection>,
}

/// One case of a sweep, SI.
#[derive(Debug, Clone)]
pub struct Case {
    /// Index in the product, from 0.
    pub index: u64,
    /// Speed.
    pub speed: ForwardSpeed,
    /// Pulse force, N.
    pub pulse_force: f64,
    /// Section label.
    pub section: String,
    /// The model of this case.
    pub model: Model,
}

/// The validated sweep: the base model and the lists of the product, never the product
/// itself. Case `i` is decoded from `i` in mixed radix, the damping list varying fastest, then
/// stiffness, mass, length, section, and the speed slowest ([`SweepSpec::fill_case`]).
#[derive(Debug, Clone)]
pub struct SweepSpec {
    /// The base model (every case is a copy with the swept fields replaced).
    pub base: Model,
    /// Speeds, m/s, each with its pulse force, N.
    pub speeds: Vec<(ForwardSpeed, f64)>,
    /// Sections.
    pub sections: Vec<NamedSection>,
    /// One-side boom lengths, m.
    pub lengths: Vec<f64>,
    /// Fixed-end masses m2, kg.
    pub masses: Vec<f64>,
    /// Suspension stiffnesses k2, N/m.
    pub stiffnesses: Vec<f64>,
    /// Suspension dampings c2, N s/m.
    pub dampings: Vec<f64>,
    /// Number of cases (the product of the list lengths).
    pub count: u64,
}

impl SweepSpec {
    /// Number of cases.
    pub fn len(&self) -> u64 {
        self.count
    }

    /// True when the sweep has no case (never: an absent list keeps the base value).
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Case `index` (< [`SweepSpec::len`]), built anew.
    pub fn case(&self, index: u64) -> Case {
        let mut c = Case {
            index: 0,
            speed: self.speeds[0].0,
            pulse_force: 0.0,
            section: String::new(),
            model: self.base.clone(),
        };
        self.fill_case(index, &mut c);
        c
    }

    /// Overwrites `case` (a case of this spec, or from [`SweepSpec::case`]) with case `index`,
    /// reusing its allocations: the worker's per-case cost without a model clone.
    pub fn fill_case(&self, index: u64, case: &mut Case) {
        assert!(index < self.count, "case {index} of {}", self.count);
        let mut rest = index;
        let mut digit = |n: usize| {
            let d = (rest % n as u64) as usize;
            rest /= n as u64;
            d
        };
        let c2 = self.dampings[digit(self.dampings.len())];
        let k2 = self.stiffnesses[digit(self.stiffnesses.len())];
        let m2 = self.masses[digit(self.masses.len())];
        let length = self.lengths[digit(self.lengths.len())];
        let section = &self.sections[digit(self.sections.len())];
        let (speed, pulse_force) = self.speeds[digit(self.speeds.len())];
        case.index = index;
        case.speed = speed;
        case.pulse_force = pulse_force;
        case.section.clone_from(&section.name);
        let model = &mut case.model;
        model.boom.length = length;
        model.boom.section.area = section.area_m2;
        model.boom.section.second_moment_of_area = section.second_moment_of_area_m4;
        model.boom.section_name.clone_from(&section.name);
        model.suspension.fixed_end_mass = m2;
        model.suspension.stiffness = k2;
        model.suspension.damping = c2;
    }

    /// The lists and the base model as text, one `key = value` line each: what makes two
    /// sweeps the same sweep (resume and merge compare it). Numbers in the CSV's shortest
    /// round-trip form; the base model by an FNV-1a 64-bit hash of its JSON (its `source` path
    /// left out, so a copy of the file elsewhere is the same model).
    pub fn describe(&self) -> String {
        let list = |v: &mut dyn Iterator<Item = f64>| {
            let mut s = String::from("[");
            for (i, x) in v.enumerate() {
                if i > 0 {
                    s.push_str(", ");
                }
                crate::output::write_number(x, &mut s);
            }
            s.push(']');
            s
        };
        let mut base = self.base.clone();
        base.source.clear();
        let json = serde_json::to_string(&base).expect("a model serialises");
        let sections: Vec<String> = self
            .sections
            .iter()
            .map(|s| {
                let mut t = format!("{:?} ", s.name);
                crate::output::write_number(s.area_m2, &mut t);
                t.push(' ');
                crate::output::write_number(s.second_moment_of_area_m4, &mut t);
                t
            })
            .collect();
        format!(
            "speeds_m_per_s = {}\npulse_forces_n = {}\nsections = [{}]\nlengths_m = {}\n\
             fixed_end_mass_kg = {}\nsuspension_stiffness_n_per_m = {}\n\
             suspension_damping_n_s_per_m = {}\ncases = {}\nbase_model_fnv1a64 = {:016x}\n",
            list(&mut self.speeds.iter().map(|s| s.0.m_per_s())),
            list(&mut self.speeds.iter().map(|s| s.1)),
            sections.join(", "),
            list(&mut self.lengths.iter().copied()),
            list(&mut self.masses.iter().copied()),
            list(&mut self.stiffnesses.iter().copied()),
            list(&mut self.dampings.iter().copied()),
            self.count,
            fnv1a64(json.as_bytes()),
        )
    }
}

/// FNV-1a, 64 bit: a fixed, documented hash (std's hasher may change between releases).
pub(crate) fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn check_list(source: &str, field: &str, v: &[f64], rule_positive: bool) -> Result<(), InputError> {
    for (i, &x) in v.iter().enumerate() {
        let ok = x.is_finite() && if rule_positive { x > 0.0 } else { x >= 0.0 };
        if !ok {
            return Err(InputError::invalid(
                source,
                format!("{field}[{i}]"),
                x,
                if rule_positive {
                    "must be a finite number > 0"
                } else {
                    "must be a finite number >= 0"
                },
            ));
        }
    }
    Ok(())
}

impl SweepFile {
    /// Reads a sweep file.
    pub fn read(path: &Path) -> Result<Self, InputError> {
        let text = std::fs::read_to_string(path).map_err(|source| InputError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        toml::from_str(&text).map_err(|e| InputError::Parse {
            file: path.display().to_string(),
            message: e.to_string().trim_end().to_string(),
        })
    }

    /// Expands the product over a base model; `source` names the sweep in errors.
    pub fn expand(&self, base: &Model, source: &str) -> Result<SweepSpec, InputError> {
        check_list(source, "speeds_kmh", &self.speeds_kmh, true)?;
        check_list(source, "lengths_m", &self.lengths_m, true)?;
        check_list(source, "fixed_end_mass_kg", &self.fixed_end_mass_kg, true)?;
        check_list(
            source,
            "suspension_stiffness_n_per_m",
            &self.suspension_stiffness_n_per_m,
            true,
        )?;
        check_list(
            source,
            "suspension_damping_n_s_per_m",
            &self.suspension_damping_n_s_per_m,
            false,
        )?;
        if let Some(f) = self.pulse_force_n {
            if !f.is_finite() {
                return Err(InputError::invalid(
                    source,
                    "pulse_force_n",
                    f,
                    "must be a finite number",
                ));
            }
        }
        let or = |v: &[f64], d: f64| if v.is_empty() { vec![d] } else { v.to_vec() };
        let speeds = if self.speeds_kmh.is_empty() {
            vec![base.default_speed]
        } else {
            self.speeds_kmh
                .iter()
                .map(|&v| ForwardSpeed::from_km_h(source, "speeds_kmh", v))
                .collect::<Result<Vec<_>, _>>()?
        };
        let lengths = or(&self.lengths_m, base.boom.length);
        let masses = or(&self.fixed_end_mass_kg, base.suspension.fixed_end_mass);
        let stiffs = or(
            &self.suspension_stiffness_n_per_m,
            base.suspension.stiffness,
        );
        let damps = or(&self.suspension_damping_n_s_per_m, base.suspension.damping);
        let sections = self.sections(base, source)?;
        let speeds = speeds
            .into_iter()
            .map(|speed| {
                let force = match self.pulse_force_n {
                    Some(f) => f,
                    None => base.pulse_force_at(speed).map_err(|_| {
                        InputError::invalid(
                            source,
                            "speeds_kmh",
                            speed.km_h(),
                            "outside the model's pulse table: give pulse_force_n (parameter \
                             `pulse_force`)",
                        )
                    })?,
                };
                Ok((speed, force))
            })
            .collect::<Result<Vec<_>, InputError>>()?;
        let count = [
            speeds.len(),
            sections.len(),
            lengths.len(),
            masses.len(),
            stiffs.len(),
            damps.len(),
        ]
        .iter()
        .try_fold(1u64, |n, &len| n.checked_mul(len as u64))
        .filter(|&n| n <= MAX_CASES)
        .ok_or_else(|| {
            InputError::invalid(
                source,
                "lists",
                format!(
                    "{} x {} x {} x {} x {} x {}",
                    speeds.len(),
                    sections.len(),
                    lengths.len(),
                    masses.len(),
                    stiffs.len(),
                    damps.len()
                ),
                format!("the product of the list lengths must not exceed {MAX_CASES} cases"),
            )
        })?;
        Ok(SweepSpec {
            base: base.clone(),
            speeds,
            sections,
            lengths,
            masses,
            stiffnesses: stiffs,
            dampings: damps,
            count,
        })
    }

    fn sections(&self, base: &Model, source: &str) -> Result<Vec<NamedSection>, InputError> {
        let own = NamedSection {
            name: base.boom.section_name.clone(),
            area_m2: base.boom.section.area,
            second_moment_of_area_m4: base.boom.section.second_moment_of_area,
        };
        if self.sections.is_empty() {
            return Ok(vec![own]);
        }
        let paper = |text: &str, name: &str| {
            let m = parse_model(text, name).expect("embedded models are valid");
            NamedSection {
                name: m.boom.section_name.clone(),
                area_m2: m.boom.section.area,
                second_moment_of_area_m4: m.boom.section.second_moment_of_area,
            }
        };
        let mut known = vec![
            paper(DEFAULT_MODEL_TOML, "A"),
            paper(DEFAULT_MODEL_TYPE_B_TOML, "B"),
        ];
        for (i, c) in self.custom_sections.iter().enumerate() {
            for (field, v) in [
                ("area_m2", c.area_m2),
                ("second_moment_of_area_m4", c.second_moment_of_area_m4),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(InputError::invalid(
                        source,
                        format!("custom_sections[{i}].{field}"),
                        v,
                        "must be a finite number > 0",
                    ));
                }
            }
            known.push(c.clone());
        }
        self.sections
            .iter()
            .enumerate()
            .map(|(i, name)| {
                known
                    .iter()
                    .rev()
                    .find(|s| &s.name == name)
                    .cloned()
                    .ok_or_else(|| {
                        InputError::invalid(
                            source,
                            format!("sections[{i}]"),
                            name,
                            "unknown section: use A, B or a name from custom_sections",
                        )
                    })
            })
            .collect()
    }
}
