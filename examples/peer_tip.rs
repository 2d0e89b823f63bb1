//! boomdyn's side of the peer agreement check (benches/peers/check_agreement.py): the tip
//! history of [`PeerProblem`] (5000 Newmark steps, average acceleration, banded kernels) and
//! its timings, one JSON object per line:
//! `{"code":"boomdyn","elements":N,"start":"first-step","setup_s":..,"solve_s":..,"tip_m":[..]}`
//! with `tip_m` the tip deflection at steps 0..=5000, m, and the times the best of `--repeat`
//! runs (set-up = assembly + factorisations + initial acceleration; solve = the 5000 steps).
//!
//! `cargo run --release --example peer_tip -- [--start first-step|time-zero] [--repeat R] N...`

use boomdyn::reference::{PeerProblem, PeerStart};
use std::time::Instant;

fn usage() -> ! {
    eprintln!(
        "usage: peer_tip [--start first-step|time-zero] [--repeat R] ELEMENTS...\n\
         (ELEMENTS: positive integers, default 40 400; R >= 1, default 1)"
    );
    std::process::exit(2)
}

fn main() {
    let mut start = PeerStart::FirstStep;
    let mut repeat = 1usize;
    let mut meshes = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--start" => {
                start = match args.next().as_deref() {
                    Some("first-step") => PeerStart::FirstStep,
                    Some("time-zero") => PeerStart::TimeZero,
                    _ => usage(),
                }
            }
            "--repeat" => match args.next().and_then(|r| r.parse().ok()) {
                Some(r) if r >= 1 => repeat = r,
                _ => usage(),
            },
            n => match n.parse::<usize>() {
                Ok(n) if n >= 1 => meshes.push(n),
                _ => usage(),
            },
        }
    }
    if meshes.is_empty() {
        meshes = vec![40, 400];
    }
    for elements in meshes {
        let problem = PeerProblem { elements };
        let (mut setup_s, mut solve_s) = (f64::INFINITY, f64::INFINITY);
        let mut tip = Vec::new();
        for _ in 0..repeat {
            let t0 = Instant::now();
            let mut stepper = match problem.stepper_from(start) {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("peer_tip: {elements} elements: {e}");
                    std::process::exit(1)
                }
            };
            let t1 = Instant::now();
            tip = problem.run_from(&mut stepper, start);
            let t2 = Instant::now();
            setup_s = setup_s.min((t1 - t0).as_secs_f64());
            solve_s = solve_s.min((t2 - t1).as_secs_f64());
        }
        if let Some(bad) = tip.iter().position(|x| !x.is_finite()) {
            eprintln!("peer_tip: {elements} elements: non-finite tip at step {bad}");
            std::process::exit(1)
        }
        let values: Vec<String> = tip.iter().map(|x| format!("{x:?}")).collect();
        println!(
            "{{\"code\":\"boomdyn\",\"elements\":{elements},\"start\":\"{}\",\
             \"setup_s\":{setup_s:?},\"solve_s\":{solve_s:?},\"tip_m\":[{}]}}",
            start.name(),
            values.join(",")
        );
    }
}
