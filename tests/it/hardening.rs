//! Hardening (issue 11), library level: no panic on a valid but degenerate result, bounded
//! input sizes, no silent wrong answer, exact messages. Each test names the item of issue 11
//! it covers; the command-line tests of the same items come with the restructured CLI.
//!
//! Property tests (proptest) throw arbitrary bytes at the model-file parser and the CSV
//! record parser: they must return a value or an error, never panic, and the memory they
//! keep is bounded by the input's length.

use std::io::Write as _;
use std::path::Path;

use boomdyn::closed_form::{Cascade, CascadeParameters, CascadeResponse};
use boomdyn::error::InputError;
use boomdyn::excitation::{PiecewiseLinear, RecordError, RecordStart, RectangularPulse};
use boomdyn::metrics::{self, find_peaks, response_agreement, upward_zero_crossings};
use boomdyn::model::{load_model, parse_model, Model, DEFAULT_MODEL_TOML};
use boomdyn::output::{write_number, Table, MAX_NUMBER_CHARS};
use proptest::prelude::*;

/// Output step of the closed-form runs here, s (the model's default).
const DT_S: f64 = 1e-3;
/// Steps of the closed-form runs here (5 s, the model's default duration).
const STEPS: usize = 5000;

fn model() -> Model {
    load_model(None).unwrap()
}

fn pulse_response(model: &Model, amplitude_n: f64) -> CascadeResponse {
    let cascade = Cascade::new(CascadeParameters::from_model(model, 1).unwrap());
    let pulse = RectangularPulse {
        amplitude: amplitude_n,
        duration: model.pulse_duration_at(model.default_speed),
    };
    cascade
        .respond(
            &boomdyn::excitation::Excitation::Pulse(pulse),
            DT_S,
            STEPS,
            boomdyn::closed_form::PulseEvaluation::Recursion,
        )
        .unwrap()
}

fn write_temp(dir: &Path, name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::File::create(&p).unwrap().write_all(bytes).unwrap();
    p
}

// ---- item 1: a constant response is a valid result -------------------------------------

#[test]
fn item1_agreement_of_a_zero_response_is_undefined_not_a_panic() {
    // `--pulse-force 0`: both responses are identically zero
    let zero = pulse_response(&model(), 0.0);
    assert!(zero.tip_abs.iter().all(|&v| v == 0.0));
    let a = response_agreement(&zero.tip_abs, &zero.tip_abs).unwrap();
    assert_eq!(a.correlation, None);
    assert_eq!(a.max_abs_diff_over_peak, None);
    assert_eq!(a.peak_rel_error, None);
    let json = serde_json::to_value(a).unwrap();
    assert!(
        json["correlation"].is_null() && json["peak_rel_error"].is_null(),
        "{json}"
    );
    // the strict form (both known to vary) still gives numbers for a real response
    let live = pulse_response(&model(), 4800.0);
    let a = response_agreement(&live.tip_abs, &live.tip_abs).unwrap();
    assert_eq!(a.correlation, Some(1.0));
    assert_eq!(a.max_abs_diff_over_peak, Some(0.0));
}

// ---- item 3: CSV numbers in the shortest round-trip form -------------------------------

#[test]
fn item3_csv_numbers_are_short_and_read_back_exactly() {
    let values = vec![
        1e-170,
        -2.5e-300,
        5e-324,
        f64::MAX,
        6.02214076e23,
        0.1,
        4800.0,
        -0.0,
        0.0,
        1.2345678901234567e-5,
        9.999999999999998e15,
    ];
    let mut table = Table::new();
    table.push("x", values.clone());
    let mut bytes = Vec::new();
    table.write_csv(&mut bytes).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    let cells: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(cells[0], "1e-170");
    assert_eq!(
        cells[6], "4800",
        "ordinary values keep their positional text"
    );
    assert_eq!(cells[5], "0.1");
    for (cell, v) in cells.iter().zip(&values) {
        assert!(cell.len() <= MAX_NUMBER_CHARS, "{cell}");
        assert_eq!(
            cell.parse::<f64>().unwrap().to_bits(),
            v.to_bits(),
            "{cell}"
        );
    }
}

proptest! {
    #[test]
    fn item3_every_finite_number_round_trips_within_the_cell_limit(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        prop_assume!(x.is_finite());
        let mut s = String::new();
        write_number(x, &mut s);
        prop_assert!(s.len() <= MAX_NUMBER_CHARS, "{}", s);
        prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), bits);
    }
}

// ---- item 4: a record outside the simulated window -------------------------------------

#[test]
fn item4_a_record_after_the_window_is_detected_and_can_be_shifted() {
    let dir = tempfile::tempdir().unwrap();
    // logger timestamps: a 0.1 s, 4800 N bump starting at t = 1000 s
    let csv = "t,force\n1000,0\n1000,4800\n1000.1,4800\n1000.1,0\n1005,0\n";
    let path = write_temp(dir.path(), "logger.csv", csv.as_bytes());
    let record = PiecewiseLinear::read_csv(&path, "force").unwrap();
    let window_end = STEPS as f64 * DT_S;
    let e = record.check_overlap(window_end).unwrap_err();
    assert!(
        matches!(e, RecordError::OutsideWindow { first_time, window_end: w }
            if first_time == 1000.0 && w == window_end),
        "{e}"
    );
    assert!(e.to_string().contains("t = 1000 s"), "{e}");
    // as is, the response is all zero (what the user silently got)
    let cascade = Cascade::new(CascadeParameters::from_model(&model(), 1).unwrap());
    let respond = |r: &PiecewiseLinear| {
        cascade
            .respond(
                &boomdyn::excitation::Excitation::Force(r.clone()),
                DT_S,
                STEPS,
                boomdyn::closed_form::PulseEvaluation::Recursion,
            )
            .unwrap()
    };
    assert!(respond(&record).tip_abs.iter().all(|&v| v == 0.0));
    let shifted = record.with_start(RecordStart::Zero).unwrap();
    assert_eq!(shifted.times()[0], 0.0);
    assert!(shifted.check_overlap(window_end).is_ok());
    let tip = respond(&shifted).tip_abs;
    assert!(
        tip.iter().any(|&v| v.abs() > 1e-3),
        "the shifted bump moves the tip"
    );
}

// ---- item 7b: the dominant period does not depend on the sign of the input ----------------

fn median(mut d: Vec<f64>) -> f64 {
    d.sort_by(f64::total_cmp);
    let n = d.len();
    if n % 2 == 1 {
        d[n / 2]
    } else {
        0.5 * (d[n / 2 - 1] + d[n / 2])
    }
}

#[test]
fn item7b_dominant_period_is_the_same_for_a_pulse_and_its_negative() {
    let m = model();
    let up = pulse_response(&m, 4800.0);
    let down = pulse_response(&m, -4800.0);
    // a linear system: the negated pulse gives the exactly negated response
    assert!(up.tip_abs.iter().zip(&down.tip_abs).all(|(a, b)| *a == -*b));
    let p_up = metrics::dominant_period(&up.time, &up.tip_abs).unwrap();
    let p_down = metrics::dominant_period(&down.time, &down.tip_abs).unwrap();
    assert_eq!(p_up, p_down);
    // what upward crossings alone gave: two different periods for the same motion
    let upward_only = |x: &[f64]| {
        let z = upward_zero_crossings(&up.time, x);
        median(z.windows(2).map(|w| w[1] - w[0]).collect())
    };
    let (old_up, old_down) = (upward_only(&up.tip_abs), upward_only(&down.tip_abs));
    println!("upward only: {old_up} s / {old_down} s; pooled: {p_up} s");
    assert_ne!(old_up, old_down, "this case did depend on the sign");
}

// ---- item 10: messages and line numbers ------------------------------------------------

#[test]
fn item10_a_misspelt_assumption_key_names_the_allowed_keys() {
    let text = DEFAULT_MODEL_TOML.replacen("assumed = \"not reported by", "asumed = \"x", 1);
    assert_ne!(text, DEFAULT_MODEL_TOML);
    let e = parse_model(&text, "m.toml").unwrap_err().to_string();
    assert!(!e.contains("untagged enum"), "{e}");
    assert!(e.contains("unknown field `asumed`"), "{e}");
    assert!(e.contains("`value`") && e.contains("`assumed`"), "{e}");
    assert!(
        e.contains("fixed_end_mass_kg") || e.contains("line 17"),
        "{e}"
    );
}

#[test]
fn item10_an_extra_key_in_an_assumption_is_refused() {
    let text = DEFAULT_MODEL_TOML.replacen(
        "{ value = 100.0, assumed",
        "{ value = 100.0, unit = \"kg\", assumed",
        1,
    );
    assert_ne!(text, DEFAULT_MODEL_TOML);
    let e = parse_model(&text, "m.toml").unwrap_err().to_string();
    assert!(e.contains("unknown field `unit`"), "{e}");
}

#[test]
fn item10_record_line_numbers_with_crlf_and_blank_lines() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text, line) in [
        ("crlf.csv", "t,force\r\n0,1\r\n0.5,1\r\n1,bad\r\n", 4),
        ("blank.csv", "t,force\n\n0,1\n\n0.5,1\n1,bad\n", 6),
        (
            "both.csv",
            "t,force\r\n\r\n0,1\r\n\r\n0.5,1\r\n1,bad\r\n",
            6,
        ),
        ("order.csv", "t,force\r\n\r\n0,1\r\n\r\n2,1\r\n1,1\r\n", 6),
    ] {
        let p = write_temp(dir.path(), name, text.as_bytes());
        let e = PiecewiseLinear::read_csv(&p, "force")
            .unwrap_err()
            .to_string();
        assert!(e.contains(&format!("{name}, line {line}:")), "{name}: {e}");
    }
}

// ---- item 11: peak finding is linear ---------------------------------------------------

/// The prominence by the definition, walking sample by sample (quadratic at worst): the old
/// algorithm, kept here as the reference.
fn prominence_by_walking(x: &[f64], index: usize) -> f64 {
    let v = x[index];
    let (mut first, mut last) = (index, index);
    while first > 0 && x[first - 1] == v {
        first -= 1;
    }
    while last + 1 < x.len() && x[last + 1] == v {
        last += 1;
    }
    let left = x[..first]
        .iter()
        .rev()
        .take_while(|&&y| y <= v)
        .fold(v, |m, &y| m.min(y));
    let right = x[last + 1..]
        .iter()
        .take_while(|&&y| y <= v)
        .fold(v, |m, &y| m.min(y));
    v - left.max(right)
}

proptest! {
    #[test]
    fn item11_peaks_match_the_walk_on_random_records(
        levels in proptest::collection::vec(0u8..6, 3..300),
        trend in -0.1f64..0.1,
    ) {
        let x: Vec<f64> = levels
            .iter()
            .enumerate()
            .map(|(k, &l)| l as f64 + trend * k as f64)
            .collect();
        let t: Vec<f64> = (0..x.len()).map(|k| k as f64).collect();
        for e in find_peaks(&t, &x, f64::NEG_INFINITY) {
            prop_assert_eq!(e.prominence.to_bits(), prominence_by_walking(&x, e.index).to_bits());
        }
    }
}

// ---- item 2: bounded input sizes -------------------------------------------------------

#[test]
fn item2_an_oversized_model_file_is_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("huge.toml");
    // a sparse file: its length is known without writing 1 GiB
    std::fs::File::create(&p).unwrap().set_len(1 << 30).unwrap();
    let e = load_model(Some(&p)).unwrap_err();
    assert!(matches!(e, InputError::TooLarge { .. }), "{e}");
    assert!(e.to_string().contains("67108864 bytes (64 MiB)"), "{e}");
}

#[test]
fn item2_unbounded_streams_are_refused_with_the_limit() {
    let zero = Path::new("/dev/zero");
    if !zero.exists() {
        return;
    }
    let e = load_model(Some(zero)).unwrap_err().to_string();
    assert!(e.contains("64 MiB") && e.contains("model file"), "{e}");
    let e = PiecewiseLinear::read_csv(zero, "force")
        .unwrap_err()
        .to_string();
    assert!(e.contains("256 MiB") && e.contains("record"), "{e}");
}

// ---- property tests over the two parsers -----------------------------------------------

/// Every CSV row takes at least 4 bytes (`a,b` and a newline), so a record keeps at most this
/// many samples per input byte: the memory it keeps grows linearly with the input.
const MAX_SAMPLES_PER_BYTE: f64 = 0.25;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn model_parser_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..2000)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = parse_model(&text, "fuzz.toml");
    }

    #[test]
    fn model_parser_never_panics_on_mutated_model_files(
        cut in 0usize..4000,
        insert in "[\\[\\]{}=,.\"'a-z0-9 \\n#-]{0,40}",
    ) {
        let base = DEFAULT_MODEL_TOML;
        let mut at = cut.min(base.len());
        while !base.is_char_boundary(at) {
            at -= 1;
        }
        let text = format!("{}{}{}", &base[..at], insert, &base[at..]);
        let _ = parse_model(&text, "fuzz.toml");
    }

    #[test]
    fn record_parser_never_panics_and_keeps_linear_memory(
        bytes in proptest::collection::vec(any::<u8>(), 0..2000),
    ) {
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(r) = PiecewiseLinear::parse_csv(&text, Path::new("fuzz.csv"), "force") {
            prop_assert!(r.times().len() as f64 <= MAX_SAMPLES_PER_BYTE * text.len() as f64 + 1.0);
        }
    }

    #[test]
    fn record_parser_never_panics_on_csv_like_text(
        body in "(t,force\r?\n)?([-0-9.e,# \r\n]{0,12}\r?\n){0,60}",
    ) {
        if let Ok(r) = PiecewiseLinear::parse_csv(&body, Path::new("fuzz.csv"), "force") {
            prop_assert!(r.times().len() as f64 <= MAX_SAMPLES_PER_BYTE * body.len() as f64 + 1.0);
        }
    }
}

#[test]
fn deeply_nested_model_text_is_an_error_not_a_stack_overflow() {
    for depth in [1_000usize, 100_000] {
        let text = format!("name = {}", "[".repeat(depth));
        assert!(parse_model(&text, "deep.toml").is_err());
        let text = format!("name = {}", "{ a = ".repeat(depth));
        assert!(parse_model(&text, "deep.toml").is_err());
    }
}

/// Elements of a mesh above the old dense refusal of diffsol (2360 elements at 2 GiB).
const ABOVE_OLD_DENSE_LIMIT_ELEMENTS: usize = 5000;

/// Stored entries per state of the first-order form: bands of 7 in K, C and M, two
/// identities, at most 2 in `b g^T` per boom DOF (two states).
const MAX_ENTRIES_PER_STATE: f64 = 12.5;

#[test]
fn item2_diffsol_at_a_mesh_above_the_old_dense_limit_is_sparse_and_within_budget() {
    use boomdyn::fe::integrate::FirstOrderEquations;
    use boomdyn::fe::integrate::{sparse_reference_bytes, ADAPTIVE_MEMORY_BUDGET_BYTES};
    use boomdyn::fe::one_way_system;
    use boomdyn::fe::DampedBoom;
    use boomdyn::fe::DampingModel;
    use boomdyn::reference::UniformCantilever;
    let boom = DampedBoom::new(
        UniformCantilever::type_a().mesh(ABOVE_OLD_DENSE_LIMIT_ELEMENTS),
        DampingModel::default(),
        0.12,
    )
    .unwrap();
    let system = one_way_system(&boom);
    let parameters = CascadeParameters::from_model(&model(), 1).unwrap();
    let eqn = FirstOrderEquations::new(&system, Some(&parameters)).unwrap();
    let nstates = 2 * system.dofs() + 4;
    // the dense probe diffsol's closure builder needed, 24 n^2 bytes, was over the budget
    assert!(24 * (nstates as u64).pow(2) > ADAPTIVE_MEMORY_BUDGET_BYTES);
    let (jacobian, mass) = eqn.nonzeros();
    let bound = FirstOrderEquations::stored_entries_bound(&system, true);
    assert!(jacobian + mass <= bound, "{jacobian} + {mass} > {bound}");
    let per_state = (jacobian + mass) as f64 / nstates as f64;
    assert!(
        per_state <= MAX_ENTRIES_PER_STATE,
        "{per_state} entries per state"
    );
    // about 50 MB: under a tenth of the budget, which the dense probe exceeded 4.5 times
    let needed = sparse_reference_bytes(nstates, bound);
    assert!(needed < ADAPTIVE_MEMORY_BUDGET_BYTES / 10, "{needed} bytes");
}
