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
