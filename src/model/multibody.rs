//! The validated `[multibody]` section: geometry and inertia of the flexible multibody model
//! (`boomdyn drive`, PHYSICS.md "The flexible multibody model") that the seed paper does not
//! report.
//!
//! Every value has a default, flagged as an assumption (the paper is silent on all of them):
//!
//! | key | default | why |
//! |---|---|---|
//! | `chassis_pitch_dynamic_index` | 1 | keeps the front axle's vertical motion independent of the rear, as the paper's eq. (1) assumes |
//! | `chassis_roll_inertia_kg_m2` | 370 | a 1107 kg box 1.6 m wide and 1.2 m high, `M (w^2 + h^2) / 12` |
//! | `chassis_com_height_above_hubs_m` | 0.35 | centre of mass about 0.8 m above the ground, typical of a 500 L self-propelled sprayer |
//! | `mount_x_m` | 0 | above the front axle: the paper's chain axle -> suspension -> boom |
//! | `mount_height_above_hubs_m` | 0.55 | boom axis about 1.0 m above the ground |
//! | `frame_com_ahead_of_mount_m`, `frame_com_above_mount_m` | 0, 0 | centre of mass at the mount |
//! | `frame_*_inertia_kg_m2` | 52.08, 1.0, 52.08 | a uniform 2.5 m centre section of mass m2 = 100 kg, `m l^2 / 12` (pitch kept positive: rapier reads a zero principal inertia as infinite) |
//! | `boom_root_offset_m` | 1.25 | the 12.5 m spray width is two 5 m booms and a 2.5 m centre section |
//! | `roll_stiffness_n_m_per_rad` | 5000 | a roll natural frequency near 0.4 Hz for the frame with its booms (about 750 kg m^2), below the booms' first mode (0.84 Hz) |
//! | `roll_damping_n_m_s_per_rad` | 800 | about 20 % of critical for that roll mode |

use serde::Serialize;

use super::file::MultibodyFile;
use super::param::Param;
use super::validated::Assumption;
use crate::error::InputError;

/// The validated `[multibody]` section, SI.
#[derive(Debug, Clone, Serialize)]
pub struct Multibody {
    /// Pitch dynamic index `I_yy / (M_c a_c b_c)` of the chassis body.
    pub chassis_pitch_dynamic_index: f64,
    /// Chassis roll inertia about its centre of mass, kg m^2.
    pub chassis_roll_inertia: f64,
    /// Chassis centre-of-mass height above the hub line, m.
    pub chassis_com_height_above_hubs: f64,
    /// x of the frame mount, m (x = 0 at the front axle).
    pub mount_x: f64,
    /// Mount height above the hub line, m.
    pub mount_height_above_hubs: f64,
    /// Frame centre of mass ahead of the mount, m.
    pub frame_com_ahead_of_mount: f64,
    /// Frame centre of mass above the mount, m.
    pub frame_com_above_mount: f64,
    /// Frame inertia about its centre of mass, `[roll, pitch, yaw]`, kg m^2.
    pub frame_inertia: [f64; 3],
    /// Lateral offset of each boom root from the centre line, m.
    pub boom_root_offset: f64,
    /// Roll suspension stiffness, N m/rad.
    pub roll_stiffness: f64,
    /// Roll suspension damping, N m s/rad.
    pub roll_damping: f64,
    /// Every value of this section that is assumed or defaulted (kept apart from the
    /// model's own list, which the paper-model reports print).
    pub assumptions: Vec<Assumption>,
}

/// How a value must relate to zero.
#[derive(Clone, Copy)]
enum Sign {
    Positive,
    NonNegative,
    Any,
}

impl Multibody {
    /// Validates the section of `source`, recording every assumed or defaulted value.
    pub fn from_file(file: &MultibodyFile, source: &str) -> Result<Self, InputError> {
        let mut list = Vec::new();
        let assumptions = &mut list;
        let mut get = |key: &str, p: &Option<Param>, default: f64, sign: Sign, why: &str| {
            let field = format!("multibody.{key}");
            let (v, reason) = match p {
                Some(p) => (p.value(), p.assumption().map(str::to_string)),
                None => (
                    default,
                    Some(format!("default (not reported by the paper): {why}")),
                ),
            };
            if !v.is_finite() {
                return Err(InputError::invalid(
                    source,
                    &field,
                    v,
                    "must be a finite number",
                ));
            }
            let ok = match sign {
                Sign::Positive => v > 0.0,
                Sign::NonNegative => v >= 0.0,
                Sign::Any => true,
            };
            if !ok {
                let rule = match sign {
                    Sign::Positive => "must be > 0",
                    _ => "must be >= 0",
                };
                return Err(InputError::invalid(source, &field, v, rule));
            }
            if let Some(reason) = reason {
                if reason.trim().is_empty() {
                    return Err(InputError::invalid(
                        source,
                        &field,
                        "assumed = \"\"",
                        "an assumption must state its reason",
                    ));
                }
                assumptions.push(Assumption {
                    field,
                    value: v,
                    reason,
                });
            }
            Ok(v)
        };
        let f = file;
        use Sign::*;
        let mut out = Self {
            chassis_pitch_dynamic_index: get(
                "chassis_pitch_dynamic_index",
                &f.chassis_pitch_dynamic_index,
                1.0,
                Positive,
                "an index of 1 keeps the front axle's motion independent of the rear (eq. 1)",
            )?,
            chassis_roll_inertia: get(
                "chassis_roll_inertia_kg_m2",
                &f.chassis_roll_inertia_kg_m2,
                370.0,
                Positive,
                "a 1107 kg box 1.6 m wide and 1.2 m high",
            )?,
            chassis_com_height_above_hubs: get(
                "chassis_com_height_above_hubs_m",
                &f.chassis_com_height_above_hubs_m,
                0.35,
                Any,
                "centre of mass about 0.8 m above the ground",
            )?,
            mount_x: get(
                "mount_x_m",
                &f.mount_x_m,
                0.0,
                Any,
                "mount above the front axle, the paper's chain axle -> suspension -> boom",
            )?,
            mount_height_above_hubs: get(
                "mount_height_above_hubs_m",
                &f.mount_height_above_hubs_m,
                0.55,
                Any,
                "boom axis about 1.0 m above the ground",
            )?,
            frame_com_ahead_of_mount: get(
                "frame_com_ahead_of_mount_m",
                &f.frame_com_ahead_of_mount_m,
                0.0,
                Any,
                "frame centre of mass at the mount",
            )?,
            frame_com_above_mount: get(
                "frame_com_above_mount_m",
                &f.frame_com_above_mount_m,
                0.0,
                Any,
                "frame centre of mass at the mount",
            )?,
            frame_inertia: [
                get(
                    "frame_roll_inertia_kg_m2",
                    &f.frame_roll_inertia_kg_m2,
                    52.08,
                    Positive,
                    "uniform 2.5 m centre section of 100 kg, m l^2 / 12",
                )?,
                get(
                    "frame_pitch_inertia_kg_m2",
                    &f.frame_pitch_inertia_kg_m2,
                    1.0,
                    Positive,
                    "small but positive (rapier reads a zero principal inertia as infinite)",
                )?,
                get(
                    "frame_yaw_inertia_kg_m2",
                    &f.frame_yaw_inertia_kg_m2,
                    52.08,
                    Positive,
                    "uniform 2.5 m centre section of 100 kg, m l^2 / 12",
                )?,
            ],
            boom_root_offset: get(
                "boom_root_offset_m",
                &f.boom_root_offset_m,
                1.25,
                NonNegative,
                "12.5 m spray width = two 5 m booms and a 2.5 m centre section",
            )?,
            roll_stiffness: get(
                "roll_stiffness_n_m_per_rad",
                &f.roll_stiffness_n_m_per_rad,
                5000.0,
                Positive,
                "roll natural frequency near 0.4 Hz, below the booms' first mode",
            )?,
            roll_damping: get(
                "roll_damping_n_m_s_per_rad",
                &f.roll_damping_n_m_s_per_rad,
                800.0,
                NonNegative,
                "about 20 % of critical for the frame's roll mode",
            )?,
            assumptions: Vec::new(),
        };
        out.assumptions = list;
        Ok(out)
    }
}
