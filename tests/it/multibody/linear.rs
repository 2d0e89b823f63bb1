//! The multibody model's road and its exact linear reference (issue 13).
//!
//! Terrain: an ISO 8608 profile's Welch PSD follows `Gd(n0) (n / n0)^-2` octave by octave;
//! the same seed gives the same profile bit for bit; the block's heights; a terrain file's
//! errors name the file, the line, the value and the rule.

use std::path::Path;

use boomdyn::metrics::welch_psd;
use boomdyn::terrain::{
    parse_profile_csv, Iso8608Class, Iso8608Profile, Road, RoadFeature, Side, Track,
};
use boomdyn::InputError;

/// Issue 13's bound on each octave's power of a generated profile against the target.
const PSD_OCTAVE_TOL: f64 = 0.15;

/// Welch segment: 2^13 of the 2^16 samples of a 1 km profile (125 m), so the lowest octave
/// (0.05-0.1 cycles/m) holds 6 bins; 15 half-overlapping segments.
const WELCH_SEGMENT: usize = 1 << 13;

/// The octave bands of the check, cycles/m: 0.05 * 2^k up to 5 (the last one clipped at 5).
fn octaves() -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut lo: f64 = 0.05;
    while lo < 5.0 - 1e-12 {
        out.push((lo, (2.0 * lo).min(5.0)));
        lo *= 2.0;
    }
    out
}

/// Relative error of each octave's power, measured against the integral of the target PSD
/// over the same Welch bins.
fn octave_errors(class: Iso8608Class, seed: u64, track: Track) -> Vec<((f64, f64), f64)> {
    let profile = Iso8608Profile {
        class,
        seed,
        correlated: false,
        length_m: 1000.0,
    };
    let tracks = profile.generate().unwrap();
    let h = &tracks.heights(track)[..profile.samples()];
    let psd = welch_psd(h, profile.spacing_m(), WELCH_SEGMENT).unwrap();
    let df = psd.frequencies[1] - psd.frequencies[0];
    octaves()
        .into_iter()
        .map(|(lo, hi)| {
            let measured = psd.band_power(lo, hi);
            let target: f64 = psd
                .frequencies
                .iter()
                .filter(|f| (lo..hi).contains(*f))
                .map(|&f| class.target_psd_m3(f) * df)
                .sum();
            ((lo, hi), measured / target - 1.0)
        })
        .collect()
}

#[test]
fn iso8608_profile_psd_follows_the_class_in_every_octave() {
    // three classes and seeds in the test; PSD_SEED_SCAN=N widens it to seeds 0..N of class D
    let scan: u64 = std::env::var("PSD_SEED_SCAN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut cases = vec![
        (Iso8608Class::D, 1),
        (Iso8608Class::A, 42),
        (Iso8608Class::F, 7),
    ];
    cases.extend((0..scan).map(|s| (Iso8608Class::D, s)));
    let mut worst = vec![0.0f64; octaves().len()];
    for (class, seed) in cases {
        for track in [Track::Left, Track::Right] {
            for (i, ((lo, hi), err)) in octave_errors(class, seed, track).into_iter().enumerate() {
                worst[i] = worst[i].max(err.abs());
                assert!(
                    err.abs() < PSD_OCTAVE_TOL,
                    "class {class:?} seed {seed} {track:?} octave {lo}-{hi}: {err}"
                );
            }
        }
    }
    for ((lo, hi), w) in octaves().into_iter().zip(&worst) {
        println!(
            "octave {lo:.3}-{hi:.3} cycles/m: worst |error| {:.2} %",
            100.0 * w
        );
    }
}

#[test]
fn iso8608_same_seed_same_profile_bit_for_bit() {
    let p = Iso8608Profile {
        class: Iso8608Class::D,
        seed: 2024,
        correlated: false,
        length_m: 1000.0,
    };
    let a = p.generate().unwrap();
    // generated on another thread: no dependence on the thread that draws it
    let b = std::thread::spawn(move || p.generate().unwrap())
        .join()
        .unwrap();
    for track in [Track::Left, Track::Right] {
        let (ha, hb) = (a.heights(track), b.heights(track));
        assert!(ha.iter().zip(hb).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    let other = Iso8608Profile { seed: 2025, ..p }.generate().unwrap();
    assert_ne!(other.heights(Track::Left), a.heights(Track::Left));
}

#[test]
fn block_heights_under_each_side() {
    for side in [Side::Left, Side::Right, Side::Both] {
        let road = Road::Feature(RoadFeature::paper_block(3.0, side).unwrap());
        for track in [Track::Left, Track::Right] {
            let on = road.height(track, 3.05);
            assert_eq!(on, if side.covers(track) { 0.1 } else { 0.0 });
            assert_eq!(road.height(track, 2.95), 0.0);
            assert_eq!(road.height(track, 3.15), 0.0);
        }
    }
}

fn record_error(text: &str) -> (usize, String) {
    match parse_profile_csv(text, Path::new("road.csv")) {
        Err(InputError::Record {
            file,
            line,
            message,
        }) => {
            assert_eq!(file, Path::new("road.csv"));
            (line, message)
        }
        other => panic!("expected a record error, got {other:?}"),
    }
}

#[test]
fn terrain_file_reads_and_names_its_errors() {
    let ok = "x_m,left_m,right_m\n0,0,0\n1,0.02,-0.01\n\n# a comment\n2, 0.02 ,0\n";
    let tracks = parse_profile_csv(ok, Path::new("road.csv")).unwrap();
    let road = Road::Sampled(tracks);
    assert!((road.height(Track::Left, 0.5) - 0.01).abs() < 1e-15);
    assert_eq!(road.height(Track::Right, 10.0), 0.0);
    assert_eq!(road.height(Track::Left, -1.0), 0.0);

    let (line, msg) = record_error("x,left,right\n0,0,0\n");
    assert_eq!(line, 1);
    assert!(msg.contains("x_m,left_m,right_m"), "{msg}");
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n1,abc,0\n");
    assert_eq!(line, 3);
    assert!(
        msg.contains("left_m") && msg.contains("abc") && msg.contains("number"),
        "{msg}"
    );
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n1,0,inf\n");
    assert_eq!(line, 3);
    assert!(msg.contains("right_m") && msg.contains("finite"), "{msg}");
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n2,0,0\n1.5,0,0\n");
    assert_eq!(line, 4);
    assert!(
        msg.contains("x_m") && msg.contains("1.5") && msg.contains("decrease"),
        "{msg}"
    );
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0\n");
    assert_eq!(line, 2);
    assert!(
        msg.contains("3 fields") || msg.contains("must have 3"),
        "{msg}"
    );
    let (_, msg) = record_error("x_m,left_m,right_m\n");
    assert!(msg.contains("no samples"), "{msg}");
}
