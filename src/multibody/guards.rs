//! Step guards for the drive: issue 11's rule for every solver (the FE step guard's
//! [`crate::fe::guards::MIN_STEPS_PER_PERIOD`] steps per period), applied to the multibody
//! model. A period or a road feature resolved by fewer than [`MIN_STEPS`] steps gives a
//! warning; by fewer than [`MIN_STABLE_STEPS`] the drive is refused, and so is a step longer
//! than the duration. The step is the inner one, the output step over the substeps.
//!
//! - Each wheel's bounce on its tyre, `f = sqrt(k g / W) / (2 pi)` with `W` the wheel's
//!   static load: the contact's explicit step cannot follow it below [`MIN_STABLE_STEPS`]
//!   (the planar crossing's rule, [`crate::chassis::bounce_guard`]).
//! - The frame's bounce on its suspension with the booms' mass, `f = sqrt(k2 / (m2 + 2 rho A
//!   L)) / (2 pi)` (the paper's suspension stage, eq. (8), with the booms on it).
//! - The booms' first two clamped modes, `w_i = (beta_i L)^2 sqrt(E I / (rho A)) / L^2`
//!   (the paper's cantilever, eq. (9)-(48), with its frequency equation corrected as in
//!   PHYSICS.md), which carry the tip's motion: warned, never refused (the booms'
//!   Newmark step is unconditionally stable; it lengthens their period by about
//!   `(w dt)^2 / 12`).
//! - The road: the distance travelled per step, `v dt`, against the road's shortest feature,
//!   the block's length or the ISO 8608 profile's shortest wavelength
//!   (`1 / N_MAX_CYCLES_PER_M`), by the planar crossing's rule
//!   ([`crate::chassis::road_feature_guard`]). A measured file is not checked: its sample
//!   spacing says nothing of its features.

use super::layout::Layout;
use crate::error::InputError;
use crate::model::ForwardSpeed;

/// Fewest steps per period, or per road feature, for it to count as resolved.
pub const MIN_STEPS: f64 = crate::fe::guards::MIN_STEPS_PER_PERIOD;

/// Fewest steps per period of a bounce, or per road feature, below which the drive cannot
/// follow it at all: refused.
pub const MIN_STABLE_STEPS: f64 = crate::chassis::MIN_STABLE_STEPS_PER_BOUNCE;

/// The booms' modes the guard checks (the Rayleigh fit's two, which carry the tip).
const CHECKED_BOOM_MODES: usize = 2;

/// A drive's steps as the guard sees them.
#[derive(Debug, Clone, Copy)]
pub struct GuardedSteps {
    /// Output step, s.
    pub dt_s: f64,
    /// Inner steps per output step.
    pub substeps: usize,
    /// Duration, s.
    pub duration_s: f64,
    /// Forward speed.
    pub speed: ForwardSpeed,
}

/// The road's shortest feature: what it is, and its length along the road, m.
pub type RoadFeatureLength = (&'static str, f64);

/// The guard's warnings for a drive of `layout` on `grid` over a road whose shortest
/// feature is `feature` (`None`: not checked), or the refusal naming parameter `dt` (or
/// `speed` for the road) and the largest (inner) step that would resolve what it cannot.
pub fn step_warnings(
    layout: &Layout,
    grid: GuardedSteps,
    feature: Option<RoadFeatureLength>,
) -> Result<Vec<String>, InputError> {
    let dt_out = grid.dt_s;
    crate::model::check_dt_within_duration(crate::error::REQUEST, "dt", dt_out, grid.duration_s)?;
    let dt = dt_out / grid.substeps as f64;
    let g = layout.gravity_m_s2;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut out = Vec::new();
    for w in &layout.wheels {
        let f = (w.stiffness_n_per_m * g / w.static_load_n).sqrt() / two_pi;
        let what = format!("the {} wheel's bounce on its tyre", w.name);
        out.extend(crate::chassis::bounce_guard(&what, f, dt, dt_out)?);
    }
    let sprung = layout.frame.mass_kg + 2.0 * layout.booms.mass_kg();
    let f = (layout.frame.stiffness_n_per_m / sprung).sqrt() / two_pi;
    out.extend(crate::chassis::bounce_guard(
        "the frame's bounce on its suspension",
        f,
        dt,
        dt_out,
    )?);
    let booms = &layout.booms;
    let modes = crate::closed_form::cantilever_modes(
        &booms.section(),
        booms.length_m,
        CHECKED_BOOM_MODES,
        0.0,
    )
    .expect("the first two cantilever roots converge");
    for mode in modes {
        let (i, f) = (mode.index, mode.frequency_hz());
        let steps = 1.0 / (f * dt);
        if steps < MIN_STEPS {
            let w_dt = two_pi * f * dt;
            out.push(format!(
                "a step of {dt} s gives {steps:.1} steps per period of boom mode {i} \
                 ({f:.3} Hz), fewer than {MIN_STEPS}: Newmark lengthens its period by about \
                 {:.2} %",
                100.0 * w_dt * w_dt / 12.0
            ));
        }
    }
    if let Some((name, length)) = feature {
        out.extend(crate::chassis::road_feature_guard(
            name, length, grid.speed, dt,
        )?);
    }
    Ok(out)
}
