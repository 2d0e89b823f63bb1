//! How a tyre meets the terrain in the planar crossing: the contact geometry (point, the rigid
//! circle's envelope, distributed radial springs) and the damper's onset, turned into the force
//! on the hub through the radial law of [`super::tyre`].
//!
//! - `point`: the classic point follower, deflection `delta = h(x_hub) - (y_hub - R)` under the
//!   hub, vertical force; the block's face is a jump of `h` in the deflection (the road's rate
//!   ignores it: it is a step, not a slope).
//! - `envelope`: the undeformed circle against each terrain feature (see [`super::terrain`]),
//!   one radial spring per feature along the normal from its closest point (the default, and
//!   what every other figure of the crossing uses).
//! - `radial-springs`: the distributed tyre of [`super::radial`], with its equivalent
//!   deflection and direction.
//!
//! Damper onset (what sets the landing spike): `immediate` applies `c delta'` in full from the
//! first contact, so a wheel landing at speed `v` takes `c v` at once; `ramped` scales the
//! damper by `min(1, delta / delta_s)`, `delta_s` the tyre's static deflection, so it grows
//! with penetration from zero (Hunt-Crossley-like) and is in full at and beyond the static
//! state (the linear bounce about equilibrium is the same).

use super::radial::{Bottomed, RadialSprings, DEFAULT_RADIAL_SPRINGS};
use super::terrain::Terrain;
use super::tyre::TyreLaw;

/// The contact geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TyreContact {
    /// Road height under the hub, vertical force.
    Point,
    /// Rigid circle against each terrain feature.
    Envelope,
    /// Distributed radial springs over the lower half circle.
    RadialSprings(RadialSprings),
}

impl TyreContact {
    /// The radial-spring tyre with the default spring count.
    pub fn radial_springs() -> Self {
        TyreContact::RadialSprings(RadialSprings {
            count: DEFAULT_RADIAL_SPRINGS,
        })
    }

    /// The name used on the command line and in `summary.json`.
    pub fn name(&self) -> &'static str {
        match self {
            TyreContact::Point => "point",
            TyreContact::Envelope => "envelope",
            TyreContact::RadialSprings(_) => "radial-springs",
        }
    }
}

/// How the tyre's damper comes in with penetration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DamperOnset {
    /// In full from the first contact.
    Immediate,
    /// Ramped from zero over the static deflection.
    Ramped,
}

impl DamperOnset {
    /// The name used on the command line and in `summary.json`.
    pub fn name(&self) -> &'static str {
        match self {
            DamperOnset::Immediate => "immediate",
            DamperOnset::Ramped => "ramped",
        }
    }
}

/// The tyre model of the crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreModel {
    /// Contact geometry.
    pub contact: TyreContact,
    /// Damper onset.
    pub damper_onset: DamperOnset,
}

impl Default for TyreModel {
    /// Envelope contact, immediate damper: the crossing's reference model.
    fn default() -> Self {
        Self {
            contact: TyreContact::Envelope,
            damper_onset: DamperOnset::Immediate,
        }
    }
}

/// One tyre's law with its damper onset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelTyre {
    /// Spring and damper.
    pub law: TyreLaw,
    /// Static deflection on flat ground, m (the ramp depth of [`DamperOnset::Ramped`]).
    pub static_deflection: f64,
    /// The model.
    pub model: TyreModel,
}

impl WheelTyre {
    fn along(&self, deflection: f64, rate: f64, n: [f64; 2]) -> [f64; 2] {
        if deflection <= 0.0 {
            return [0.0, 0.0];
        }
        let scale = match self.model.damper_onset {
            DamperOnset::Immediate => 1.0,
            DamperOnset::Ramped => (deflection / self.static_deflection).min(1.0),
        };
        self.law.force_along(deflection, rate, scale, n)
    }

    /// Force on the hub, N, `[x, y]`, for a tyre of `radius` at `hub` moving at `v`.
    pub fn force(
        &self,
        terrain: &Terrain,
        hub: [f64; 2],
        v: [f64; 2],
        radius: f64,
    ) -> Result<[f64; 2], Bottomed> {
        match self.model.contact {
            TyreContact::Point => {
                let road = terrain.height_under(hub[0]);
                let deflection = road - (hub[1] - radius);
                if hub[1] <= road {
                    return Err(Bottomed);
                }
                Ok(self.along(deflection, -v[1], [0.0, 1.0]))
            }
            TyreContact::Envelope => {
                let (contacts, _) = terrain.contacts(hub, radius).ok_or(Bottomed)?;
                let mut f = [0.0; 2];
                for c in contacts.iter().flatten() {
                    let n = c.normal;
                    let rate = -(n[0] * v[0] + n[1] * v[1]);
                    let g = self.along(c.penetration, rate, n);
                    f[0] += g[0];
                    f[1] += g[1];
                }
                Ok(f)
            }
            TyreContact::RadialSprings(springs) => {
                let c = springs.contact(terrain, hub, v, radius)?;
                Ok(c.map_or([0.0; 2], |c| {
                    self.along(c.deflection, c.deflection_rate, c.normal)
                }))
            }
        }
    }
}
