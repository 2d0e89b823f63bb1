//! The rapier crossing's road-equivalent force `F_dyn + k1 y1 + c1 y1'` drives the cascade's
//! axle stage (paper eq. 1-3) so that its `y1` reproduces the axle motion rapier computed: the
//! two models then describe the same axle. The literal tyre force does not.

use boomdyn::chassis::{run_crossing, CrossingConfig};
use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::Excitation;
use boomdyn::model::{load_model, KMH_TO_M_PER_S};

/// rapier steps the body with a first-order (semi-implicit Euler) scheme at 1 ms and the
/// record samples the contact force and the axle rate once per step, while the cascade is
/// exact for a piecewise-linear input: the histories differ by O(w1 dt) = O(0.035) in the
/// steep contact phases, a fraction of which shows in the peak-normalised difference.
const SAME_AXLE_TOLERANCE: f64 = 0.01;

fn max_diff_over_peak(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / peak
}

#[test]
fn road_equivalent_force_reproduces_the_rapier_axle() {
    let model = load_model(None).unwrap();
    for kmh in [4.0, 8.0] {
        let config = CrossingConfig::defaults(&model, crate::support::mps(kmh * KMH_TO_M_PER_S));
        let crossing = run_crossing(&model, &config).unwrap();
        let cascade = Cascade::new(CascadeParameters::from_model(&model, 1).unwrap());
        let steps = crossing.time.len() - 1;
        let respond = |record| {
            cascade
                .respond(
                    &Excitation::Force(record),
                    config.dt,
                    steps,
                    PulseEvaluation::Recursion,
                )
                .unwrap()
                .y1
                .unwrap()
        };
        let equivalent = respond(crossing.front_road_equivalent_record(&model));
        let d = max_diff_over_peak(&equivalent, &crossing.front.axle_y);
        assert!(d < SAME_AXLE_TOLERANCE, "{kmh} km/h: {d}");
        // the literal tyre force sends the axle elsewhere
        let literal = respond(crossing.front_dynamic_record());
        let d = max_diff_over_peak(&literal, &crossing.front.axle_y);
        assert!(d > 10.0 * SAME_AXLE_TOLERANCE, "{kmh} km/h: {d}");
    }
}
