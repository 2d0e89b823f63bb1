//! Nozzles touching the ground: reported as events, never silently clamped.
//!
//! A nozzle at height `h <= 0` (rest height plus displacement) has hit the ground. The event
//! names the nozzle, when it started and ended (sample times) and the lowest height reached.
//! The deposit grid lays such a nozzle's spray in the cell under it (the `h -> 0+` limit of
//! `f(u/h)/h`, which conserves the flow); the event says so in the summary's warnings.

use serde::Serialize;

/// One contact episode of one nozzle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroundContact {
    /// The nozzle's lateral position, m.
    pub nozzle_y_m: f64,
    /// First sample at or below the ground, s.
    pub from_s: f64,
    /// Last sample at or below the ground, s.
    pub to_s: f64,
    /// Lowest height reached, m (<= 0).
    pub lowest_height_m: f64,
}

/// Every contact episode in the histories: nozzle n's height is
/// `rest_height_m + displacement_m[n][k]` at `time_s[k]`.
pub fn find_ground_contacts(
    lateral_positions_m: &[f64],
    time_s: &[f64],
    displacement_m: &[Vec<f64>],
    rest_height_m: f64,
) -> Vec<GroundContact> {
    let mut events = Vec::new();
    for (&y, d) in lateral_positions_m.iter().zip(displacement_m) {
        let mut open: Option<GroundContact> = None;
        for (&t, &dk) in time_s.iter().zip(d) {
            let h = rest_height_m + dk;
            if h <= 0.0 {
                let e = open.get_or_insert(GroundContact {
                    nozzle_y_m: y,
                    from_s: t,
                    to_s: t,
                    lowest_height_m: h,
                });
                e.to_s = t;
                e.lowest_height_m = e.lowest_height_m.min(h);
            } else if let Some(e) = open.take() {
                events.push(e);
            }
        }
        events.extend(open);
    }
    events
}

#[cfg(test)]
mod tests {
    #[test]
    fn episodes_are_found() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let d = vec![vec![0.0, -0.6, -0.7, 0.0, -0.5], vec![0.0; 5]];
        let e = super::find_ground_contacts(&[0.0, 0.5], &t, &d, 0.5);
        assert_eq!(e.len(), 2);
        assert_eq!((e[0].from_s, e[0].to_s), (1.0, 2.0));
        assert!((e[0].lowest_height_m + 0.2).abs() < 1e-15);
        assert_eq!((e[1].from_s, e[1].to_s), (4.0, 4.0));
    }
}
