//! One axle's sampled histories during a crossing: the vertical tyre force, its dynamic part
//! `F - F_static` (the paper's eq. (1) input `F(t)`), the forward tyre force and the hub height.

/// Force and displacement histories of one axle, sampled at the crossing's times. SI.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleHistory {
    /// Static load (both tyres), N.
    pub static_load: f64,
    /// Vertical tyre force (both tyres), N.
    pub force_total: Vec<f64>,
    /// `force_total - static_load`, N.
    pub force_dynamic: Vec<f64>,
    /// Forward (x) tyre force (both tyres), N: negative while climbing.
    pub force_longitudinal: Vec<f64>,
    /// Mean hub height above its static height, m.
    pub axle_y: Vec<f64>,
}

impl AxleHistory {
    pub(super) fn new(static_load: f64, capacity: usize) -> Self {
        Self {
            static_load,
            force_total: Vec::with_capacity(capacity),
            force_dynamic: Vec::with_capacity(capacity),
            force_longitudinal: Vec::with_capacity(capacity),
            axle_y: Vec::with_capacity(capacity),
        }
    }

    pub(super) fn push(&mut self, force: [f64; 2], y: f64) {
        self.force_total.push(force[1]);
        self.force_dynamic.push(force[1] - self.static_load);
        self.force_longitudinal.push(force[0]);
        self.axle_y.push(y);
    }
}
