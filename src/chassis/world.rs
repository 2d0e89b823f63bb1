//! The rapier world of the sprayer crossing the obstacle.
//!
//! - One dynamic rigid body: the sprayer of mass M1 with its four wheels rigid on their axles
//!   (the sprayer has no wheel suspension, so a wheel moves with the frame; its spin does not
//!   enter the vertical dynamics). Its mass properties are rapier's sum of the frame's (given as
//!   additional mass properties) and the four wheel colliders' (cylinders of radius R carrying
//!   the model's wheel masses), laid out by [`MassLayout`]: front axle load `m1 g` at rest,
//!   pitch inertia `M1 a b`.
//! - A fixed body carrying the terrain colliders: the ground half-space and the 0.1 x 0.1 m
//!   block under both front wheels (paper sec. 2.3), which the rear wheels cross later.
//! - No rapier contact between wheels and terrain (all colliders are in no interaction group):
//!   the tyres are the radial spring-dampers of [`super::tyre`], evaluated from the
//!   enveloping-circle contacts of [`super::terrain`] at the start of each step and applied to
//!   the body at the hubs as external forces (`reset_forces`/`add_force_at_point`), held over
//!   the step. rapier integrates the body (symplectic Euler, one solver substep: there are no
//!   constraints to iterate on).
//! - Constant forward speed: the body's forward translation is locked (infinite effective
//!   mass along x) with its velocity set to the crossing speed, so it advances at exactly that
//!   speed while heave and pitch stay free; lateral translation, roll and yaw are locked (the
//!   crossing is symmetric). The lock stands for a drive that holds the speed whatever the
//!   climb costs; it takes the rearward component of the edge force at the centre of mass,
//!   which sits at the axle height (not reported; this height keeps that component from
//!   pitching the body).
//! - The sprayer starts at static equilibrium: each tyre pre-compressed by its static load,
//!   the body pitched to match, at rest vertically, with the front tyre circles just touching
//!   the block's leading edge (t = 0 is the first contact).

use rapier3d_f64::prelude::*;

use super::contact::{TyreModel, WheelTyre};
use super::layout::MassLayout;
use super::terrain::{StepBlock, Terrain};
use super::tyre::TyreLaw;
use crate::error::{InputError, NumericalError};
use crate::model::{Model, GRAVITY};

/// Width of a wheel collider, m: geometry only (roll and yaw are locked, and a cylinder's
/// inertia about its own axis does not depend on its width).
pub const WHEEL_COLLIDER_WIDTH: f64 = 0.2;

/// Options of a crossing world, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorldOptions {
    /// Forward speed, m/s.
    pub speed: crate::model::ForwardSpeed,
    /// rapier time step, s.
    pub dt: f64,
    /// `false` removes the block (flat ground only), for checks of the static state.
    pub with_obstacle: bool,
}

/// The tyre forces on each axle (sum of its two tyres), N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxleForces {
    /// Front axle, `[forward, vertical]`.
    pub front: [f64; 2],
    /// Rear axle, `[forward, vertical]`.
    pub rear: [f64; 2],
}

#[derive(Debug, Clone, Copy)]
struct Wheel {
    /// Hub position in the body frame (origin at the sprayer's centre of mass).
    local_hub: Vector,
    tyre: WheelTyre,
    front: bool,
}

/// The rapier world and what it needs to apply the tyre forces.
pub struct ChassisWorld {
    world: PhysicsWorld,
    body: RigidBodyHandle,
    terrain: Terrain,
    wheels: [Wheel; 4],
    wheel_radius: f64,
    layout: MassLayout,
    initial_front_height: f64,
    initial_rear_height: f64,
    steps_taken: usize,
    tyre_model: TyreModel,
}

impl std::fmt::Debug for ChassisWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ChassisWorld")
            .field("terrain", &self.terrain)
            .field("layout", &self.layout)
            .field("steps_taken", &self.steps_taken)
            .finish_non_exhaustive()
    }
}

/// Checks the options (named by CLI option).
pub fn validate_options(options: &WorldOptions) -> Result<(), InputError> {
    let src = crate::error::REQUEST;
    crate::model::check_dt(src, "dt", options.dt)?;
    Ok(())
}

impl ChassisWorld {
    /// Builds the world for the model at static equilibrium, with the reference tyre
    /// ([`TyreModel::default`]: envelope contact, immediate damper).
    pub fn new(model: &Model, options: &WorldOptions) -> Result<Self, InputError> {
        Self::with_tyre(model, options, TyreModel::default())
    }

    /// Builds the world with the tyre model `tyre`, at its static equilibrium (the point
    /// tyre's deflection `load / k`; the radial springs' own, which differs from it by their
    /// discretisation error, see `super::radial`).
    pub fn with_tyre(
        model: &Model,
        options: &WorldOptions,
        tyre: TyreModel,
    ) -> Result<Self, InputError> {
        validate_options(options)?;
        if let super::TyreContact::RadialSprings(s) = tyre.contact {
            if s.count < super::radial::MIN_RADIAL_SPRINGS {
                return Err(InputError::invalid(
                    crate::error::REQUEST,
                    "radial_springs",
                    s.count as f64,
                    format!(
                        "the radial-spring tyre needs at least {} springs over its lower half",
                        super::radial::MIN_RADIAL_SPRINGS
                    ),
                ));
            }
        }
        let layout = MassLayout::from_model(model)?;
        let c = &model.chassis;
        let radius = c.wheel_radius;
        let front_law =
            TyreLaw::per_wheel_of_axle(model.sprayer.tyre_stiffness, model.sprayer.tyre_damping);
        let rear_law = TyreLaw::per_wheel_of_axle(c.rear_tyre_stiffness, c.rear_tyre_damping);
        let front_deflection = front_law.static_deflection(0.5 * layout.front_static_load());
        let rear_deflection = rear_law.static_deflection(0.5 * layout.rear_static_load());
        super::tyre::check_static_deflections(model, [front_deflection, rear_deflection])?;
        // the radial springs carry the load at their own (discretised) static deflection
        let (front_deflection, rear_deflection) = match tyre.contact {
            super::TyreContact::RadialSprings(s) => (
                s.static_deflection(
                    0.5 * layout.front_static_load(),
                    front_law.stiffness,
                    radius,
                ),
                s.static_deflection(0.5 * layout.rear_static_load(), rear_law.stiffness, radius),
            ),
            _ => (front_deflection, rear_deflection),
        };
        let front_height = radius - front_deflection;
        let rear_height = radius - rear_deflection;
        let h = model.obstacle.height;
        if h >= front_height {
            return Err(InputError::invalid(
                &model.source,
                "obstacle.height_m",
                h,
                format!(
                    "must be less than the wheel radius chassis.wheel_radius_m = {radius} m less \
                     the static tyre deflection ({front_deflection:.4} m): the wheel must be able \
                     to climb it"
                ),
            ));
        }
        let wheelbase = layout.wheelbase();
        let (a, b) = (layout.front_axle_offset, layout.rear_axle_offset);
        // pitch (nose up positive) that puts the hubs at their static heights
        let pitch = ((front_height - rear_height) / wheelbase).asin();
        let (sin, cos) = pitch.sin_cos();
        let front_hub_x = 0.0;
        let com = Vector::new(front_hub_x - a * cos, front_height - a * sin, 0.0);
        let leading_edge = front_hub_x + (radius * radius - (front_height - h).powi(2)).sqrt();
        let terrain = Terrain {
            block: options.with_obstacle.then_some(StepBlock {
                leading_edge,
                length: model.obstacle.length,
                height: h,
            }),
        };

        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, -GRAVITY, 0.0);
        world.integration_parameters.dt = options.dt;
        world.integration_parameters.num_solver_iterations = 1;

        let ground_body = world.insert_body(RigidBodyBuilder::fixed());
        let no_contacts = InteractionGroups::none();
        world.insert_collider(
            ColliderBuilder::new(SharedShape::halfspace(Vector::Y)).collision_groups(no_contacts),
            Some(ground_body),
        );
        if let Some(block) = &terrain.block {
            world.insert_collider(
                ColliderBuilder::cuboid(
                    0.5 * block.length,
                    0.5 * block.height,
                    0.5 * c.track + WHEEL_COLLIDER_WIDTH,
                )
                .translation(Vector::new(
                    block.leading_edge + 0.5 * block.length,
                    0.5 * block.height,
                    0.0,
                ))
                .collision_groups(no_contacts),
                Some(ground_body),
            );
        }

        let frame = MassProperties::new(
            Vector::new(layout.frame_com_offset, 0.0, 0.0),
            layout.frame_mass,
            Vector::new(
                layout.frame_pitch_inertia,
                layout.frame_pitch_inertia,
                layout.frame_pitch_inertia,
            ),
        );
        let body = world.insert_body(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(com, Rotation::from_rotation_z(pitch)))
                .additional_mass_properties(frame)
                .locked_axes(
                    LockedAxes::TRANSLATION_LOCKED_X
                        | LockedAxes::TRANSLATION_LOCKED_Z
                        | LockedAxes::ROTATION_LOCKED_X
                        | LockedAxes::ROTATION_LOCKED_Y,
                )
                .linvel(Vector::new(options.speed.m_per_s(), 0.0, 0.0))
                .can_sleep(false),
        );
        let half_track = 0.5 * c.track;
        let wheels = [
            (a, half_track, front_law, true, layout.front_wheel_mass),
            (a, -half_track, front_law, true, layout.front_wheel_mass),
            (-b, half_track, rear_law, false, layout.rear_wheel_mass),
            (-b, -half_track, rear_law, false, layout.rear_wheel_mass),
        ]
        .map(|(x, z, law, front, mass)| {
            let static_deflection = if front {
                front_deflection
            } else {
                rear_deflection
            };
            let local_hub = Vector::new(x, 0.0, z);
            world.insert_collider(
                ColliderBuilder::cylinder(0.5 * WHEEL_COLLIDER_WIDTH, radius)
                    .rotation(Vector::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0))
                    .translation(local_hub)
                    .mass(mass)
                    .collision_groups(no_contacts),
                Some(body),
            );
            Wheel {
                local_hub,
                tyre: WheelTyre {
                    law,
                    static_deflection,
                    model: tyre,
                },
                front,
            }
        });
        // rapier sums the colliders' and the additional mass properties lazily, at the next
        // step; the tyre forces of the first step need the right centre of mass now
        let PhysicsWorld {
            bodies, colliders, ..
        } = &mut world;
        bodies[body].recompute_mass_properties_from_colliders(colliders);
        Ok(Self {
            world,
            body,
            terrain,
            wheels,
            wheel_radius: radius,
            layout,
            initial_front_height: front_height,
            initial_rear_height: rear_height,
            steps_taken: 0,
            tyre_model: tyre,
        })
    }

    /// The tyre model the world runs.
    pub fn tyre_model(&self) -> &TyreModel {
        &self.tyre_model
    }

    /// The mass layout the body was built from.
    pub fn layout(&self) -> &MassLayout {
        &self.layout
    }

    /// The terrain under the wheels.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The sprayer's rigid body.
    pub fn body(&self) -> &RigidBody {
        &self.world.bodies[self.body]
    }

    /// The rapier world.
    pub fn physics(&self) -> &PhysicsWorld {
        &self.world
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.steps_taken as f64 * self.world.integration_parameters.dt
    }

    /// Number of steps taken.
    pub fn steps_taken(&self) -> usize {
        self.steps_taken
    }

    fn hub(&self, wheel: &Wheel) -> Vector {
        self.body().position().transform_point(wheel.local_hub)
    }

    /// Mean height of the front hubs above their static height, m.
    pub fn front_axle_displacement(&self) -> f64 {
        self.axle_height(true) - self.initial_front_height
    }

    /// Mean height of the rear hubs above their static height, m.
    pub fn rear_axle_displacement(&self) -> f64 {
        self.axle_height(false) - self.initial_rear_height
    }

    fn axle_height(&self, front: bool) -> f64 {
        let hubs: Vec<f64> = self
            .wheels
            .iter()
            .filter(|w| w.front == front)
            .map(|w| self.hub(w).y)
            .collect();
        hubs.iter().sum::<f64>() / hubs.len() as f64
    }

    /// Forward position of the front hubs, m (0 at t = 0).
    pub fn front_hub_x(&self) -> f64 {
        self.hub(&self.wheels[0]).x
    }

    fn wheel_forces(&self) -> Result<[[f64; 2]; 4], NumericalError> {
        let body = self.body();
        let mut out = [[0.0; 2]; 4];
        for (w, f) in self.wheels.iter().zip(&mut out) {
            let hub = self.hub(w);
            let v = body.velocity_at_point(hub);
            *f = w
                .tyre
                .force(&self.terrain, [hub.x, hub.y], [v.x, v.y], self.wheel_radius)
                .map_err(|_| NumericalError::Diverged {
                    time: self.time(),
                    step: self.steps_taken,
                    detail: format!(
                        "a hub reached the obstacle (tyre bottomed out) at x = {:.4} m, y = {:.4} m",
                        hub.x, hub.y
                    ),
                })?;
        }
        Ok(out)
    }

    /// The tyre forces in the current state, summed per axle.
    pub fn axle_forces(&self) -> Result<AxleForces, NumericalError> {
        let f = self.wheel_forces()?;
        Ok(self.sum_axles(&f))
    }

    fn sum_axles(&self, f: &[[f64; 2]; 4]) -> AxleForces {
        let mut out = AxleForces::default();
        for (w, g) in self.wheels.iter().zip(f) {
            let axle = if w.front {
                &mut out.front
            } else {
                &mut out.rear
            };
            axle[0] += g[0];
            axle[1] += g[1];
        }
        out
    }

    /// Advances one step with the tyre forces of the current state held over it; returns
    /// those forces.
    pub fn step(&mut self) -> Result<AxleForces, NumericalError> {
        let forces = self.wheel_forces()?;
        let hubs: Vec<Vector> = self.wheels.iter().map(|w| self.hub(w)).collect();
        let body = &mut self.world.bodies[self.body];
        body.reset_forces(false);
        body.reset_torques(false);
        for (hub, f) in hubs.iter().zip(&forces) {
            body.add_force_at_point(Vector::new(f[0], f[1], 0.0), *hub, false);
        }
        self.world.step();
        self.steps_taken += 1;
        let p = self.body().translation();
        let omega = self.body().angvel();
        if !(p.is_finite() && omega.is_finite() && p.y.abs() < 1e3) {
            return Err(NumericalError::Diverged {
                time: self.time(),
                step: self.steps_taken,
                detail: format!("body position {p:?}, angular velocity {omega:?}"),
            });
        }
        Ok(self.sum_axles(&forces))
    }
}
