//! The road profile under the wheels: flat ground `y <= 0` and, optionally, the paper's step
//! block (sec. 2.3) `x0 <= x <= x0 + length`, `0 <= y <= height`, spanning both wheel tracks.
//!
//! Geometry lives in the vertical plane of a wheel (x forward, y up). The tyre's contact with
//! each feature is found from the undeformed tyre circle (radius `R`, centred at the hub): the
//! closest point `p` of the feature to the hub at distance `d` gives the penetration
//! `delta = R - d` and the outward unit normal `n = (hub - p) / d`. On flat ground that is the
//! vertical tyre deflection; on the block's edge it is the rigid circle pressing on the corner,
//! so the hub rides on the enveloping profile of a circle rolling over a rectangle: the climb
//! starts when the circle first touches the edge, `sqrt(R^2 - (R - delta_s - h)^2)` before it,
//! not when the contact patch reaches the block.
//!
//! The same features are rapier colliders in the world (a half-space and a cuboid, see
//! [`super::world`]); the closed-form distances here match parry's ball/cuboid contact query,
//! which a unit test checks.

/// The step block, in the wheel plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepBlock {
    /// x of the block's leading (first met) face, m.
    pub leading_edge: f64,
    /// Length along x, m.
    pub length: f64,
    /// Height above the ground, m.
    pub height: f64,
}

/// Ground plus an optional step block.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terrain {
    /// The block, or `None` for flat ground only.
    pub block: Option<StepBlock>,
}

/// The contact of the undeformed tyre circle with one terrain feature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerrainContact {
    /// Penetration of the circle into the feature, `R - d`, m (> 0 in contact).
    pub penetration: f64,
    /// Unit normal from the feature's closest point towards the hub, `[x, y]`.
    pub normal: [f64; 2],
}

/// Largest number of features a wheel can touch at once (ground and block).
pub const MAX_CONTACTS: usize = 2;

impl Terrain {
    /// Contacts (penetration > 0) of a tyre circle of `radius` centred at `hub` = `[x, y]`.
    ///
    /// Returns `None` when the hub itself is inside the block: the tyre has bottomed out,
    /// which the radial point-contact law cannot represent.
    pub fn contacts(
        &self,
        hub: [f64; 2],
        radius: f64,
    ) -> Option<([Option<TerrainContact>; MAX_CONTACTS], usize)> {
        let mut out = [None; MAX_CONTACTS];
        let mut n = 0;
        let ground = radius - hub[1];
        if ground > 0.0 {
            out[n] = Some(TerrainContact {
                penetration: ground,
                normal: [0.0, 1.0],
            });
            n += 1;
        }
        if let Some(b) = &self.block {
            let p = [
                hub[0].clamp(b.leading_edge, b.leading_edge + b.length),
                hub[1].clamp(0.0, b.height),
            ];
            let (dx, dy) = (hub[0] - p[0], hub[1] - p[1]);
            let d = dx.hypot(dy);
            if d == 0.0 {
                return None;
            }
            if d < radius {
                out[n] = Some(TerrainContact {
                    penetration: radius - d,
                    normal: [dx / d, dy / d],
                });
                n += 1;
            }
        }
        Some((out, n))
    }

    /// Height of the terrain under `x`, m: the block's height over its length, else 0 (the
    /// point follower's road).
    pub fn height_under(&self, x: f64) -> f64 {
        match &self.block {
            Some(b) if x >= b.leading_edge && x <= b.leading_edge + b.length => b.height,
            _ => 0.0,
        }
    }

    /// Height of the hub of a rigid circle of `radius` resting on the terrain at `x` (the
    /// enveloping profile), m: the highest hub position that does not penetrate any feature.
    pub fn enveloping_hub_height(&self, x: f64, radius: f64) -> f64 {
        let mut y = radius;
        if let Some(b) = &self.block {
            let px = x.clamp(b.leading_edge, b.leading_edge + b.length);
            let dx = x - px;
            if dx.abs() < radius {
                y = y.max(b.height + (radius * radius - dx * dx).sqrt());
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d_f64::parry::query;
    use rapier3d_f64::parry::shape::{Ball, Cuboid, HalfSpace};
    use rapier3d_f64::prelude::{Pose, Vector};

    /// parry's ball-cuboid contact is a projection in exact arithmetic: rounding only.
    const PARRY_TOL: f64 = 1e-12;

    fn block() -> StepBlock {
        StepBlock {
            leading_edge: 2.0,
            length: 0.1,
            height: 0.1,
        }
    }

    #[test]
    fn matches_parry_contact_queries() {
        let b = block();
        let terrain = Terrain { block: Some(b) };
        let r = 0.45;
        let cuboid = Cuboid::new(Vector::new(0.5 * b.length, 0.5 * b.height, 1.5));
        let cuboid_pose = Pose::translation(b.leading_edge + 0.5 * b.length, 0.5 * b.height, 0.0);
        let ground = HalfSpace::new(Vector::Y);
        let ball = Ball::new(r);
        for &(x, y) in &[
            (1.7, 0.44),
            (1.8, 0.46),
            (2.0, 0.52),
            (2.05, 0.54),
            (2.3, 0.47),
        ] {
            let (contacts, n) = terrain.contacts([x, y], r).unwrap();
            let hub = Pose::translation(x, y, 0.7);
            let block_contact = query::contact(&cuboid_pose, &cuboid, &hub, &ball, 0.0).unwrap();
            let ground_contact =
                query::contact(&Pose::IDENTITY, &ground, &hub, &ball, 0.0).unwrap();
            let expected: Vec<_> = [ground_contact, block_contact]
                .into_iter()
                .flatten()
                .filter(|c| c.dist < 0.0)
                .collect();
            assert_eq!(n, expected.len(), "at ({x}, {y})");
            for (c, e) in contacts.iter().flatten().zip(&expected) {
                assert!((c.penetration + e.dist).abs() < PARRY_TOL, "at ({x}, {y})");
                assert!((c.normal[0] - e.normal1.x).abs() < PARRY_TOL);
                assert!((c.normal[1] - e.normal1.y).abs() < PARRY_TOL);
            }
        }
    }

    #[test]
    fn enveloping_profile_rises_before_the_block() {
        let b = block();
        let terrain = Terrain { block: Some(b) };
        let r = 0.45;
        let lead = (r * r - (r - b.height).powi(2)).sqrt();
        assert_eq!(
            terrain.enveloping_hub_height(b.leading_edge - lead - 1e-9, r),
            r
        );
        assert!(terrain.enveloping_hub_height(b.leading_edge - 0.5 * lead, r) > r);
        assert_eq!(terrain.enveloping_hub_height(2.05, r), r + b.height);
    }
}
