//! The distributed radial-spring tyre: the tyre's radial stiffness spread over springs around
//! the lower half of the undeformed circle (Davis' radial-spring enveloping tyre; Pacejka,
//! *Tire and Vehicle Dynamics*, ch. 10). Beyond the paper, which has no tyre geometry at all.
//!
//! `N` rays leave the hub at the angles `theta_j = -pi/2 + (j + 1/2) pi / N` from straight
//! down (positive forward), unit direction `u_j = (sin theta_j, -cos theta_j)`. Each ray's
//! spring is compressed by the road's intrusion into the undeformed circle along it,
//! `delta_j = max(0, R - t_j)`, `t_j` the distance from the hub to the first terrain point on
//! the ray (ground or block). With a unit stiffness per radian the springs push the hub with
//!
//! `P = sum_j (pi / N) delta_j (-u_j)`   (the vector sum; m, per unit stiffness),
//!
//! the midpoint rule of the continuous distribution `int delta(theta) (-u(theta)) dtheta`.
//!
//! Linear radial springs stiffen as they engage: on flat ground at deflection `d` the rays with
//! `|theta| < theta0`, `cos theta0 = 1 - d / R`, are compressed by `R - (R - d) / cos theta`,
//! and the continuous sum is vertical with magnitude
//!
//! `Phi(d) = 2 R (sin theta0 - theta0 cos theta0)`   (about `(4/3) d sqrt(2 d / R)`),
//!
//! not linear in `d`: no spring density gives the point tyre's stiffness `k` at small
//! deflection. So the magnitude is mapped through the flat-ground law (Davis' *equivalent
//! deflection*): the tyre deflection is `d_eq = Phi^-1(|P|)` and the hub force is
//!
//! `F = max(0, k d_eq + c d_eq') P / |P|`,
//!
//! which on flat ground is exactly the point tyre's `k d + c d'` in the continuous limit (and
//! to `O((pi/N)^2)` with `N` springs: the compressed arc's ends are kinks of the integrand,
//! where the midpoint rule is second order). What the springs change is the enveloping: over
//! the block's edge the corner compresses a few rays a little, where the rigid circle presses
//! one spring by the full penetration. The rate `d_eq'` is a central difference along the
//! hub's velocity over [`RATE_WINDOW_M`] of travel (see there why not the rays' own rates).

use super::terrain::Terrain;

/// Default number of radial springs over the lower half circle: 0.125 degree apart, so the
/// static front contact (`theta0` = 10.8 degrees for the default model) spans 173 springs and
/// the front face of the block, where it first intrudes (about 1 degree of the circle), a
/// handful. The first lobe's peak and impulse move by under 1 % from 1440 to 2880 springs
/// (tests/it/chassis/radial_springs.rs); at 360 the rate of the equivalent deflection still
/// jumps by 15 % from ray to ray near the edge.
pub const DEFAULT_RADIAL_SPRINGS: usize = 1440;

/// Fewest radial springs accepted.
pub const MIN_RADIAL_SPRINGS: usize = 8;

/// The radial-spring geometry of one tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialSprings {
    /// Number of springs over the lower half circle.
    pub count: usize,
}

/// What the springs give for one hub state: the equivalent deflection, its rate and the
/// force's direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialContact {
    /// Equivalent flat-ground deflection `d_eq`, m (> 0).
    pub deflection: f64,
    /// Its rate `d_eq'`, m/s.
    pub deflection_rate: f64,
    /// Unit direction of the springs' push on the hub, `[x, y]`.
    pub normal: [f64; 2],
    /// The raw vector sum `P` (unit stiffness per radian), m, `[x, y]`.
    pub raw: [f64; 2],
}

/// Continuous flat-ground magnitude `Phi` of the springs' sum at contact half-angle `theta0`
/// (rad), per unit stiffness per radian and radius `radius` (m): `2 R (sin t - t cos t)`,
/// summed as a series for small angles (the difference cancels there).
pub fn flat_ground_sum_of_angle(theta0: f64, radius: f64) -> f64 {
    let t = theta0;
    let s = if t < 1e-2 {
        let t2 = t * t;
        t * t2 * (1.0 / 3.0 - t2 * (1.0 / 30.0 - t2 / 840.0))
    } else {
        t.sin() - t * t.cos()
    };
    2.0 * radius * s
}

/// Contact half-angle `theta0` (rad) of a flat-ground deflection `d` (m):
/// `cos theta0 = 1 - d / R`, evaluated as `2 asin(sqrt(d / 2R))`.
pub fn contact_half_angle(deflection: f64, radius: f64) -> f64 {
    2.0 * (0.5 * deflection / radius).clamp(0.0, 1.0).sqrt().asin()
}

/// `Phi(d)`: the continuous springs' flat-ground magnitude at deflection `d` (m).
pub fn flat_ground_sum(deflection: f64, radius: f64) -> f64 {
    flat_ground_sum_of_angle(contact_half_angle(deflection, radius), radius)
}

/// `Phi^-1`: the flat-ground deflection `d_eq` (m) whose continuous sum is `magnitude`, and
/// its half-angle. Newton on `theta0` (where `Phi` is `2 R (sin - t cos)`, increasing on
/// `0..pi`), kept inside a bracket.
pub fn equivalent_deflection(magnitude: f64, radius: f64) -> (f64, f64) {
    if magnitude <= 0.0 {
        return (0.0, 0.0);
    }
    let pi = std::f64::consts::PI;
    let (mut lo, mut hi) = (0.0, pi);
    let mut t = (1.5 * magnitude / radius).cbrt().min(pi);
    for _ in 0..100 {
        let f = flat_ground_sum_of_angle(t, radius) - magnitude;
        if f > 0.0 {
            hi = t;
        } else {
            lo = t;
        }
        let slope = 2.0 * radius * t * t.sin();
        let mut next = if slope > 0.0 { t - f / slope } else { t };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - t).abs() <= 1e-15 * t.max(1e-300) {
            t = next;
            break;
        }
        t = next;
    }
    let d = 2.0 * radius * (0.5 * t).sin().powi(2);
    (d, t)
}

/// The hub reached the terrain: the tyre bottomed out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bottomed;

/// First terrain hit of the ray from `hub` along `u`: its distance, or `None` without a hit.
fn ray_hit(terrain: &Terrain, hub: [f64; 2], u: [f64; 2]) -> Result<Option<f64>, Bottomed> {
    // ground y = 0 (u[1] < 0 on the lower half)
    let mut best: Option<f64> = None;
    if u[1] < 0.0 {
        if hub[1] <= 0.0 {
            return Err(Bottomed);
        }
        best = Some(-hub[1] / u[1]);
    }
    if let Some(b) = &terrain.block {
        // slab intersection with [x0, x1] x [0, h]
        let (x0, x1, h) = (b.leading_edge, b.leading_edge + b.length, b.height);
        let slab = |p: f64, d: f64, lo: f64, hi: f64| -> Option<(f64, f64)> {
            if d == 0.0 {
                (lo..=hi)
                    .contains(&p)
                    .then_some((f64::NEG_INFINITY, f64::INFINITY))
            } else {
                let (a, c) = ((lo - p) / d, (hi - p) / d);
                Some((a.min(c), a.max(c)))
            }
        };
        if let (Some(sx), Some(sy)) = (slab(hub[0], u[0], x0, x1), slab(hub[1], u[1], 0.0, h)) {
            let enter = sx.0.max(sy.0);
            let exit = sx.1.min(sy.1);
            if enter <= exit && exit >= 0.0 {
                if enter < 0.0 {
                    return Err(Bottomed);
                }
                if best.is_none_or(|t| enter < t) {
                    best = Some(enter);
                }
            }
        }
    }
    Ok(best)
}

/// Hub travel either side of the hub over which the equivalent deflection's rate is taken,
/// m. The discrete sum has a kink wherever a ray crosses the block's corner (its compression
/// switches face), and near the edge only a few rays hit the front face, so the sum of the
/// rays' own rates jumps by up to half its value from one ray to the next; over +-1 mm of
/// travel the corner crosses a few rays at the default count and the rate is their mean, while
/// the central difference's truncation (`(1 mm)^2` times the third derivative, over 6) is
/// negligible on the centimetre scale over which the deflection changes.
pub const RATE_WINDOW_M: f64 = 1e-3;

impl RadialSprings {
    /// Angle (rad from straight down, forward positive) of spring `j`.
    pub fn angle(&self, j: usize) -> f64 {
        let pi = std::f64::consts::PI;
        -0.5 * pi + (j as f64 + 0.5) * pi / self.count as f64
    }

    /// The raw vector sum `P` (m; unit stiffness per radian) for a circle of `radius` at
    /// `hub` (`[x, y]`). Only the rays that can reach a feature within `R` are cast: the
    /// ground's within `acos(y / R)` of straight down, the block's within the angles of its
    /// corners (when it is within `R`); the others cannot be compressed.
    pub fn raw_sum(
        &self,
        terrain: &Terrain,
        hub: [f64; 2],
        radius: f64,
    ) -> Result<[f64; 2], Bottomed> {
        let pi = std::f64::consts::PI;
        let w = pi / self.count as f64;
        // index range of rays within the angles lo..hi, widened by one ray
        let range = |lo: f64, hi: f64| -> (usize, usize) {
            let to_index = |a: f64| (a + 0.5 * pi) / w - 0.5;
            let first = to_index(lo).floor().max(0.0) as usize;
            let last = (to_index(hi).ceil() + 1.0).clamp(0.0, self.count as f64) as usize;
            (first, last)
        };
        let mut ranges: [(usize, usize); 2] = [(0, 0); 2];
        if hub[1] <= 0.0 {
            return Err(Bottomed);
        }
        if hub[1] < radius {
            let a = (hub[1] / radius).acos();
            ranges[0] = range(-a, a);
        }
        if let Some(b) = &terrain.block {
            let (x0, x1, h) = (b.leading_edge, b.leading_edge + b.length, b.height);
            let px = hub[0].clamp(x0, x1);
            let py = hub[1].clamp(0.0, h);
            if (hub[0] - px).hypot(hub[1] - py) < radius {
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for (cx, cy) in [(x0, 0.0), (x0, h), (x1, h), (x1, 0.0)] {
                    let a = (cx - hub[0]).atan2(hub[1] - cy);
                    lo = lo.min(a);
                    hi = hi.max(a);
                }
                ranges[1] = range(lo, hi);
            }
        }
        // merge the two ranges so that no ray is counted twice
        let (a, b) = (ranges[0], ranges[1]);
        let merged: [(usize, usize); 2] = if a.0 >= a.1 {
            [b, (0, 0)]
        } else if b.0 >= b.1 {
            [a, (0, 0)]
        } else if a.1 < b.0 || b.1 < a.0 {
            [a, b]
        } else {
            [(a.0.min(b.0), a.1.max(b.1)), (0, 0)]
        };
        let mut p = [0.0; 2];
        for (first, last) in merged {
            for j in first..last {
                let (s, c) = self.angle(j).sin_cos();
                let u = [s, -c];
                if let Some(t) = ray_hit(terrain, hub, u)? {
                    let delta = radius - t;
                    if delta > 0.0 {
                        // the spring pushes the hub back along -u
                        p[0] -= w * delta * u[0];
                        p[1] -= w * delta * u[1];
                    }
                }
            }
        }
        Ok(p)
    }

    /// The equivalent deflection `d_eq` (m) at `hub`, the unit direction of the push and the
    /// raw sum `P`.
    pub fn deflection(
        &self,
        terrain: &Terrain,
        hub: [f64; 2],
        radius: f64,
    ) -> Result<(f64, [f64; 2], [f64; 2]), Bottomed> {
        let p = self.raw_sum(terrain, hub, radius)?;
        let magnitude = p[0].hypot(p[1]);
        if magnitude <= 0.0 {
            return Ok((0.0, [0.0, 1.0], p));
        }
        let (d, _) = equivalent_deflection(magnitude, radius);
        Ok((d, [p[0] / magnitude, p[1] / magnitude], p))
    }

    /// Static deflection (m) on flat ground of a tyre of `stiffness` (N/m) and `radius` under
    /// `load` (N): the hub height at which the springs' `k d_eq` carries it (bisection). It
    /// differs from the point tyre's `load / k` by the discretisation error only.
    pub fn static_deflection(&self, load: f64, stiffness: f64, radius: f64) -> f64 {
        let flat = Terrain { block: None };
        let carried = |d: f64| {
            self.deflection(&flat, [0.0, radius - d], radius)
                .map_or(0.0, |(d_eq, n, _)| stiffness * d_eq * n[1])
        };
        let (mut lo, mut hi) = (0.0, radius);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if carried(mid) < load {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * radius {
                break;
            }
        }
        0.5 * (lo + hi)
    }

    /// The equivalent deflection, its rate (central difference over [`RATE_WINDOW_M`] of
    /// travel along `v`) and the direction, or `None` out of contact.
    pub fn contact(
        &self,
        terrain: &Terrain,
        hub: [f64; 2],
        v: [f64; 2],
        radius: f64,
    ) -> Result<Option<RadialContact>, Bottomed> {
        let (d, n, p) = self.deflection(terrain, hub, radius)?;
        if d <= 0.0 {
            return Ok(None);
        }
        let speed = v[0].hypot(v[1]);
        let deflection_rate = if speed > 0.0 {
            let tau = RATE_WINDOW_M / speed;
            let at = |s: f64| {
                self.deflection(terrain, [hub[0] + s * v[0], hub[1] + s * v[1]], radius)
                    .map(|(d, _, _)| d)
            };
            (at(tau)? - at(-tau)?) / (2.0 * tau)
        } else {
            0.0
        };
        Ok(Some(RadialContact {
            deflection: d,
            deflection_rate,
            normal: n,
            raw: p,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Newton on a smooth monotone function: rounding only.
    const INVERSE_TOL: f64 = 1e-13;

    #[test]
    fn equivalent_deflection_inverts_the_flat_ground_sum() {
        let r = 0.45;
        for d in [1e-9, 1e-6, 1e-4, 8e-3, 0.05, 0.2, 0.44] {
            let (back, _) = equivalent_deflection(flat_ground_sum(d, r), r);
            assert!((back - d).abs() <= INVERSE_TOL * d.max(1e-3), "{d}: {back}");
        }
    }

    #[test]
    fn series_and_closed_form_agree_at_the_switch() {
        let (a, b) = (
            flat_ground_sum_of_angle(1e-2 - 1e-12, 1.0),
            flat_ground_sum_of_angle(1e-2 + 1e-12, 1.0),
        );
        assert!((a - b).abs() < 1e-9 * a, "{a} {b}");
    }
}
