//! The peer agreement check (benches/peers/check_agreement.py) on boomdyn's own tip history:
//! OpenSees, NumPy and boomdyn on `boomdyn::reference::PeerProblem`, both starts, 40
//! elements, every pair within 1e-6 of the peak tip over all 5001 steps.
//!
//! Runs only where `python3 -c "import openseespy, numpy, scipy"` succeeds (skips with a note
//! elsewhere, so CI without the peers stays green); where it runs, a failed agreement fails.

use boomdyn::reference::{PeerProblem, PeerStart};
use std::io::Write;
use std::path::Path;
use std::process::Command;

/// The one mesh run here: the peers take about 1 s each at 40 elements and 10 s at 400.
const ELEMENTS: usize = 40;

fn peers_available() -> bool {
    Command::new("python3")
        .args(["-c", "import openseespy, numpy, scipy"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// boomdyn's tips in examples/peer_tip.rs's JSON-lines format.
fn our_tips_json() -> String {
    let problem = PeerProblem { elements: ELEMENTS };
    let mut out = String::new();
    for start in [PeerStart::FirstStep, PeerStart::TimeZero] {
        let mut stepper = problem
            .stepper_from(start)
            .expect("the peer problem factorises");
        let tip = problem.run_from(&mut stepper, start);
        assert!(tip.iter().all(|x| x.is_finite()));
        let values: Vec<String> = tip.iter().map(|x| format!("{x:?}")).collect();
        out.push_str(&format!(
            "{{\"code\":\"boomdyn\",\"elements\":{ELEMENTS},\"start\":\"{}\",\"tip_m\":[{}]}}\n",
            start.name(),
            values.join(",")
        ));
    }
    out
}

#[test]
fn opensees_numpy_and_boomdyn_agree_on_the_peer_tip() {
    if !peers_available() {
        eprintln!("skipped: python3 with openseespy, numpy and scipy not available");
        return;
    }
    let dir = std::env::temp_dir().join(format!("boomdyn-peers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tips = dir.join("boomdyn_tips.jsonl");
    std::fs::File::create(&tips)
        .unwrap()
        .write_all(our_tips_json().as_bytes())
        .unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/peers/check_agreement.py");
    let out = Command::new("python3")
        .arg(&script)
        .args(["--elements", &ELEMENTS.to_string(), "--repeat", "0"])
        .arg("--boomdyn-tips")
        .arg(&tips)
        .output()
        .expect("python3 runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success() && stdout.contains("agreement met"),
        "check_agreement.py failed ({}):\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}
