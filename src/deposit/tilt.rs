//! The fan's tilt with the boom's slope (PHYSICS.md: a second-order refinement, an option).
//!
//! A flat fan hangs perpendicular to the boom: where the boom axis has the slope
//! `dz/dy = d'(y_n)` the fan's axis leans by `alpha_n = atan(d'(y_n))` towards `+y` (a boom
//! rising to the left points its fans to the left). A ray at angle `beta` from the axis, which
//! reaches `u = h tan(beta)` untilted, reaches `u = h tan(alpha + beta)`; the spray between
//! rays is unchanged, so the tilted fan's cumulative at ground offset `u` is
//!
//! `F_alpha(u; h) = F(tan(atan(u / h) - alpha))`,
//!
//! `F` the untilted cumulative in `s = u / h`. The footprint `[lo, hi]` becomes
//! `[tan(atan(lo) + alpha), tan(atan(hi) + alpha)]`, which must stay below the horizon.
//! The slope is the nozzle record's own: central differences of the heights over the nozzle
//! positions, one-sided at the two end nozzles (exact for a rigidly rolled boom).

/// Steepest ray accepted, rad (85 deg): a fan tilted nearer the horizon has no bounded
/// footprint on the grid.
pub const MAX_RAY_ANGLE_RAD: f64 = 85.0 * std::f64::consts::PI / 180.0;

/// The fans' tilt angles `alpha_n = atan(dh/dy)` (rad) from the heights at one instant.
pub fn tilt_angles(positions_m: &[f64], heights_m: &[f64], alpha_rad: &mut [f64]) {
    let n = positions_m.len();
    if n < 2 {
        alpha_rad.iter_mut().for_each(|a| *a = 0.0);
        return;
    }
    for (i, a) in alpha_rad.iter_mut().enumerate() {
        let (l, r) = (i.saturating_sub(1), (i + 1).min(n - 1));
        *a = ((heights_m[r] - heights_m[l]) / (positions_m[r] - positions_m[l])).atan();
    }
}

/// The untilted pattern's argument `s` whose cumulative the tilted fan has at `u / h`.
#[inline]
pub fn untilted_argument(u_over_h: f64, alpha_rad: f64) -> f64 {
    (u_over_h.atan() - alpha_rad).tan()
}

/// The footprint `[lo, hi]` (in `u / h`) of a fan of footprint `support` tilted by `alpha`,
/// or `None` if a ray would reach within 5 deg of the horizon.
pub fn tilted_support(support: (f64, f64), alpha_rad: f64) -> Option<(f64, f64)> {
    let (lo, hi) = (support.0.atan() + alpha_rad, support.1.atan() + alpha_rad);
    (lo > -MAX_RAY_ANGLE_RAD && hi < MAX_RAY_ANGLE_RAD).then(|| (lo.tan(), hi.tan()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn untilted_is_identity_and_axis_moves_by_the_slope() {
        assert_eq!(untilted_argument(0.7, 0.0), 0.7);
        // the tilted axis (s = 0) reaches u / h = tan(alpha)
        let alpha: f64 = 0.1;
        assert!(untilted_argument(alpha.tan(), alpha).abs() < 1e-15);
        let mut a = [0.0; 3];
        tilt_angles(&[-0.5, 0.0, 0.5], &[0.45, 0.5, 0.55], &mut a);
        for v in a {
            assert!((v - 0.1f64.atan()).abs() < 1e-15);
        }
        assert!(tilted_support((-1.4, 1.4), 0.7).is_none());
    }
}
