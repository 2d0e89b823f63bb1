//! What a `--method drive` sweep varies beyond the model's parameters: the road (the block
//! under one or both tracks, or an ISO 8608 profile of a class and seed), the booms' modes,
//! the tyre contact, the boom coupling and the frame's roll suspension (issue 13's options of
//! `boomdyn drive`, each a list).
//!
//! The roads are one axis of the product: first the block under each listed side, then each
//! ISO 8608 class with each seed (the seed varying fastest). With no `terrains` list, the
//! block is in when `block_sides` is given or no ISO list is, and ISO 8608 is in when
//! `iso_classes` or `seeds` is given.

use serde::Deserialize;

use crate::error::InputError;
use crate::multibody::road::{BlockSide, ContactModel};
use crate::multibody::world::BoomCoupling;
use crate::terrain::Iso8608Class;

/// The ISO 8608 class of a profile when `iso_classes` is not given (the drive's default).
pub const DEFAULT_ISO_CLASS: Iso8608Class = Iso8608Class::D;

/// The seed of a profile when `seeds` is not given (the drive's default).
pub const DEFAULT_SEED: u64 = 1;

/// One entry of `boom_modes`: a mode count, or `"full"` for the full FE booms.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(untagged)]
pub enum BoomModesEntry {
    /// The lowest N clamped modes per boom.
    Count(usize),
    /// A word: only `full` (full FE) is valid.
    Word(String),
}

impl BoomModesEntry {
    /// Reads a command-line word: an integer, or anything else as a word (checked later).
    pub fn parse(text: &str) -> Self {
        match text.parse::<usize>() {
            Ok(n) => BoomModesEntry::Count(n),
            Err(_) => BoomModesEntry::Word(text.to_string()),
        }
    }
}

/// The road of one drive case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadCase {
    /// The model's block (`[obstacle]`) under one or both tracks.
    Block(BlockSide),
    /// An ISO 8608 profile.
    Iso8608 {
        /// Class A..H.
        class: Iso8608Class,
        /// Seed of the generator.
        seed: u64,
        /// Right track equal to the left.
        correlated: bool,
    },
}

/// The drive options of one case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveCase {
    /// The road.
    pub road: RoadCase,
    /// Modes per boom; `None`: full FE.
    pub boom_modes: Option<usize>,
    /// Tyre contact.
    pub contact: ContactModel,
    /// Boom coupling.
    pub coupling: BoomCoupling,
    /// Frame roll held to the chassis.
    pub roll_locked: bool,
}

impl Default for DriveCase {
    /// `boomdyn drive`'s defaults: block under both tracks, full FE, envelope, two-way, roll
    /// on its spring.
    fn default() -> Self {
        Self {
            road: RoadCase::Block(BlockSide::Both),
            boom_modes: None,
            contact: ContactModel::Envelope,
            coupling: BoomCoupling::TwoWay,
            roll_locked: false,
        }
    }
}

/// The drive lists of a sweep, validated (each non-empty).
#[derive(Debug, Clone, PartialEq)]
pub struct DriveAxes {
    /// Roads: the block sides, then class x seed.
    pub roads: Vec<RoadCase>,
    /// Modes per boom (`None`: full FE).
    pub boom_modes: Vec<Option<usize>>,
    /// Tyre contacts.
    pub contacts: Vec<ContactModel>,
    /// Boom couplings.
    pub couplings: Vec<BoomCoupling>,
    /// Frame roll locked (`true`) or on its spring.
    pub roll_locked: Vec<bool>,
}

impl Default for DriveAxes {
    /// One case: [`DriveCase::default`].
    fn default() -> Self {
        let d = DriveCase::default();
        Self {
            roads: vec![d.road],
            boom_modes: vec![d.boom_modes],
            contacts: vec![d.contact],
            couplings: vec![d.coupling],
            roll_locked: vec![d.roll_locked],
        }
    }
}

/// The drive lists as written (sweep file or command line).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DriveLists<'a> {
    /// `terrains`: `block`, `iso8608`.
    pub terrains: &'a [String],
    /// `block_sides`: `left`, `right`, `both`.
    pub block_sides: &'a [String],
    /// `iso_classes`: `A`..`H`.
    pub iso_classes: &'a [String],
    /// `seeds`.
    pub seeds: &'a [u64],
    /// `correlated`: right track equal to the left (ISO 8608).
    pub correlated: bool,
    /// `boom_modes`: counts or `full`.
    pub boom_modes: &'a [BoomModesEntry],
    /// `contacts`: `point`, `envelope`.
    pub contacts: &'a [String],
    /// `couplings`: `two-way`, `one-way`.
    pub couplings: &'a [String],
    /// `roll_suspensions`: `spring`, `locked`.
    pub roll_suspensions: &'a [String],
}

fn words<T: Copy>(
    source: &str,
    field: &str,
    given: &[String],
    known: &[(&str, T)],
    default: T,
) -> Result<Vec<T>, InputError> {
    if given.is_empty() {
        return Ok(vec![default]);
    }
    let names: Vec<&str> = known.iter().map(|k| k.0).collect();
    given
        .iter()
        .enumerate()
        .map(|(i, w)| {
            known.iter().find(|k| k.0 == w).map(|k| k.1).ok_or_else(|| {
                InputError::invalid(
                    source,
                    format!("{field}[{i}]"),
                    w,
                    format!("must be one of {}", names.join(", ")),
                )
            })
        })
        .collect()
}

impl DriveLists<'_> {
    /// The first drive list that is given (to refuse it for a method it does not apply to).
    pub fn first_given(&self) -> Option<&'static str> {
        [
            ("terrains", !self.terrains.is_empty()),
            ("block_sides", !self.block_sides.is_empty()),
            ("iso_classes", !self.iso_classes.is_empty()),
            ("seeds", !self.seeds.is_empty()),
            ("correlated", self.correlated),
            ("boom_modes", !self.boom_modes.is_empty()),
            ("contacts", !self.contacts.is_empty()),
            ("couplings", !self.couplings.is_empty()),
            ("roll_suspensions", !self.roll_suspensions.is_empty()),
        ]
        .into_iter()
        .find_map(|(name, given)| given.then_some(name))
    }

    /// Validates the lists; `elements` bounds the mode counts (each at most 2 x elements,
    /// the booms' FE degrees of freedom).
    pub fn axes(&self, source: &str, elements: &[usize]) -> Result<DriveAxes, InputError> {
        let iso_given = !self.iso_classes.is_empty() || !self.seeds.is_empty();
        let (block, iso) = if self.terrains.is_empty() {
            (!self.block_sides.is_empty() || !iso_given, iso_given)
        } else {
            let t = words(
                source,
                "terrains",
                self.terrains,
                &[("block", 0u8), ("iso8608", 1u8)],
                0,
            )?;
            (t.contains(&0), t.contains(&1))
        };
        if !block && !self.block_sides.is_empty() {
            return Err(InputError::invalid(
                source,
                "block_sides",
                self.block_sides.join(","),
                "apply to the block: add block to terrains",
            ));
        }
        if !iso && iso_given {
            return Err(InputError::invalid(
                source,
                if self.iso_classes.is_empty() {
                    "seeds"
                } else {
                    "iso_classes"
                },
                "(given)",
                "apply to ISO 8608 profiles: add iso8608 to terrains",
            ));
        }
        if !iso && self.correlated {
            return Err(InputError::invalid(
                source,
                "correlated",
                true,
                "applies to ISO 8608 profiles: add iso8608 to terrains",
            ));
        }
        let mut roads = Vec::new();
        if block {
            let sides = words(
                source,
                "block_sides",
                self.block_sides,
                &[
                    ("left", BlockSide::Left),
                    ("right", BlockSide::Right),
                    ("both", BlockSide::Both),
                ],
                BlockSide::Both,
            )?;
            roads.extend(sides.into_iter().map(RoadCase::Block));
        }
        if iso {
            let classes = if self.iso_classes.is_empty() {
                vec![DEFAULT_ISO_CLASS]
            } else {
                self.iso_classes
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        c.parse::<Iso8608Class>().map_err(|_| {
                            InputError::invalid(
                                source,
                                format!("iso_classes[{i}]"),
                                c,
                                "must be one of A, B, C, D, E, F, G, H",
                            )
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?
            };
            let seeds = if self.seeds.is_empty() {
                vec![DEFAULT_SEED]
            } else {
                self.seeds.to_vec()
            };
            for &class in &classes {
                for &seed in &seeds {
                    roads.push(RoadCase::Iso8608 {
                        class,
                        seed,
                        correlated: self.correlated,
                    });
                }
            }
        }
        let max_modes = 2 * elements.iter().copied().min().unwrap_or(1);
        let boom_modes = if self.boom_modes.is_empty() {
            vec![None]
        } else {
            self.boom_modes
                .iter()
                .enumerate()
                .map(|(i, m)| match m {
                    BoomModesEntry::Count(n) if (1..=max_modes).contains(n) => Ok(Some(*n)),
                    BoomModesEntry::Word(w) if w == "full" => Ok(None),
                    BoomModesEntry::Count(n) => Err(InputError::invalid(
                        source,
                        format!("boom_modes[{i}]"),
                        n,
                        format!(
                            "must be between 1 and the booms' {max_modes} FE degrees of freedom \
                             (2 x the fewest elements), or full"
                        ),
                    )),
                    BoomModesEntry::Word(w) => Err(InputError::invalid(
                        source,
                        format!("boom_modes[{i}]"),
                        w,
                        "must be a mode count >= 1 or full (the full FE booms)",
                    )),
                })
                .collect::<Result<Vec<_>, _>>()?
        };
        let d = DriveCase::default();
        Ok(DriveAxes {
            roads,
            boom_modes,
            contacts: words(
                source,
                "contacts",
                self.contacts,
                &[
                    ("point", ContactModel::Point),
                    ("envelope", ContactModel::Envelope),
                ],
                d.contact,
            )?,
            couplings: words(
                source,
                "couplings",
                self.couplings,
                &[
                    ("two-way", BoomCoupling::TwoWay),
                    ("one-way", BoomCoupling::OneWay),
                ],
                d.coupling,
            )?,
            roll_locked: words(
                source,
                "roll_suspensions",
                self.roll_suspensions,
                &[("spring", false), ("locked", true)],
                d.roll_locked,
            )?,
        })
    }
}

/// The road's cells in a row: terrain, block side, ISO class, seed (empty where they do not
/// apply).
pub fn road_cells(road: &RoadCase) -> [String; 4] {
    match road {
        RoadCase::Block(side) => [
            "block".into(),
            side.to_string(),
            String::new(),
            String::new(),
        ],
        RoadCase::Iso8608 {
            class,
            seed,
            correlated,
        } => [
            if *correlated {
                "iso8608-correlated".into()
            } else {
                "iso8608".into()
            },
            String::new(),
            format!("{class:?}"),
            seed.to_string(),
        ],
    }
}

/// The contact's name as `boomdyn drive --contact` spells it.
pub fn contact_name(c: ContactModel) -> &'static str {
    match c {
        ContactModel::Point => "point",
        ContactModel::Envelope => "envelope",
    }
}

/// The coupling's name as `boomdyn drive --coupling` spells it.
pub fn coupling_name(c: BoomCoupling) -> &'static str {
    match c {
        BoomCoupling::TwoWay => "two-way",
        BoomCoupling::OneWay => "one-way",
    }
}

/// The roll suspension's name as `boomdyn drive --roll-suspension` spells it.
pub fn roll_name(locked: bool) -> &'static str {
    if locked {
        "locked"
    } else {
        "spring"
    }
}

impl DriveAxes {
    /// The lengths of the lists, in decoding order (roads fastest).
    pub fn radices(&self) -> [usize; 5] {
        [
            self.roads.len(),
            self.boom_modes.len(),
            self.contacts.len(),
            self.couplings.len(),
            self.roll_locked.len(),
        ]
    }

    /// The lists as `key = value` lines (part of the sweep's identity).
    pub fn describe(&self) -> String {
        let roads: Vec<String> = self
            .roads
            .iter()
            .map(|r| {
                let [t, side, class, seed] = road_cells(r);
                format!("{t} {side}{class} {seed}").trim_end().to_string()
            })
            .collect();
        let modes: Vec<String> = self
            .boom_modes
            .iter()
            .map(|m| m.map_or("full".to_string(), |n| n.to_string()))
            .collect();
        let names = |v: &mut dyn Iterator<Item = &'static str>| v.collect::<Vec<_>>().join(", ");
        format!(
            "roads = [{}]\nboom_modes = [{}]\ncontacts = [{}]\ncouplings = [{}]\n\
             roll_suspensions = [{}]\n",
            roads.join(", "),
            modes.join(", "),
            names(&mut self.contacts.iter().map(|&c| contact_name(c))),
            names(&mut self.couplings.iter().map(|&c| coupling_name(c))),
            names(&mut self.roll_locked.iter().map(|&r| roll_name(r))),
        )
    }
}
