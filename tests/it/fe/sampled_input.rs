//! `SampledInput::from_record`: a record's jumps that sit on the output grid up to rounding
//! (`|t_r - k dt| <= 1e-9 dt`) are sampled as jumps at `k dt` (left and right limits), and
//! the snap is found by bisection over the record's times. Checked against the definition
//! written out as a linear scan (the former implementation) on a record with jumps on, just
//! inside and just outside the tolerance, and between samples.

use boomdyn::excitation::PiecewiseLinear;
use boomdyn::fe::SampledInput;

/// The definition: the first record time within the tolerance of `k dt`, else `k dt`.
fn snap_by_scan(record: &PiecewiseLinear, dt: f64, k: usize) -> f64 {
    let tk = k as f64 * dt;
    record
        .times()
        .iter()
        .find(|&&r| (r - tk).abs() <= 1e-9 * dt)
        .copied()
        .unwrap_or(tk)
}

#[test]
fn jumps_on_the_grid_are_snapped_as_the_definition_says() {
    let dt = 1e-3;
    // jumps at 3 dt (exact), 5 dt + 0.5e-9 dt (inside the tolerance), 7 dt + 2e-9 dt
    // (outside), 9.5 dt (between samples); values change at each jump
    let times = vec![
        0.0,
        3.0 * dt,
        3.0 * dt,
        5.0 * dt + 0.5e-12,
        5.0 * dt + 0.5e-12,
        7.0 * dt + 2e-12,
        7.0 * dt + 2e-12,
        9.5 * dt,
        9.5 * dt,
        20.0 * dt,
    ];
    let values = vec![1.0, 1.0, 2.0, 2.0, -3.0, -3.0, 4.0, 4.0, 0.5, 0.5];
    let record = PiecewiseLinear::new(times, values).unwrap();
    let steps = 15;
    let sampled = SampledInput::from_record(&record, dt, steps);
    for k in 0..=steps {
        let s = snap_by_scan(&record, dt, k);
        let left = if k == 0 { 0.0 } else { record.value_left(s) };
        assert_eq!(
            sampled.left[k].to_bits(),
            left.to_bits(),
            "left limit at k = {k}"
        );
        assert_eq!(
            sampled.right[k].to_bits(),
            record.value_right(s).to_bits(),
            "right limit at k = {k}"
        );
    }
    // the snapped jumps are jumps in the samples; the one outside the tolerance is not
    assert_eq!((sampled.left[3], sampled.right[3]), (1.0, 2.0));
    assert_eq!((sampled.left[5], sampled.right[5]), (2.0, -3.0));
    assert_eq!(sampled.left[7], sampled.right[7]);
}
