//! Helpers shared by the integration tests.

use std::process::Output;

/// Asserts that the binary succeeded (showing its stderr if not) and parses its stdout as JSON.
pub fn success_json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// A test's forward speed in m/s (positive by the test's construction).
pub fn mps(m_per_s: f64) -> boomdyn::model::ForwardSpeed {
    boomdyn::model::ForwardSpeed::from_m_per_s("test", "speed", m_per_s).unwrap()
}
