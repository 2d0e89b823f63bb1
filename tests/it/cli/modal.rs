//! `boomdyn run --solver modal`: the modal fast path agrees with the Newmark FE run on the
//! default model (the tip's extrema), and refuses the coupled model (exit 2).

use std::process::Command;

fn boomdyn() -> Command {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
}

/// Modal (exact per mode, retained modes + static correction) vs Newmark at dt = 1 ms on
/// 40 elements: Newmark's period error `(w dt)^2 / 12` over a few cycles of modes 1-2 and
/// the truncation leave differences of order 1e-5 of the peak; 1e-3 bounds them and still
/// catches a wrong scaling or sign (percent level).
const MODAL_VS_NEWMARK: f64 = 1e-3;

fn tip_extrema(solver: &str) -> (f64, f64) {
    let out = boomdyn()
        .args([
            "run",
            "--method",
            "fe",
            "--solver",
            solver,
            "--format",
            "json",
            "--duration",
            "2",
        ])
        .output()
        .unwrap();
    let v = crate::support::success_json(&out);
    let tip = &v["methods"]["fe"]["tip_rel"];
    (tip["max"].as_f64().unwrap(), tip["min"].as_f64().unwrap())
}

#[test]
fn modal_solver_matches_newmark() {
    let (nmax, nmin) = tip_extrema("newmark");
    let (mmax, mmin) = tip_extrema("modal");
    let scale = nmax.abs().max(nmin.abs());
    assert!(scale > 0.0);
    for (a, b) in [(nmax, mmax), (nmin, mmin)] {
        assert!((a - b).abs() <= MODAL_VS_NEWMARK * scale, "{a} vs {b}");
    }
}

#[test]
fn modal_solver_refuses_the_coupled_model() {
    let out = boomdyn()
        .args([
            "run",
            "--method",
            "fe",
            "--solver",
            "modal",
            "--coupling",
            "coupled",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--solver"));
}
