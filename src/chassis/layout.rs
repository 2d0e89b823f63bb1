//! Where the sprayer's mass sits: axle positions from the centre of mass, the frame's share of
//! the mass once the four wheels are taken out, and the pitch inertia.
//!
//! Static balance of a rigid body on two axles a wheelbase `l` apart fixes the centre of mass:
//! the front axle carries `m1 g` (paper Table 1) when the centre of mass lies
//! `b = l m1 / M1` ahead of the rear axle and `a = l - b` behind the front axle.
//!
//! The pitch inertia about the centre of mass is not reported. boomdyn takes
//! `I = M1 a b` (a dynamic index `I / (M1 a b)` of 1, close to that of many wheeled
//! vehicles): then a vertical force at one axle does not move the other, and each axle point
//! moves as a mass `m1 = M1 b / l` (front) or `M1 a / l` (rear) on its tyres. That is exactly the
//! front-axle mass of the paper's eq. (1), so the rigid chassis and the paper's first stage
//! describe the same axle.
//!
//! The wheels are rigid on their axles (the sprayer has no wheel suspension): they are part
//! of this rigid body, point masses at the hubs with their own spin inertia `m R^2 / 2` (a
//! uniform disc). The frame (everything but the wheels) gets the rest of the mass, centre of
//! mass and pitch inertia; a model whose wheels alone would exceed them is rejected.

use crate::error::InputError;
use crate::model::{Model, GRAVITY};

/// Mass distribution of the rigid chassis, SI. Lengths along the driving direction are
/// measured from the whole sprayer's centre of mass, forward positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassLayout {
    /// Whole sprayer mass M1 (frame and four wheels), kg.
    pub total_mass: f64,
    /// Distance from the centre of mass forward to the front axle, a, m.
    pub front_axle_offset: f64,
    /// Distance from the centre of mass back to the rear axle, b, m.
    pub rear_axle_offset: f64,
    /// Pitch inertia of the whole sprayer about its centre of mass, `M1 a b`, kg m^2.
    pub pitch_inertia: f64,
    /// Mass of the frame (M1 less the four wheels), kg.
    pub frame_mass: f64,
    /// Centre of mass of the frame, forward of the sprayer's centre of mass, m.
    pub frame_com_offset: f64,
    /// Pitch inertia of the frame about its own centre of mass, kg m^2.
    pub frame_pitch_inertia: f64,
    /// Mass of one front wheel, kg.
    pub front_wheel_mass: f64,
    /// Mass of one rear wheel, kg.
    pub rear_wheel_mass: f64,
    /// Spin (pitch-axis) inertia of one front wheel about its hub, kg m^2.
    pub front_wheel_spin_inertia: f64,
    /// Spin (pitch-axis) inertia of one rear wheel about its hub, kg m^2.
    pub rear_wheel_spin_inertia: f64,
}

impl MassLayout {
    /// The layout of the model's sprayer, or an error naming the fields whose values cannot
    /// be a rigid body (wheels heavier than their axle's share, a frame with negative inertia).
    pub fn from_model(model: &Model) -> Result<Self, InputError> {
        let src = model.source.as_str();
        let s = &model.sprayer;
        let c = &model.chassis;
        let total_mass = s.total_mass;
        let front_axle_mass = s.front_axle_mass;
        if !(front_axle_mass > 0.0 && front_axle_mass < total_mass) {
            return Err(InputError::invalid(
                src,
                "sprayer.front_axle_mass_kg",
                front_axle_mass,
                format!(
                    "must lie strictly between 0 and sprayer.mass_kg = {total_mass}, or the \
                     centre of mass is outside the wheelbase"
                ),
            ));
        }
        let l = c.wheelbase;
        let b = l * front_axle_mass / total_mass;
        let a = l - b;
        let (mf, mr) = (c.front_wheel_mass, c.rear_wheel_mass);
        if 2.0 * mf >= front_axle_mass {
            return Err(InputError::invalid(
                src,
                "chassis.front_wheel_mass_kg",
                mf,
                format!(
                    "two front wheels must weigh less than the front-axle mass \
                     sprayer.front_axle_mass_kg = {front_axle_mass} (the frame's share of the \
                     front load would be negative)"
                ),
            ));
        }
        let rear_axle_mass = total_mass - front_axle_mass;
        if 2.0 * mr >= rear_axle_mass {
            return Err(InputError::invalid(
                src,
                "chassis.rear_wheel_mass_kg",
                mr,
                format!(
                    "two rear wheels must weigh less than the rear-axle mass \
                     sprayer.mass_kg - sprayer.front_axle_mass_kg = {rear_axle_mass} (the \
                     frame's share of the rear load would be negative)"
                ),
            ));
        }
        let r = c.wheel_radius;
        let front_wheel_spin_inertia = 0.5 * mf * r * r;
        let rear_wheel_spin_inertia = 0.5 * mr * r * r;
        let frame_mass = total_mass - 2.0 * (mf + mr);
        // first moment of the whole body about its centre of mass is zero
        let frame_com_offset = (2.0 * mr * b - 2.0 * mf * a) / frame_mass;
        let pitch_inertia = total_mass * a * b;
        let wheels_inertia = 2.0 * (mf * a * a + mr * b * b)
            + 2.0 * (front_wheel_spin_inertia + rear_wheel_spin_inertia);
        let frame_pitch_inertia =
            pitch_inertia - wheels_inertia - frame_mass * frame_com_offset * frame_com_offset;
        if frame_pitch_inertia <= 0.0 {
            return Err(InputError::invalid(
                src,
                "chassis.wheelbase_m",
                l,
                format!(
                    "with this wheelbase the four wheels alone exceed the pitch inertia M1 a b = \
                     {pitch_inertia:.1} kg m^2 (frame inertia {frame_pitch_inertia:.1}); lighten \
                     the wheels or change the mass split"
                ),
            ));
        }
        Ok(Self {
            total_mass,
            front_axle_offset: a,
            rear_axle_offset: b,
            pitch_inertia,
            frame_mass,
            frame_com_offset,
            frame_pitch_inertia,
            front_wheel_mass: mf,
            rear_wheel_mass: mr,
            front_wheel_spin_inertia,
            rear_wheel_spin_inertia,
        })
    }

    /// Wheelbase a + b, m.
    pub fn wheelbase(&self) -> f64 {
        self.front_axle_offset + self.rear_axle_offset
    }

    /// Static load on the front axle (both tyres), `M1 g b / l`, N.
    pub fn front_static_load(&self) -> f64 {
        self.total_mass * GRAVITY * self.rear_axle_offset / self.wheelbase()
    }

    /// Static load on the rear axle (both tyres), `M1 g a / l`, N.
    pub fn rear_static_load(&self) -> f64 {
        self.total_mass * GRAVITY * self.front_axle_offset / self.wheelbase()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sums of products of masses and lengths of order 1e3: exact algebra to rounding.
    const ALGEBRA_TOL: f64 = 1e-9;

    #[test]
    fn front_axle_carries_m1_and_parts_add_up() {
        let model = crate::model::load_model(None).unwrap();
        let l = MassLayout::from_model(&model).unwrap();
        let m1g = model.sprayer.front_axle_mass * GRAVITY;
        assert!((l.front_static_load() - m1g).abs() < ALGEBRA_TOL * m1g);
        let mass = l.frame_mass + 2.0 * (l.front_wheel_mass + l.rear_wheel_mass);
        assert!((mass - l.total_mass).abs() < ALGEBRA_TOL * l.total_mass);
        let (a, b) = (l.front_axle_offset, l.rear_axle_offset);
        let moment = l.frame_mass * l.frame_com_offset + 2.0 * l.front_wheel_mass * a
            - 2.0 * l.rear_wheel_mass * b;
        assert!(moment.abs() < ALGEBRA_TOL * l.total_mass);
        let inertia = l.frame_pitch_inertia
            + l.frame_mass * l.frame_com_offset.powi(2)
            + 2.0 * (l.front_wheel_mass * a * a + l.rear_wheel_mass * b * b)
            + 2.0 * (l.front_wheel_spin_inertia + l.rear_wheel_spin_inertia);
        assert!((inertia - l.pitch_inertia).abs() < ALGEBRA_TOL * l.pitch_inertia);
    }

    #[test]
    fn wheels_heavier_than_axle_share_are_rejected() {
        let mut model = crate::model::load_model(None).unwrap();
        model.chassis.front_wheel_mass = 300.0;
        let e = MassLayout::from_model(&model).unwrap_err().to_string();
        assert!(e.contains("chassis.front_wheel_mass_kg"), "{e}");
    }
}
