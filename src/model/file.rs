//! The model file as written on disk (TOML), before validation.
//!
//! Keys carry their unit in their name (`_kg`, `_n_per_m`, `_kmh`, ...). Unknown keys are
//! rejected so that a misspelt key never silently falls back to a default. The validated,
//! SI-only form is [`crate::model::Model`].

use serde::{Deserialize, Serialize};

use super::param::Param;

/// Top level of a model file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// Short name shown in summaries.
    pub name: String,
    /// Free text: where the numbers come from.
    #[serde(default)]
    pub description: String,
    /// The sprayer body and its front axle (paper Table 1).
    pub sprayer: SprayerFile,
    /// The boom suspension (paper Table 1; the fixed-end mass is not reported).
    pub suspension: SuspensionFile,
    /// The one-side boom (paper Table 2).
    pub boom: BoomFile,
    /// The obstacle crossed by both front wheels (paper sec. 2.3).
    pub obstacle: ObstacleFile,
    /// The force pulse table (paper sec. 2.3 / 3.2).
    pub excitation: ExcitationFile,
    /// Wheel geometry for the rigid-body chassis (not reported by the paper).
    pub chassis: ChassisFile,
    /// Default time grid and number of modes.
    #[serde(default)]
    pub simulation: SimulationFile,
    /// The flexible multibody model of `boomdyn drive` (beyond the paper; every key optional,
    /// defaults in [`crate::model::Multibody`]).
    #[serde(default)]
    pub multibody: MultibodyFile,
}

/// `[sprayer]`: body and front axle.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SprayerFile {
    /// Whole sprayer mass M1, kg.
    pub mass_kg: Param,
    /// Load-bearing mass of the front axle m1, kg.
    pub front_axle_mass_kg: Param,
    /// Tyre vertical stiffness k1 of the front axle (both wheels), N/m.
    pub tyre_stiffness_n_per_m: Param,
    /// Tyre vertical damping c1 of the front axle (both wheels), N s/m.
    pub tyre_damping_n_s_per_m: Param,
}

/// `[suspension]`: the boom suspension between axle and boom root.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionFile {
    /// Suspension stiffness k2, N/m.
    pub stiffness_n_per_m: Param,
    /// Suspension damping c2, N s/m.
    pub damping_n_s_per_m: Param,
    /// Mass m2 carried at the boom's fixed end, kg.
    pub fixed_end_mass_kg: Param,
}

/// `[boom]`: the one-side boom, a uniform Euler-Bernoulli cantilever.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoomFile {
    /// Label of the cross-section ("A", "B", ...).
    #[serde(default)]
    pub section: String,
    /// One-side length L, m.
    pub length_m: Param,
    /// Young's modulus E, Pa.
    pub youngs_modulus_pa: Param,
    /// Density rho, kg/m^3.
    pub density_kg_per_m3: Param,
    /// Poisson's ratio (recorded; the Euler-Bernoulli model does not use it).
    pub poisson_ratio: Param,
    /// Cross-section area A, m^2.
    pub area_m2: Param,
    /// Second moment of area I about the bending axis, m^4.
    pub second_moment_of_area_m4: Param,
    /// Modal damping ratio of the boom (paper's z31), dimensionless.
    pub damping_ratio: Param,
}

/// `[obstacle]`: the step obstacle.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    /// Height, m.
    pub height_m: Param,
    /// Length along the driving direction, m.
    pub length_m: Param,
}

/// `[excitation]`: the rectangular force pulse of the paper, per speed.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExcitationFile {
    /// Speeds of the pulse table, km/h, strictly increasing.
    pub speeds_kmh: Vec<f64>,
    /// Pulse amplitude F0 at each speed, N.
    pub pulse_force_n: Vec<f64>,
    /// Speed used when none is given, km/h.
    pub default_speed_kmh: f64,
}

/// `[chassis]`: geometry of the rigid-body sprayer.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChassisFile {
    /// Wheel radius, m.
    pub wheel_radius_m: Param,
    /// Distance between front and rear axle, m.
    pub wheelbase_m: Param,
    /// Distance between left and right wheels, m.
    pub track_m: Param,
    /// Unsprung mass of one front wheel, kg.
    pub front_wheel_mass_kg: Param,
    /// Unsprung mass of one rear wheel, kg.
    pub rear_wheel_mass_kg: Param,
    /// Rear-axle tyre stiffness (both wheels), N/m.
    pub rear_tyre_stiffness_n_per_m: Param,
    /// Rear-axle tyre damping (both wheels), N s/m.
    pub rear_tyre_damping_n_s_per_m: Param,
}

/// `[simulation]`: default time grid.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationFile {
    /// Output time step, s.
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Simulated duration, s.
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    /// Number of cantilever modes kept by the closed form.
    #[serde(default = "default_modes")]
    pub modes: usize,
}

fn default_dt() -> f64 {
    1e-3
}
fn default_duration() -> f64 {
    5.0
}
fn default_modes() -> usize {
    1
}

impl Default for SimulationFile {
    fn default() -> Self {
        Self {
            dt_s: default_dt(),
            duration_s: default_duration(),
            modes: default_modes(),
        }
    }
}

/// `[multibody]`: what the flexible multibody model (`boomdyn drive`) needs beyond the paper.
///
/// Every key is optional; a missing key takes the documented default of
/// [`crate::model::Multibody`], recorded as an assumption. Heights are measured from the hub
/// line (the straight line through the front and rear hub centres at static equilibrium) at
/// the point's own x, so that 0 puts a point at hub height.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultibodyFile {
    /// Pitch dynamic index `I_yy / (M_c a_c b_c)` of the chassis body, dimensionless.
    pub chassis_pitch_dynamic_index: Option<Param>,
    /// Roll inertia of the chassis body about its centre of mass, kg m^2.
    pub chassis_roll_inertia_kg_m2: Option<Param>,
    /// Height of the chassis body's centre of mass above the hub line, m.
    pub chassis_com_height_above_hubs_m: Option<Param>,
    /// x of the boom-frame mount (world, x = 0 at the front axle, forward positive), m.
    pub mount_x_m: Option<Param>,
    /// Height of the mount above the hub line, m.
    pub mount_height_above_hubs_m: Option<Param>,
    /// Boom frame centre of mass ahead of the mount, m.
    pub frame_com_ahead_of_mount_m: Option<Param>,
    /// Boom frame centre of mass above the mount, m.
    pub frame_com_above_mount_m: Option<Param>,
    /// Boom frame roll inertia about its centre of mass, kg m^2.
    pub frame_roll_inertia_kg_m2: Option<Param>,
    /// Boom frame pitch inertia about its centre of mass, kg m^2.
    pub frame_pitch_inertia_kg_m2: Option<Param>,
    /// Boom frame yaw inertia about its centre of mass, kg m^2.
    pub frame_yaw_inertia_kg_m2: Option<Param>,
    /// Lateral distance of each boom's root from the frame's centre line, m.
    pub boom_root_offset_m: Option<Param>,
    /// Roll suspension stiffness between chassis and frame, N m/rad.
    pub roll_stiffness_n_m_per_rad: Option<Param>,
    /// Roll suspension damping between chassis and frame, N m s/rad.
    pub roll_damping_n_m_s_per_rad: Option<Param>,
}
