//! The compliant tyre: a radial spring-damper between the hub and each terrain contact.
//!
//! For a contact of penetration `delta` (the undeformed tyre circle into the terrain feature,
//! see [`super::terrain`]) and outward normal `n`, the tyre pushes the hub along `n` with
//!
//! `F = max(0, k delta + c delta')`,  `delta' = -n . v_hub`  (the terrain is fixed),
//!
//! and nothing when `delta <= 0`. `k` and `c` are one tyre's share of its axle's vertical
//! stiffness and damping: the paper's `k1`, `c1` (Table 1, eq. 1) split over the two front
//! wheels, and the model's rear-axle values over the two rear wheels. The force never pulls
//! (a tyre does not stick to the road), so a wheel may leave the ground.
//!
//! Physically this is a point-contact radial spring on the enveloping geometry of a rigid
//! circle: on flat ground it is the usual vertical tyre spring; on the block's edge it is the
//! same spring pressed by the corner, directed from the corner to the hub, so the climb has a
//! rearward component (taken by the drive, see [`super::world`]). It ignores the spreading of
//! the contact patch over the edge (a real tyre envelops the corner and its edge stiffness
//! differs from its flat-ground stiffness) and any tangential (rolling, traction) force.
//!
//! The force is a smooth function of the hub's position and velocity, so the time-stepped
//! history converges as the step shrinks; a rigid rapier contact would instead deliver a
//! velocity-level impulse whose peak grows as the step shrinks.

use super::terrain::TerrainContact;

/// One tyre's radial law, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreLaw {
    /// Radial stiffness of one tyre, N/m.
    pub stiffness: f64,
    /// Radial damping of one tyre, N s/m.
    pub damping: f64,
}

impl TyreLaw {
    /// One of the two tyres of an axle with vertical stiffness and damping `axle_*`.
    pub fn per_wheel_of_axle(axle_stiffness: f64, axle_damping: f64) -> Self {
        Self {
            stiffness: 0.5 * axle_stiffness,
            damping: 0.5 * axle_damping,
        }
    }

    /// Force on the hub, N, `[x, y]`, from one contact, for hub velocity `hub_velocity`
    /// (`[x, y]`, m/s).
    pub fn force(&self, contact: &TerrainContact, hub_velocity: [f64; 2]) -> [f64; 2] {
        if contact.penetration <= 0.0 {
            return [0.0, 0.0];
        }
        let n = contact.normal;
        let rate = -(n[0] * hub_velocity[0] + n[1] * hub_velocity[1]);
        self.force_along(contact.penetration, rate, 1.0, n)
    }

    /// Force on the hub, N, `[x, y]`, for a deflection `deflection` (m, > 0 in contact)
    /// changing at `rate` (m/s) along the unit normal `n`, the damper scaled by
    /// `damper_scale` (1 in full; see [`super::contact::DamperOnset`]).
    pub fn force_along(
        &self,
        deflection: f64,
        rate: f64,
        damper_scale: f64,
        n: [f64; 2],
    ) -> [f64; 2] {
        if deflection <= 0.0 {
            return [0.0, 0.0];
        }
        let magnitude = (self.stiffness * deflection + damper_scale * self.damping * rate).max(0.0);
        [magnitude * n[0], magnitude * n[1]]
    }

    /// Static deflection, m, of the tyre under a vertical load `load` (N) on flat ground.
    pub fn static_deflection(&self, load: f64) -> f64 {
        load / self.stiffness
    }
}

/// Checks the static tyre deflections `[front, rear]` (one tyre each, m) of a model: an
/// overflowing load is the mass's fault (`sprayer.mass_kg`); a deflection of half the wheel
/// radius or more means a tyre too soft for its load (its stiffness field is named).
pub fn check_static_deflections(
    model: &crate::model::Model,
    deflections: [f64; 2],
) -> Result<(), crate::error::InputError> {
    use crate::error::InputError;
    let c = &model.chassis;
    let radius = c.wheel_radius;
    let fields = [
        (
            "sprayer.tyre_stiffness_n_per_m",
            model.sprayer.tyre_stiffness,
        ),
        ("chassis.rear_tyre_stiffness_n_per_m", c.rear_tyre_stiffness),
    ];
    for (deflection, (field, value)) in deflections.into_iter().zip(fields) {
        if !deflection.is_finite() {
            // an overflowing load: the masses are at fault, not the tyre
            return Err(InputError::invalid(
                &model.source,
                "sprayer.mass_kg",
                model.sprayer.total_mass,
                "the static axle loads (mass times gravity, shared by the axles) are not \
                 finite numbers: the mass is out of range",
            ));
        }
        if deflection >= 0.5 * radius {
            return Err(InputError::invalid(
                &model.source,
                field,
                value,
                format!(
                    "the static tyre deflection {deflection:.4} m (the axle's static load from \
                     sprayer.mass_kg = {} kg over this stiffness) must stay below half the \
                     wheel radius chassis.wheel_radius_m = {radius} m: the tyre is too soft \
                     for the load, or the mass too large",
                    model.sprayer.total_mass
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXACT: f64 = 1e-12;

    fn ground(penetration: f64) -> TerrainContact {
        TerrainContact {
            penetration,
            normal: [0.0, 1.0],
        }
    }

    #[test]
    fn spring_and_damper_along_the_normal() {
        let law = TyreLaw::per_wheel_of_axle(2000.0, 200.0);
        // compressing at 0.5 m/s: 1000 * 0.01 + 100 * 0.5 = 60 N up
        let f = law.force(&ground(0.01), [3.0, -0.5]);
        assert!(f[0].abs() < EXACT && (f[1] - 60.0).abs() < EXACT, "{f:?}");
    }

    #[test]
    fn never_pulls_and_is_zero_out_of_contact() {
        let law = TyreLaw::per_wheel_of_axle(2000.0, 200.0);
        // rebounding fast: spring 10 N, damper -100 N: clamped to zero, not -90 N
        assert_eq!(law.force(&ground(0.01), [0.0, 1.0]), [0.0, 0.0]);
        assert_eq!(law.force(&ground(-0.01), [0.0, -1.0]), [0.0, 0.0]);
    }
}
