//! The sprayer's forward speed `v` (m/s), validated once where it enters (the model file, a
//! request, a sweep case): a [`ForwardSpeed`] cannot hold a value that is not finite and > 0,
//! so the layers below it (the pulse duration `t0 = L_block / v` of the paper's eq. (4), the
//! rapier crossing, the multibody road read at `x + v t`) never check it again.

use serde::Serialize;

use crate::error::InputError;

use super::KMH_TO_M_PER_S;

/// Forward speed, m/s; finite and > 0 by construction.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Serialize)]
#[serde(transparent)]
pub struct ForwardSpeed(f64);

/// The rule a speed must satisfy, as the error states it.
pub const SPEED_RULE: &str = "speed must be a finite number > 0 km/h";

impl ForwardSpeed {
    /// A speed given in m/s; `source` and `field` name where it came from in the error.
    pub fn from_m_per_s(source: &str, field: &str, m_per_s: f64) -> Result<Self, InputError> {
        if m_per_s.is_finite() && m_per_s > 0.0 {
            Ok(Self(m_per_s))
        } else {
            Err(InputError::invalid(
                source,
                field,
                m_per_s / KMH_TO_M_PER_S,
                SPEED_RULE,
            ))
        }
    }

    /// A speed given in km/h (the unit of the command line and the model file).
    pub fn from_km_h(source: &str, field: &str, km_h: f64) -> Result<Self, InputError> {
        if km_h.is_finite() && km_h > 0.0 {
            Self::from_m_per_s(source, field, km_h * KMH_TO_M_PER_S)
        } else {
            Err(InputError::invalid(source, field, km_h, SPEED_RULE))
        }
    }

    /// The speed in m/s.
    pub fn m_per_s(self) -> f64 {
        self.0
    }

    /// The speed in km/h.
    pub fn km_h(self) -> f64 {
        self.0 / KMH_TO_M_PER_S
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_finite_and_positive() {
        for v in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let e = ForwardSpeed::from_km_h("request", "speed", v).unwrap_err();
            assert!(e.to_string().contains(SPEED_RULE), "{e}");
            assert!(ForwardSpeed::from_m_per_s("request", "speed", v).is_err());
        }
        // 1e308 km/h is finite but its m/s value is not representable exactly: still finite
        assert!(ForwardSpeed::from_km_h("request", "speed", 1e308).is_ok());
    }

    #[test]
    fn converts_units() {
        let v = ForwardSpeed::from_km_h("request", "speed", 7.2).unwrap();
        assert!((v.m_per_s() - 2.0).abs() < 1e-15);
        assert!((v.km_h() - 7.2).abs() < 1e-14);
    }
}
