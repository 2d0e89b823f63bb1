//! The validated model: SI units only, every rule checked once, on load.

use serde::Serialize;

pub use super::assumption::Assumption;

use super::file::ModelFile;
use crate::error::InputError;

/// Conversion from km/h to m/s.
pub const KMH_TO_M_PER_S: f64 = 1.0 / 3.6;

/// Standard gravity, m/s^2.
pub const GRAVITY: f64 = 9.80665;

/// Sprayer body and front axle (paper Table 1).
#[derive(Debug, Clone, Serialize)]
pub struct Sprayer {
    /// Whole sprayer mass M1, kg.
    pub total_mass: f64,
    /// Front-axle load-bearing mass m1, kg.
    pub front_axle_mass: f64,
    /// Front tyre stiffness k1 (both wheels), N/m.
    pub tyre_stiffness: f64,
    /// Front tyre damping c1 (both wheels), N s/m.
    pub tyre_damping: f64,
}

/// Boom suspension (paper Table 1).
#[derive(Debug, Clone, Serialize)]
pub struct Suspension {
    /// Mass m2 at the boom's fixed end, kg.
    pub fixed_end_mass: f64,
    /// Stiffness k2, N/m.
    pub stiffness: f64,
    /// Damping c2, N s/m.
    pub damping: f64,
}

/// Material and cross-section of a uniform beam (kept apart from any element).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct BeamSection {
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Density rho, kg/m^3.
    pub density: f64,
    /// Area A, m^2.
    pub area: f64,
    /// Second moment of area I, m^4.
    pub second_moment_of_area: f64,
}

impl BeamSection {
    /// Bending stiffness E I, N m^2.
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.second_moment_of_area
    }
    /// Mass per unit length rho A, kg/m.
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }
    /// Bending wave constant sqrt(E I / (rho A)), m^2/s (the paper's "c", eq. 9).
    pub fn wave_constant(&self) -> f64 {
        (self.bending_stiffness() / self.mass_per_length()).sqrt()
    }
}

/// The one-side boom: a uniform cantilever clamped at the suspension point.
#[derive(Debug, Clone, Serialize)]
pub struct Boom {
    /// Label of the cross-section.
    pub section_name: String,
    /// One-side length L, m.
    pub length: f64,
    /// Material and section.
    pub section: BeamSection,
    /// Poisson's ratio (recorded only).
    pub poisson_ratio: f64,
    /// Modal damping ratio applied to every mode (paper's z31).
    pub damping_ratio: f64,
}

impl Boom {
    /// Static tip sag under self-weight, rho A g L^4 / (8 E I), m (downward).
    pub fn static_tip_sag(&self) -> f64 {
        self.section.mass_per_length() * GRAVITY * self.length.powi(4)
            / (8.0 * self.section.bending_stiffness())
    }
}

/// The step obstacle.
#[derive(Debug, Clone, Serialize)]
pub struct Obstacle {
    /// Height, m.
    pub height: f64,
    /// Length along the driving direction, m.
    pub length: f64,
}

/// One row of the pulse table.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PulseEntry {
    /// Forward speed, m/s.
    pub speed: f64,
    /// Pulse amplitude F0, N.
    pub force: f64,
}

/// Wheel geometry of the rigid-body chassis.
#[derive(Debug, Clone, Serialize)]
pub struct Chassis {
    /// Wheel radius, m.
    pub wheel_radius: f64,
    /// Wheelbase, m.
    pub wheelbase: f64,
    /// Track, m.
    pub track: f64,
    /// Unsprung mass of one front wheel, kg.
    pub front_wheel_mass: f64,
    /// Unsprung mass of one rear wheel, kg.
    pub rear_wheel_mass: f64,
    /// Rear-axle tyre stiffness (both wheels), N/m.
    pub rear_tyre_stiffness: f64,
    /// Rear-axle tyre damping (both wheels), N s/m.
    pub rear_tyre_damping: f64,
}

/// Default time grid.
#[derive(Debug, Clone, Serialize)]
pub struct SimulationDefaults {
    /// Output step, s.
    pub dt: f64,
    /// Duration, s.
    pub duration: f64,
    /// Number of cantilever modes.
    pub modes: usize,
}

/// A validated sprayer model (SI units).
#[derive(Debug, Clone, Serialize)]
pub struct Model {
    /// Name from the file.
    pub name: String,
    /// Where it came from (path or `<embedded default>`).
    pub source: String,
    /// Body and front axle.
    pub sprayer: Sprayer,
    /// Boom suspension.
    pub suspension: Suspension,
    /// One-side boom.
    pub boom: Boom,
    /// Obstacle.
    pub obstacle: Obstacle,
    /// Pulse table, speeds strictly increasing.
    pub pulse_table: Vec<PulseEntry>,
    /// Default speed, m/s.
    pub default_speed: super::ForwardSpeed,
    /// Chassis geometry.
    pub chassis: Chassis,
    /// Time grid defaults.
    pub simulation: SimulationDefaults,
    /// The flexible multibody model's extra geometry and inertia (`[multibody]`).
    pub multibody: super::multibody::Multibody,
    /// Every value flagged as an assumption.
    pub assumptions: Vec<Assumption>,
}

/// Collects values from the file, checking each rule and recording assumptions.
struct Checker<'a> {
    source: &'a str,
    assumptions: Vec<Assumption>,
}

impl Checker<'_> {
    fn err(&self, field: &str, value: f64, rule: &str) -> InputError {
        InputError::invalid(self.source, field, value, rule)
    }

    fn finite(&self, field: &str, value: f64) -> Result<f64, InputError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.err(field, value, "must be a finite number"))
        }
    }

    fn param(&mut self, field: &str, p: &super::Param) -> Result<f64, InputError> {
        let v = self.finite(field, p.value())?;
        if let Some(reason) = p.assumption() {
            if reason.trim().is_empty() {
                return Err(InputError::invalid(
                    self.source,
                    field,
                    "assumed = \"\"",
                    "an assumption must state its reason",
                ));
            }
            self.assumptions.push(Assumption {
                field: field.to_string(),
                value: v,
                reason: reason.to_string(),
            });
        }
        Ok(v)
    }

    fn positive(&mut self, field: &str, p: &super::Param) -> Result<f64, InputError> {
        let v = self.param(field, p)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, v, "must be > 0"))
        }
    }

    fn non_negative(&mut self, field: &str, p: &super::Param) -> Result<f64, InputError> {
        let v = self.param(field, p)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, v, "must be >= 0 (damping cannot be negative)"))
        }
    }
}

impl Model {
    /// Validates a parsed model file. `source` names it in error messages.
    pub fn from_file(file: &ModelFile, source: &str) -> Result<Self, InputError> {
        let mut c = Checker {
            source,
            assumptions: Vec::new(),
        };
        let s = &file.sprayer;
        let sprayer = Sprayer {
            total_mass: c.positive("sprayer.mass_kg", &s.mass_kg)?,
            front_axle_mass: c.positive("sprayer.front_axle_mass_kg", &s.front_axle_mass_kg)?,
            tyre_stiffness: c
                .positive("sprayer.tyre_stiffness_n_per_m", &s.tyre_stiffness_n_per_m)?,
            tyre_damping: c
                .non_negative("sprayer.tyre_damping_n_s_per_m", &s.tyre_damping_n_s_per_m)?,
        };
        if sprayer.front_axle_mass >= sprayer.total_mass {
            return Err(c.err(
                "sprayer.front_axle_mass_kg",
                sprayer.front_axle_mass,
                &format!(
                    "must be less than sprayer.mass_kg = {} (the rear axle carries the rest)",
                    sprayer.total_mass
                ),
            ));
        }
        let u = &file.suspension;
        let suspension = Suspension {
            stiffness: c.positive("suspension.stiffness_n_per_m", &u.stiffness_n_per_m)?,
            damping: c.non_negative("suspension.damping_n_s_per_m", &u.damping_n_s_per_m)?,
            fixed_end_mass: c.positive("suspension.fixed_end_mass_kg", &u.fixed_end_mass_kg)?,
        };
        let b = &file.boom;
        let boom = Boom {
            section_name: b.section.clone(),
            length: c.positive("boom.length_m", &b.length_m)?,
            section: BeamSection {
                youngs_modulus: c.positive("boom.youngs_modulus_pa", &b.youngs_modulus_pa)?,
                density: c.positive("boom.density_kg_per_m3", &b.density_kg_per_m3)?,
                area: c.positive("boom.area_m2", &b.area_m2)?,
                second_moment_of_area: c
                    .positive("boom.second_moment_of_area_m4", &b.second_moment_of_area_m4)?,
            },
            poisson_ratio: c.param("boom.poisson_ratio", &b.poisson_ratio)?,
            damping_ratio: c.non_negative("boom.damping_ratio", &b.damping_ratio)?,
        };
        if !(-1.0..0.5).contains(&boom.poisson_ratio) {
            return Err(c.err(
                "boom.poisson_ratio",
                boom.poisson_ratio,
                "must lie in [-1, 0.5)",
            ));
        }
        let o = &file.obstacle;
        let obstacle = Obstacle {
            height: c.positive("obstacle.height_m", &o.height_m)?,
            length: c.positive("obstacle.length_m", &o.length_m)?,
        };
        let e = &file.excitation;
        if e.speeds_kmh.is_empty() || e.speeds_kmh.len() != e.pulse_force_n.len() {
            return Err(InputError::invalid(
                source,
                "excitation.pulse_force_n",
                format!("{:?}", e.pulse_force_n),
                format!(
                    "needs one force per speed of excitation.speeds_kmh ({} speeds)",
                    e.speeds_kmh.len()
                ),
            ));
        }
        let mut pulse_table = Vec::with_capacity(e.speeds_kmh.len());
        for (i, (&v, &f)) in e.speeds_kmh.iter().zip(&e.pulse_force_n).enumerate() {
            let vf = format!("excitation.speeds_kmh[{i}]");
            let ff = format!("excitation.pulse_force_n[{i}]");
            c.finite(&vf, v)?;
            c.finite(&ff, f)?;
            if v <= 0.0 {
                return Err(c.err(&vf, v, "must be > 0"));
            }
            if let Some(prev) = pulse_table
                .last()
                .map(|p: &PulseEntry| p.speed / KMH_TO_M_PER_S)
            {
                if v <= prev {
                    return Err(c.err(&vf, v, "speeds must be strictly increasing"));
                }
            }
            pulse_table.push(PulseEntry {
                speed: v * KMH_TO_M_PER_S,
                force: f,
            });
        }
        let dv = c.finite("excitation.default_speed_kmh", e.default_speed_kmh)?;
        let default_speed =
            super::ForwardSpeed::from_km_h(source, "excitation.default_speed_kmh", dv)?;
        let h = &file.chassis;
        let chassis = Chassis {
            wheel_radius: c.positive("chassis.wheel_radius_m", &h.wheel_radius_m)?,
            wheelbase: c.positive("chassis.wheelbase_m", &h.wheelbase_m)?,
            track: c.positive("chassis.track_m", &h.track_m)?,
            front_wheel_mass: c.positive("chassis.front_wheel_mass_kg", &h.front_wheel_mass_kg)?,
            rear_wheel_mass: c.positive("chassis.rear_wheel_mass_kg", &h.rear_wheel_mass_kg)?,
            rear_tyre_stiffness: c.positive(
                "chassis.rear_tyre_stiffness_n_per_m",
                &h.rear_tyre_stiffness_n_per_m,
            )?,
            rear_tyre_damping: c.non_negative(
                "chassis.rear_tyre_damping_n_s_per_m",
                &h.rear_tyre_damping_n_s_per_m,
            )?,
        };
        let m = &file.simulation;
        let simulation = SimulationDefaults {
            dt: check_dt(source, "simulation.dt_s", m.dt_s)?,
            duration: check_duration(source, "simulation.duration_s", m.duration_s)?,
            modes: check_modes(source, "simulation.modes", m.modes)?,
        };
        let multibody = super::multibody::Multibody::from_file(&file.multibody, source)?;
        Ok(Model {
            name: file.name.clone(),
            source: source.to_string(),
            sprayer,
            suspension,
            boom,
            obstacle,
            pulse_table,
            default_speed,
            chassis,
            simulation,
            multibody,
            assumptions: c.assumptions,
        })
    }

    /// Pulse amplitude F0 at a forward speed (m/s), linear between the table's speeds.
    ///
    /// Outside the table's range there is no basis for a value: that is an error (give the
    /// force explicitly instead).
    pub fn pulse_force_at(&self, speed: super::ForwardSpeed) -> Result<f64, InputError> {
        let speed = speed.m_per_s();
        let t = &self.pulse_table;
        let (lo, hi) = (t[0].speed, t[t.len() - 1].speed);
        let tol = 1e-9 * hi;
        if speed < lo - tol || speed > hi + tol {
            return Err(InputError::invalid(
                &self.source,
                "speed",
                format!("{:.4} km/h", speed / KMH_TO_M_PER_S),
                format!(
                    "the pulse table covers {:.4}..{:.4} km/h; give the pulse force explicitly \
                     (parameter `pulse_force`) for other speeds",
                    lo / KMH_TO_M_PER_S,
                    hi / KMH_TO_M_PER_S
                ),
            ));
        }
        if t.len() == 1 {
            return Ok(t[0].force);
        }
        let k = t
            .windows(2)
            .position(|w| speed <= w[1].speed + tol)
            .unwrap_or(t.len() - 2);
        let (a, b) = (t[k], t[k + 1]);
        let s = ((speed - a.speed) / (b.speed - a.speed)).clamp(0.0, 1.0);
        Ok(a.force + s * (b.force - a.force))
    }

    /// Pulse duration t0 = obstacle length / speed, s.
    pub fn pulse_duration_at(&self, speed: super::ForwardSpeed) -> f64 {
        self.obstacle.length / speed.m_per_s()
    }
}

/// Checks a time step: finite and > 0.
pub fn check_dt(source: &str, field: &str, dt: f64) -> Result<f64, InputError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(dt)
    } else {
        Err(InputError::invalid(
            source,
            field,
            dt,
            "time step must be a finite number > 0 s",
        ))
    }
}

/// Checks that a step `dt` (`field`) does not exceed the run's `duration`: the run would end
/// at dt.
pub fn check_dt_within_duration(
    source: &str,
    field: &str,
    dt: f64,
    duration: f64,
) -> Result<(), InputError> {
    if dt > duration {
        return Err(InputError::invalid(
            source,
            field,
            dt,
            format!(
                "the step must not exceed the duration ({duration} s): the run would end at dt"
            ),
        ));
    }
    Ok(())
}

/// Checks a duration: finite and > 0.
pub fn check_duration(source: &str, field: &str, d: f64) -> Result<f64, InputError> {
    if d.is_finite() && d > 0.0 {
        Ok(d)
    } else {
        Err(InputError::invalid(
            source,
            field,
            d,
            "duration must be a finite number > 0 s",
        ))
    }
}

/// Largest number of cantilever modes accepted.
pub const MAX_MODES: usize = 200;

/// Checks a number of modes: 1..=[`MAX_MODES`].
pub fn check_modes(source: &str, field: &str, n: usize) -> Result<usize, InputError> {
    if (1..=MAX_MODES).contains(&n) {
        Ok(n)
    } else {
        Err(InputError::invalid(
            source,
            field,
            n,
            format!("number of modes must be between 1 and {MAX_MODES}"),
        ))
    }
}
