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
//! table it is interpolated, outside it `pulse_force_n` must be given (not for `drive`, which
//! has no pulse).
//!
//! The FE methods and `drive` also sweep `elements = [20, 40]` (per boom). `drive` sweeps the
//! lists of [`super::drive_axes`]:
//!
//! ```toml
//! terrains = ["block", "iso8608"]
//! block_sides = ["left", "both"]
//! iso_classes = ["C", "D"]
//! seeds = [1, 2, 3]
//! correlated = false
//! boom_modes = [8, "full"]
//! contacts = ["envelope"]
//! couplings = ["two-way", "one-way"]
//! roll_suspensions = ["spring", "locked"]
//! ```
//!
//! A list that does not apply to the sweep's method is refused by name.

use std::path::Path;

use serde::Deserialize;

use super::drive_axes::{BoomModesEntry, DriveAxes, DriveCase, DriveLists};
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
    /// FE elements per boom (FE methods and `drive`).
    #[serde(default)]
    pub elements: Vec<usize>,
    /// Roads of `drive`: `block`, `iso8608`.
    #[serde(default)]
    pub terrains: Vec<String>,
    /// Tracks the block lies under (`drive`): `left`, `right`, `both`.
    #[serde(default)]
    pub block_sides: Vec<String>,
    /// ISO 8608 classes (`drive`): `A`..`H`.
    #[serde(default)]
    pub iso_classes: Vec<String>,
    /// ISO 8608 seeds (`drive`).
    #[serde(default)]
    pub seeds: Vec<u64>,
    /// ISO 8608 right track equal to the left (`drive`).
    #[serde(default)]
    pub correlated: bool,
    /// Modes per boom (`drive`): counts, or `"full"` for the full FE booms.
    #[serde(default)]
    pub boom_modes: Vec<BoomModesEntry>,
    /// Tyre contacts (`drive`): `point`, `envelope`.
    #[serde(default)]
    pub contacts: Vec<String>,
    /// Boom couplings (`drive`): `two-way`, `one-way`.
    #[serde(default)]
    pub couplings: Vec<String>,
    /// Frame roll suspensions (`drive`): `spring`, `locked`.
    #[serde(default)]
    pub roll_suspensions: Vec<String>,
}

/// Which lists a method sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodFamily {
    /// The closed form: the model's parameters and the pulse.
    ClosedForm,
    /// The FE boom (`fe`, `fe-modal`): also `elements`.
    Fe,
    /// The multibody drive: the model's parameters (no pulse), `elements` and the drive
    /// lists.
    Drive,
}

/// One case of a sweep, SI.
#[derive(Debug, Clone)]
pub struct Case {
    /// Index in the product, from 0.
    pub index: u64,
    /// Speed.
    pub speed: ForwardSpeed,
    /// Pulse force, N (0 for `drive`, which has no pulse).
    pub pulse_force: f64,
    /// Section label.
    pub section: String,
    /// The model of this case.
    pub model: Model,
    /// FE elements per boom; `None`: the method's own (no `elements` list).
    pub elements: Option<usize>,
    /// The drive options (`drive` only; the defaults otherwise).
    pub drive: DriveCase,
}

/// The validated sweep: the base model and the lists of the product, never the product
/// itself. Case `i` is decoded from `i` in mixed radix, the damping list varying fastest, then
/// stiffness, mass, length, section, speed, then elements and the drive lists (road, boom
/// modes, contact, coupling, roll suspension: slowest) ([`SweepSpec::fill_case`]). Lists of
/// one value do not change the indices.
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
    /// Elements per boom (`[None]`: the method's own).
    pub elements: Vec<Option<usize>>,
    /// The drive lists (`drive`; one default case otherwise).
    pub drive: DriveAxes,
    /// The lists this spec was expanded for.
    pub family: MethodFamily,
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
            elements: None,
            drive: DriveCase::default(),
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
        let elements = self.elements[digit(self.elements.len())];
        let d = &self.drive;
        let road = d.roads[digit(d.roads.len())];
        let boom_modes = d.boom_modes[digit(d.boom_modes.len())];
        let contact = d.contacts[digit(d.contacts.len())];
        let coupling = d.couplings[digit(d.couplings.len())];
        let roll_locked = d.roll_locked[digit(d.roll_locked.len())];
        case.elements = elements;
        case.drive = DriveCase {
            road,
            boom_modes,
            contact,
            coupling,
            roll_locked,
        };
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
        let pulses = match self.family {
            MethodFamily::Drive => String::new(),
            _ => format!(
                "pulse_forces_n = {}\n",
                list(&mut self.speeds.iter().map(|s| s.1))
            ),
        };
        let mut extra = String::new();
        if self.elements != [None] {
            let e: Vec<String> = self
                .elements
                .iter()
                .map(|e| e.map_or("default".into(), |n| n.to_string()))
                .collect();
            extra.push_str(&format!("elements = [{}]\n", e.join(", ")));
        }
        if self.family == MethodFamily::Drive {
            extra.push_str(&self.drive.describe());
        }
        format!(
            "speeds_m_per_s = {}\n{pulses}sections = [{}]\nlengths_m = {}\n\
             fixed_end_mass_kg = {}\nsuspension_stiffness_n_per_m = {}\n\
             suspension_damping_n_s_per_m = {}\n{extra}cases = {}\nbase_model_fnv1a64 = {:016x}\n",
            list(&mut self.speeds.iter().map(|s| s.0.m_per_s())),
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

    /// Expands the product over a base model for the closed form or the FE methods without an
    /// `elements` list; `source` names the sweep in errors.
    pub fn expand(&self, base: &Model, source: &str) -> Result<SweepSpec, InputError> {
        self.expand_for(base, source, MethodFamily::ClosedForm)
    }

    fn drive_lists(&self) -> DriveLists<'_> {
        DriveLists {
            terrains: &self.terrains,
            block_sides: &self.block_sides,
            iso_classes: &self.iso_classes,
            seeds: &self.seeds,
            correlated: self.correlated,
            boom_modes: &self.boom_modes,
            contacts: &self.contacts,
            couplings: &self.couplings,
            roll_suspensions: &self.roll_suspensions,
        }
    }

    /// Expands the product over a base model for the methods of `family`, refusing a list
    /// that does not apply to them; `source` names the sweep in errors.
    pub fn expand_for(
        &self,
        base: &Model,
        source: &str,
        family: MethodFamily,
    ) -> Result<SweepSpec, InputError> {
        let lists = self.drive_lists();
        if family != MethodFamily::Drive {
            if let Some(field) = lists.first_given() {
                return Err(InputError::invalid(
                    source,
                    field,
                    "(given)",
                    "applies to --method drive only",
                ));
            }
        }
        if family == MethodFamily::ClosedForm && !self.elements.is_empty() {
            return Err(InputError::invalid(
                source,
                "elements",
                "(given)",
                "applies to --method fe, fe-modal or drive only (the closed form has no mesh)",
            ));
        }
        if family == MethodFamily::Drive {
            if let Some(f) = self.pulse_force_n {
                return Err(InputError::invalid(
                    source,
                    "pulse_force_n",
                    f,
                    "the drive crosses the model's block or a road profile: it has no pulse",
                ));
            }
        }
        for (i, &n) in self.elements.iter().enumerate() {
            crate::fe::check_elements(source, &format!("elements[{i}]"), n)?;
        }
        let drive = if family == MethodFamily::Drive {
            let own = [crate::multibody::LayoutOptions::default().elements];
            let elements: &[usize] = if self.elements.is_empty() {
                &own
            } else {
                &self.elements
            };
            lists.axes(source, elements)?
        } else {
            DriveAxes::default()
        };
        let elements: Vec<Option<usize>> = if self.elements.is_empty() {
            vec![None]
        } else {
            self.elements.iter().map(|&n| Some(n)).collect()
        };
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
                    _ if family == MethodFamily::Drive => 0.0,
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
        let mut radices = vec![
            speeds.len(),
            sections.len(),
            lengths.len(),
            masses.len(),
            stiffs.len(),
            damps.len(),
        ];
        if elements.len() > 1 {
            radices.push(elements.len());
        }
        if family == MethodFamily::Drive {
            radices.extend(drive.radices());
        }
        let count = radices
            .iter()
            .try_fold(1u64, |n, &len| n.checked_mul(len as u64))
            .filter(|&n| n <= MAX_CASES)
            .ok_or_else(|| {
                InputError::invalid(
                    source,
                    "lists",
                    radices
                        .iter()
                        .map(|r| r.to_string())
                        .collect::<Vec<_>>()
                        .join(" x "),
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
            elements,
            drive,
            family,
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
