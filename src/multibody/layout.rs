//! The resolved layout of the flexible multibody sprayer (`boomdyn drive`): every mass, centre
//! of mass, inertia, hub, spring and boom section that is simulated, in world coordinates at
//! static equilibrium (PHYSICS.md, "The flexible multibody model"). It is written as
//! `summary.json`'s `layout`, so another code can rebuild the model.
//!
//! Axes: world x forward, y left, z up; x = 0 at the front axle at t = 0, z = 0 the flat
//! ground. The chassis body's axes are the world axes at static equilibrium.
//!
//! ## Mass bookkeeping
//! The paper's `M1` (Table 1) is the whole sprayer and `m1` the share of it the front axle
//! carries, booms and suspension included (eq. 1). The booms (`2 rho A L`, Table 2) and the
//! boom frame (`m2`) are bodies of their own here, so the chassis body (its four wheels
//! included) is
//!
//! `M_c = M1 - m2 - 2 rho A L`,
//!
//! and its centre of mass `x_c` is placed so that the *whole* sprayer puts `m1 g` on the front
//! axle: with the whole centre of mass at `x_G = -l (1 - m1 / M1)` (l the wheelbase, the rear
//! axle at x = -l), `M_c x_c = M1 x_G - m2 x_f - 2 rho A L x_m` (`x_f` the frame's centre of
//! mass, `x_m` the mount, where the booms' roots are). Counting the booms and `m2` on top of
//! `M1` or `m1` would count them twice.
//!
//! ## Static state
//! Each axle's static load follows from the moment balance of the whole sprayer about the other
//! axle (loads split equally left and right: the layout is symmetric in y). A hub sits at
//! `z = R - F0 / k` (one tyre: the front `k1 / 2`, `c1 / 2` of Table 1; the rear the model's
//! rear-axle values / 2). The chassis centre of mass and the mount are given as heights above
//! the hub line (the line through the front and rear hubs at static equilibrium), so a height
//! of 0 puts them at hub height.
//!
//! ## Inertia
//! Chassis: `I_yy = i_p M_c a_c b_c` (`i_p` the pitch dynamic index, `a_c`, `b_c` the
//! distances from its centre of mass to the front and rear axle: an index of 1 makes the
//! front axle move as the mass `M_c b_c / l` alone, the paper's eq. (1) stage); `I_xx` the
//! model's roll inertia; `I_zz = I_xx + I_yy` (yaw is held, so it only enters the small
//! gyroscopic terms). Frame: the model's values about its own centre of mass.
//!
//! ## Booms
//! Two uniform Euler-Bernoulli cantilevers (Table 2 section, eq. 9) clamped to the frame at
//! `y = +-root_offset`, along `+-y`, at the mount's x and z. Rayleigh damping `alpha M +
//! beta K` on the elastic deflection, fitted to the model's ratio at the first two FE modes of
//! the clamped boom, as `boomdyn run`'s FE boom is.

use serde::Serialize;

use crate::error::{Error, InputError};
use crate::fe::{beam_modes_lowest, BeamMesh, MassKind, Rayleigh};
use crate::model::{Model, GRAVITY};

/// Wheel names in the contract's order.
pub const WHEEL_NAMES: [&str; 4] = ["front_left", "front_right", "rear_left", "rear_right"];

/// Options that change what is simulated (not how it is integrated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayoutOptions {
    /// FE elements per boom (>= 1).
    pub elements: usize,
    /// Lowest clamped modes kept per boom; `None` = full FE.
    pub boom_modes: Option<usize>,
    /// `true` holds the frame's roll relative to the chassis (no roll suspension).
    pub roll_locked: bool,
}

impl Default for LayoutOptions {
    fn default() -> Self {
        Self {
            elements: 40,
            boom_modes: None,
            roll_locked: false,
        }
    }
}

/// A rigid body's mass properties (about its centre of mass, body axes = world axes at static
/// equilibrium).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BodyLayout {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass, world `[x, y, z]` at static equilibrium, m.
    pub com_m: [f64; 3],
    /// Principal inertia about the centre of mass `[Ixx, Iyy, Izz]`, kg m^2.
    pub inertia_kg_m2: [f64; 3],
}

/// One tyre.
#[derive(Debug, Clone, Serialize)]
pub struct WheelLayout {
    /// `front_left`, `front_right`, `rear_left` or `rear_right`.
    pub name: String,
    /// Hub centre, world `[x, y, z]` at static equilibrium, m.
    pub hub_m: [f64; 3],
    /// Undeformed radius R, m.
    pub radius_m: f64,
    /// Vertical stiffness of this tyre, N/m.
    pub stiffness_n_per_m: f64,
    /// Vertical damping of this tyre, N s/m.
    pub damping_n_s_per_m: f64,
    /// Static load, N (from the moment balance of the whole sprayer).
    pub static_load_n: f64,
}

/// The boom frame on its suspension.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrameLayout {
    /// m2, kg.
    pub mass_kg: f64,
    /// Centre of mass, world at static equilibrium, m.
    pub com_m: [f64; 3],
    /// Principal inertia about the centre of mass, kg m^2.
    pub inertia_kg_m2: [f64; 3],
    /// Mount point (where the suspension acts and the booms' roots lie in x and z), m.
    pub mount_m: [f64; 3],
    /// k2 along the chassis z axis, N/m.
    pub stiffness_n_per_m: f64,
    /// c2 along the chassis z axis, N s/m.
    pub damping_n_s_per_m: f64,
    /// Roll stiffness about the chassis x axis, N m/rad; `None` = roll locked.
    pub roll_stiffness_n_m_per_rad: Option<f64>,
    /// Roll damping, N m s/rad (0 when locked).
    pub roll_damping_n_m_s_per_rad: f64,
}

/// Both booms (mirror images).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoomsLayout {
    /// Lateral distance of each root from the centre line, m.
    pub root_offset_m: f64,
    /// Length of one boom, m.
    pub length_m: f64,
    /// FE elements per boom.
    pub elements: usize,
    /// Clamped modes kept per boom; `None` = full FE.
    pub modes: Option<usize>,
    /// E, Pa.
    pub youngs_modulus_pa: f64,
    /// I, m^4.
    pub second_moment_of_area_m4: f64,
    /// rho, kg/m^3.
    pub density_kg_per_m3: f64,
    /// A, m^2.
    pub area_m2: f64,
    /// Rayleigh mass coefficient alpha, 1/s.
    pub rayleigh_alpha: f64,
    /// Rayleigh stiffness coefficient beta, s.
    pub rayleigh_beta: f64,
}

impl BoomsLayout {
    /// Mass of one boom, rho A L, kg.
    pub fn mass_kg(&self) -> f64 {
        self.density_kg_per_m3 * self.area_m2 * self.length_m
    }

    /// The booms' cross-section.
    pub fn section(&self) -> crate::model::BeamSection {
        crate::model::BeamSection {
            youngs_modulus: self.youngs_modulus_pa,
            density: self.density_kg_per_m3,
            area: self.area_m2,
            second_moment_of_area: self.second_moment_of_area_m4,
        }
    }

    /// The FE mesh of one boom (consistent mass).
    pub fn mesh(&self) -> BeamMesh {
        BeamMesh {
            length: self.length_m,
            elements: self.elements,
            section: self.section(),
            mass_kind: MassKind::Consistent,
        }
    }

    /// The consistent-mass load of a unit frame roll acceleration on one boom's clamped DOFs,
    /// `M_fa r_a` with the rigid roll shape `r = d` on the deflections (`d` the lateral distance
    /// from the frame's roll axis, from `root_offset_m` to `root_offset_m + length_m`) and `1`
    /// on the slopes, assembled element by element (the root node's share included), kg m.
    pub fn roll_inertia_load(&self, mesh: &BeamMesh) -> Vec<f64> {
        let h = mesh.element_length();
        let m_e = crate::fe::element::element_mass(&mesh.section, h, MassKind::Consistent);
        let mut load = vec![0.0; mesh.dofs()];
        for e in 0..mesh.elements {
            let d0 = self.root_offset_m + e as f64 * h;
            let rigid = [d0, 1.0, d0 + h, 1.0];
            for (a, dof) in mesh.element_dofs(e).into_iter().enumerate() {
                if let Some(i) = dof {
                    for (b, r) in rigid.iter().enumerate() {
                        load[i] += m_e[(a, b)] * r;
                    }
                }
            }
        }
        load
    }
}

/// The resolved multibody model (summary.json `layout`).
#[derive(Debug, Clone, Serialize)]
pub struct Layout {
    /// g, m/s^2.
    pub gravity_m_s2: f64,
    /// The chassis body, wheels included.
    pub chassis: BodyLayout,
    /// The four tyres, in [`WHEEL_NAMES`] order.
    pub wheels: Vec<WheelLayout>,
    /// The boom frame.
    pub frame: FrameLayout,
    /// Both booms.
    pub booms: BoomsLayout,
}

impl Layout {
    /// Resolves the model's multibody layout. Errors name the model field whose value cannot
    /// be laid out (a chassis centre of mass outside the wheelbase, a tyre pressed flat).
    pub fn from_model(model: &Model, options: &LayoutOptions) -> Result<Self, Error> {
        let src = model.source.as_str();
        let mb = &model.multibody;
        let c = &model.chassis;
        let total = model.sprayer.total_mass;
        let m1 = model.sprayer.front_axle_mass;
        let m2 = model.suspension.fixed_end_mass;
        let l = c.wheelbase;
        let radius = c.wheel_radius;
        let boom_mass = model.boom.section.mass_per_length() * model.boom.length;
        let booms_mass = 2.0 * boom_mass;
        let chassis_mass = total - m2 - booms_mass;
        if chassis_mass <= 0.0 {
            return Err(InputError::invalid(
                src,
                "sprayer.mass_kg",
                total,
                format!(
                    "must exceed the boom frame m2 = {m2} kg plus both booms 2 rho A L = \
                     {booms_mass:.3} kg (the chassis body is M1 - m2 - 2 rho A L)"
                ),
            )
            .into());
        }
        crate::fe::check_elements(crate::error::REQUEST, "elements", options.elements)?;
        if let Some(n) = options.boom_modes {
            if n < 1 || n > 2 * options.elements {
                return Err(InputError::invalid(
                    crate::error::REQUEST,
                    "boom_modes",
                    n,
                    format!(
                        "must be between 1 and the boom's {} FE degrees of freedom",
                        2 * options.elements
                    ),
                )
                .into());
            }
        }
        let x_mount = mb.mount_x;
        let x_frame = x_mount + mb.frame_com_ahead_of_mount;
        let x_whole = -l * (1.0 - m1 / total);
        let x_chassis = (total * x_whole - m2 * x_frame - booms_mass * x_mount) / chassis_mass;
        if !(x_chassis > -l && x_chassis < 0.0) {
            return Err(InputError::invalid(
                src,
                "multibody.mount_x_m",
                x_mount,
                format!(
                    "puts the chassis body's centre of mass at x = {x_chassis:.4} m, outside the \
                     wheelbase (-{l}..0 m): the whole sprayer could not put m1 g on the front axle"
                ),
            )
            .into());
        }
        // static axle loads: moment balance of the whole sprayer about the rear axle
        let weight = total * GRAVITY;
        let front_load = weight * (x_whole + l) / l;
        let rear_load = weight - front_load;
        let front_law = (
            0.5 * model.sprayer.tyre_stiffness,
            0.5 * model.sprayer.tyre_damping,
        );
        let rear_law = (0.5 * c.rear_tyre_stiffness, 0.5 * c.rear_tyre_damping);
        let front_deflection = 0.5 * front_load / front_law.0;
        let rear_deflection = 0.5 * rear_load / rear_law.0;
        crate::chassis::check_static_deflections(model, [front_deflection, rear_deflection])?;
        let z_front = radius - front_deflection;
        let z_rear = radius - rear_deflection;
        let hub_line = |x: f64| z_front + (z_front - z_rear) * x / l;
        let half_track = 0.5 * c.track;
        let wheels = [
            (0.0, half_track, z_front, front_law, front_load),
            (0.0, -half_track, z_front, front_law, front_load),
            (-l, half_track, z_rear, rear_law, rear_load),
            (-l, -half_track, z_rear, rear_law, rear_load),
        ]
        .iter()
        .zip(WHEEL_NAMES)
        .map(|(&(x, y, z, law, axle_load), name)| WheelLayout {
            name: name.to_string(),
            hub_m: [x, y, z],
            radius_m: radius,
            stiffness_n_per_m: law.0,
            damping_n_s_per_m: law.1,
            static_load_n: 0.5 * axle_load,
        })
        .collect();

        let a_c = -x_chassis;
        let b_c = l + x_chassis;
        let pitch_inertia = mb.chassis_pitch_dynamic_index * chassis_mass * a_c * b_c;
        let roll_inertia = mb.chassis_roll_inertia;
        let chassis = BodyLayout {
            mass_kg: chassis_mass,
            com_m: [
                x_chassis,
                0.0,
                hub_line(x_chassis) + mb.chassis_com_height_above_hubs,
            ],
            inertia_kg_m2: [roll_inertia, pitch_inertia, roll_inertia + pitch_inertia],
        };
        let mount = [x_mount, 0.0, hub_line(x_mount) + mb.mount_height_above_hubs];
        let frame = FrameLayout {
            mass_kg: m2,
            com_m: [x_frame, 0.0, mount[2] + mb.frame_com_above_mount],
            inertia_kg_m2: mb.frame_inertia,
            mount_m: mount,
            stiffness_n_per_m: model.suspension.stiffness,
            damping_n_s_per_m: model.suspension.damping,
            roll_stiffness_n_m_per_rad: (!options.roll_locked).then_some(mb.roll_stiffness),
            roll_damping_n_m_s_per_rad: if options.roll_locked {
                0.0
            } else {
                mb.roll_damping
            },
        };
        let section = &model.boom.section;
        let mut booms = BoomsLayout {
            root_offset_m: mb.boom_root_offset,
            length_m: model.boom.length,
            elements: options.elements,
            modes: options.boom_modes,
            youngs_modulus_pa: section.youngs_modulus,
            second_moment_of_area_m4: section.second_moment_of_area,
            density_kg_per_m3: section.density,
            area_m2: section.area,
            rayleigh_alpha: 0.0,
            rayleigh_beta: 0.0,
        };
        let beam = booms.mesh().assemble();
        let w = beam_modes_lowest(&beam, 2.min(beam.mass.order()))?
            .basis
            .angular_frequency;
        let z = model.boom.damping_ratio;
        let rayleigh = if w.len() >= 2 {
            Rayleigh::fit(w[0], z, w[1], z)
        } else {
            // one element in a 2-DOF mesh always has two modes; keep a stiffness-only fit
            Rayleigh {
                mass_coefficient: 0.0,
                stiffness_coefficient: 2.0 * z / w[0],
            }
        };
        booms.rayleigh_alpha = rayleigh.mass_coefficient;
        booms.rayleigh_beta = rayleigh.stiffness_coefficient;
        Ok(Self {
            gravity_m_s2: GRAVITY,
            chassis,
            wheels,
            frame,
            booms,
        })
    }

    /// Whole sprayer mass: chassis + frame + both booms, kg (= the model's M1).
    pub fn total_mass_kg(&self) -> f64 {
        self.chassis.mass_kg + self.frame.mass_kg + 2.0 * self.booms.mass_kg()
    }

    /// Wheelbase, m (front hub x minus rear hub x).
    pub fn wheelbase_m(&self) -> f64 {
        self.wheels[0].hub_m[0] - self.wheels[2].hub_m[0]
    }

    /// Track, m (left hub y minus right hub y).
    pub fn track_m(&self) -> f64 {
        self.wheels[0].hub_m[1] - self.wheels[1].hub_m[1]
    }

    /// The frame's roll stiffness, or `None` when roll is locked.
    pub fn roll_locked(&self) -> bool {
        self.frame.roll_stiffness_n_m_per_rad.is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Static loads of the whole sprayer from the bodies' own weights and positions, N:
    /// independent of how [`Layout::from_model`] computed the tyres' loads.
    fn axle_loads_from_bodies(layout: &Layout) -> (f64, f64) {
        let g = layout.gravity_m_s2;
        let l = layout.wheelbase_m();
        let x_rear = layout.wheels[2].hub_m[0];
        let bodies = [
            (layout.chassis.mass_kg, layout.chassis.com_m[0]),
            (layout.frame.mass_kg, layout.frame.com_m[0]),
            (2.0 * layout.booms.mass_kg(), layout.frame.mount_m[0]),
        ];
        let weight: f64 = bodies.iter().map(|(m, _)| m * g).sum();
        let moment_about_rear: f64 = bodies.iter().map(|(m, x)| m * g * (x - x_rear)).sum();
        let front = moment_about_rear / l;
        (front, weight - front)
    }

    /// The paper's totals are carried to 0.1 % (issue 13's bound for the sum).
    const TOTAL_LOAD_TOL: f64 = 1e-3;
    /// The front pair's share to 0.5 % (issue 13's bound).
    const FRONT_LOAD_TOL: f64 = 5e-3;
    /// Sums of a few products of order 1e4: exact algebra to rounding.
    const ALGEBRA_TOL: f64 = 1e-12;

    #[test]
    fn wheel_loads_sum_to_whole_weight_and_front_pair_carries_m1_g() {
        for toml in [
            crate::model::DEFAULT_MODEL_TOML,
            crate::model::DEFAULT_MODEL_TYPE_B_TOML,
        ] {
            let model = crate::model::parse_model(toml, "embedded").unwrap();
            let layout = Layout::from_model(&model, &LayoutOptions::default()).unwrap();
            let g = GRAVITY;
            let total: f64 = layout.wheels.iter().map(|w| w.static_load_n).sum();
            let whole = model.sprayer.total_mass * g;
            assert!(
                (total - whole).abs() <= TOTAL_LOAD_TOL * whole,
                "{total} vs {whole}"
            );
            let front = layout.wheels[0].static_load_n + layout.wheels[1].static_load_n;
            let m1g = model.sprayer.front_axle_mass * g;
            assert!(
                (front - m1g).abs() <= FRONT_LOAD_TOL * m1g,
                "{front} vs {m1g}"
            );
            // and the bodies' own weights put the same loads on the axles
            let (f_bodies, r_bodies) = axle_loads_from_bodies(&layout);
            assert!(
                (f_bodies - front).abs() <= FRONT_LOAD_TOL * m1g,
                "{f_bodies}"
            );
            let rear = total - front;
            assert!(
                (r_bodies - rear).abs() <= TOTAL_LOAD_TOL * whole,
                "{r_bodies}"
            );
        }
    }

    #[test]
    fn chassis_is_the_whole_less_frame_and_booms() {
        let model = crate::model::load_model(None).unwrap();
        let layout = Layout::from_model(&model, &LayoutOptions::default()).unwrap();
        let booms = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
        let expected = model.sprayer.total_mass - model.suspension.fixed_end_mass - booms;
        assert!((layout.chassis.mass_kg - expected).abs() < ALGEBRA_TOL * expected);
        assert!((layout.total_mass_kg() - model.sprayer.total_mass).abs() < 1e-9);
        // hubs at R less the static deflection, the mount above the front axle
        for w in &layout.wheels {
            let d = w.static_load_n / w.stiffness_n_per_m;
            assert!((w.hub_m[2] - (w.radius_m - d)).abs() < ALGEBRA_TOL);
        }
        assert_eq!(layout.frame.mount_m[0], 0.0);
        assert!(layout.roll_locked() == LayoutOptions::default().roll_locked);
    }

    #[test]
    fn a_mount_far_ahead_is_rejected_by_field() {
        let mut model = crate::model::load_model(None).unwrap();
        model.multibody.mount_x = 40.0;
        let e = Layout::from_model(&model, &LayoutOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("multibody.mount_x_m"), "{e}");
    }
}
