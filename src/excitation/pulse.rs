//! The seed paper's rectangular force pulse, eq. (7): `F(t) = F0 [H(t) - H(t - t0)]`.
//!
//! `F0` is the axle force of the paper's multibody run at the given speed and
//! `t0 = obstacle_length / speed` the time the front wheels take to cross the obstacle.

use serde::Serialize;

/// A rectangular pulse of amplitude `amplitude` (N) from t = 0 to t = `duration` (s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RectangularPulse {
    /// F0, N.
    pub amplitude: f64,
    /// t0, s.
    pub duration: f64,
}

impl RectangularPulse {
    /// F(t), N: `F0` for `0 <= t < t0`, zero elsewhere.
    pub fn value(&self, t: f64) -> f64 {
        if (0.0..self.duration).contains(&t) {
            self.amplitude
        } else {
            0.0
        }
    }

    /// The pulse as a piecewise-linear record with jumps at 0 and t0, held at zero until `end`.
    pub fn to_record(&self, end: f64) -> super::PiecewiseLinear {
        let mut t = vec![0.0, 0.0, self.duration, self.duration];
        let mut v = vec![0.0, self.amplitude, self.amplitude, 0.0];
        if end > self.duration {
            t.push(end);
            v.push(0.0);
        }
        super::PiecewiseLinear::new(t, v).expect("a pulse is a valid record")
    }
}
