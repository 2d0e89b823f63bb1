//! The paper's claims, one row each: what it says, what boomdyn computes, whether it holds.

use super::markdown::{m4, MdTable};
use super::studies::Findings;

fn argmax(v: &[(f64, Option<f64>)]) -> Option<f64> {
    v.iter()
        .filter_map(|(l, p)| p.map(|p| (*l, p)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(l, _)| l)
}

fn holds(b: bool) -> &'static str {
    if b {
        "holds"
    } else {
        "does not hold"
    }
}

/// The claims table, from the studies' findings.
pub fn claims(f: &Findings, static_sag_a: f64) -> String {
    let mut t = MdTable::new(&["paper's claim", "boomdyn computes", "verdict", "why"]);
    let s4 = f.speed.iter().find(|(v, _)| *v == 4.0).map(|(_, m)| *m);
    let c4 = f.speed_converged.iter().find(|r| r.0 == 4.0);
    let r4 = f.rapier.iter().find(|r| r.0 == 4.0);
    if let (Some(m), Some(c), Some(r)) = (s4, c4, r4) {
        t.row(vec![
            "model tip peak 0.638 m up at 4 km/h (measured 0.628 m)".into(),
            format!(
                "paper's pulse: {} m (closed form, 1 mode), {} m ({} modes), {} m (FE); rapier \
                 crossing: {} m (1 mode), {} m (FE)",
                m4(m.up.0),
                m4(c.1.up.0),
                super::cases::MANY_MODES,
                m4(c.2.up.0),
                m4(r.1.up.0),
                m4(r.3.up.0)
            ),
            holds((m.up.0 - 0.638).abs() < 0.1 * 0.638).into(),
            format!(
                "the pulse moves the axle at most {} m (over m2 = 25..800 kg the tip peaks at \
                 most {} m), yet crossing a 0.1 m block must lift it about 0.1 m: the rapier \
                 crossing lifts it {} m and brings the tip to the paper's order of magnitude. \
                 The paper's pulse cannot produce its own tip figure",
                m4(f.axle_peak_4kmh),
                m4(f.root_mass.iter().fold(0.0f64, |a, r| a.max(r.1).max(-r.2))),
                m4(r.4)
            ),
        ]);
        let downs: Vec<f64> = f.speed.iter().map(|(_, m)| m.down.0).collect();
        t.row(vec![
            "tip about 0.537 m down at all speeds (measured)".into(),
            format!(
                "pulse, 1 mode: {} m down at 4/6/8 km/h; rapier crossing, FE: {} m; static \
                 self-weight sag {} m",
                downs.iter().map(|d| m4(*d)).collect::<Vec<_>>().join(" / "),
                f.rapier
                    .iter()
                    .map(|r| m4(r.3.down.0))
                    .collect::<Vec<_>>()
                    .join(" / "),
                m4(static_sag_a)
            ),
            "does not hold".into(),
            format!(
                "speed-independent and within {:.1} % of the static sag rho A g L^4/(8EI): the \
                 reported downward value looks like the static deflection, not the dynamic one",
                100.0 * (static_sag_a - 0.537).abs() / static_sag_a
            ),
        ]);
        t.row(vec![
            "the tip returns to equilibrium within about 3-5 s".into(),
            format!(
                "settles within 5 % of its peak after {} s at 4/6/8 km/h (pulse, 1 mode), \
                 {} s (rapier crossing, FE)",
                f.speed
                    .iter()
                    .map(|(_, m)| m.settling.map_or("-".into(), |s| format!("{s:.2}")))
                    .collect::<Vec<_>>()
                    .join(" / "),
                f.rapier
                    .iter()
                    .map(|r| r.3.settling.map_or("-".into(), |s| format!("{s:.2}")))
                    .collect::<Vec<_>>()
                    .join(" / ")
            ),
            holds(
                f.speed
                    .iter()
                    .all(|(_, m)| m.settling.is_some_and(|s| s <= 5.0))
                    && f.rapier
                        .iter()
                        .all(|r| r.3.settling.is_some_and(|s| s <= 5.0)),
            )
            .into(),
            format!(
                "decay rates z w (1/s): axle {:.2}, suspension {:.2}, boom mode 1 {:.2}; the \
                 5 % band is reached once the slowest visible component has decayed",
                f.decay_rates[0], f.decay_rates[1], f.decay_rates[2]
            ),
        ]);
    }
    if f.speed.len() == 3 && f.rapier.len() == 3 {
        let up: Vec<f64> = f.speed.iter().map(|(_, m)| m.up.0).collect();
        let falls = up[0] > up[1] && up[1] > up[2];
        let most_first = (up[0] - up[1]) > (up[1] - up[2]);
        let join = |v: &[f64]| v.iter().map(|u| m4(*u)).collect::<Vec<_>>().join(" / ");
        let rapier_up: Vec<f64> = f.rapier.iter().map(|r| r.3.up.0).collect();
        t.row(vec![
            "amplitude falls as speed rises, most from 4 to 6 km/h".into(),
            format!(
                "pulse, 1 mode: up peaks {} m at 4/6/8 km/h; rapier crossing, FE: {} m",
                join(&up),
                join(&rapier_up)
            ),
            format!(
                "{} for the pulse, {} for the rapier crossing",
                holds(falls && most_first),
                holds(rapier_up[0] > rapier_up[1] && rapier_up[1] > rapier_up[2])
            ),
            format!(
                "the pulse impulse F0 t0 falls with speed ({} N s), so its response does; a \
                 wheel climbing the block faster is thrown higher, so the crossing's response \
                 grows with speed",
                f.pulse_impulses
                    .iter()
                    .map(|i| format!("{i:.0}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ]);
    }
    if !f.length_peaks.is_empty() {
        let best = |rows: &[(f64, Option<f64>, Option<f64>, f64)]| {
            let first: Vec<(f64, Option<f64>)> = rows.iter().map(|r| (r.0, r.1)).collect();
            let second: Vec<(f64, Option<f64>)> = rows.iter().map(|r| (r.0, r.2)).collect();
            (argmax(&first), argmax(&second))
        };
        let show = |l: Option<f64>| l.map_or("-".into(), |l| l.to_string());
        let (a1, a2) = best(&f.length_peaks_one_mode);
        let (b1, b2) = best(&f.length_peaks);
        t.row(vec![
            "first peak largest near L = 5 m, second near 6 m".into(),
            format!(
                "1 mode: first peak largest at L = {} m, second at {} m; {} modes: {} m and {} m \
                 (of 3..9 m)",
                show(a1),
                show(a2),
                super::cases::MANY_MODES,
                show(b1),
                show(b2)
            ),
            holds(a1 == Some(5.0) && a2 == Some(6.0)).into(),
            "the peaks follow how the boom modes (f ~ 1/L^2) sit against the suspension \
             frequency, which is set by the unreported m2"
                .into(),
        ]);
    }
    if f.section.len() == 2 {
        let (ra, rb) = (f.section[0].1, f.section[1].1);
        t.row(vec![
            "type B decays faster than type A".into(),
            format!("decay rate {ra:.3} 1/s (A), {rb:.3} 1/s (B)"),
            holds(rb > ra).into(),
            format!(
                "at equal modal damping ratio each mode decays at z w, and every w scales with \
                 sqrt(EI/(rho A)), larger for B (z w1 = {:.3} vs {:.3} 1/s); the measured rate \
                 is higher than z w1 because higher modes carry the early motion",
                f.section[0].3, f.section[1].3
            ),
        ]);
    }
    t.row(vec![
        "correlation >= 0.917 and max relative error 12.16 % against the test".into(),
        "not computed: the measured records are not public".into(),
        "not checkable".into(),
        "`boomdyn compare --measured FILE` computes both metrics for any record".into(),
    ]);
    format!("## The paper's claims\n\n{}\n", t.render())
}
