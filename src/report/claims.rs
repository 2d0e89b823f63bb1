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
    let y4 = f.paper_y0.iter().find(|r| r.0 == 4.0);
    let join = |v: &[f64]| v.iter().map(|u| m4(*u)).collect::<Vec<_>>().join(" / ");
    if let (Some(m), Some(c), Some(r), Some(y)) = (s4, c4, r4, y4) {
        let near = |x: f64| (x - 0.638).abs() < 0.1 * 0.638;
        t.row(vec![
            "model tip peak 0.638 m up at 4 km/h (measured 0.628 m)".into(),
            format!(
                "eq. (7) pulse: {} m (closed form, 1 mode), {} m ({} modes), {} m (FE); eq. (6) \
                 pulse + Y0: {} m (1 mode), {} m ({} modes); rapier crossing: {} m (1 mode), {} m \
                 (FE)",
                m4(m.up.0),
                m4(c.1.up.0),
                super::cases::MANY_MODES,
                m4(c.2.up.0),
                m4(y.1.up.0),
                m4(y.2.up.0),
                super::cases::MANY_MODES,
                m4(r.1.up.0),
                m4(r.3.up.0)
            ),
            format!(
                "{} for eq. (7), {} for eq. (6)",
                holds(near(m.up.0)),
                holds(near(y.1.up.0))
            ),
            format!(
                "eq. (7)'s pulse alone moves the axle at most {} m (over m2 = 25..800 kg the tip \
                 peaks at most {} m); the paper's eq. (6) adds the block's own 0.1 m to the axle \
                 for t0 (axle up to {} m) and its steps drive the suspension, which brings the \
                 tip to {} m (1 mode); the rapier crossing lifts the axle {} m. Neither reading \
                 of the paper's equations gives its 0.638 m with the reported parameters and \
                 the assumed m2",
                m4(f.axle_peak_4kmh),
                m4(f.root_mass.iter().fold(0.0f64, |a, r| a.max(r.1).max(-r.2))),
                m4(y.3),
                m4(y.1.up.0),
                m4(r.4)
            ),
        ]);
        let downs: Vec<f64> = f.speed.iter().map(|(_, m)| m.down.0).collect();
        let y_downs: Vec<f64> = f.paper_y0.iter().map(|r| r.1.down.0).collect();
        let r_downs: Vec<f64> = f.rapier.iter().map(|r| r.3.down.0).collect();
        t.row(vec![
            "tip about 0.537 m down at all speeds (measured)".into(),
            format!(
                "at 4/6/8 km/h: eq. (7) pulse, 1 mode: {} m; eq. (6), 1 mode: {} m; rapier \
                 crossing, FE: {} m; static self-weight sag {} m",
                join(&downs),
                join(&y_downs),
                join(&r_downs),
                m4(static_sag_a)
            ),
            "not reproduced".into(),
            format!(
                "no excitation gives a speed-independent 0.537 m down. The static sag rho A g \
                 L^4/(8EI) is within {:.1} % of it: the likely explanation (a hypothesis) is that \
                 the reported downward value includes the static deflection, which a tip \
                 sensor zeroed at rest could not see, so it rests on how the test was \
                 referenced, which the paper does not say",
                100.0 * (static_sag_a - 0.537).abs() / static_sag_a
            ),
        ]);
        let settle = |v: Vec<Option<f64>>| {
            v.iter()
                .map(|s| s.map_or("-".into(), |s| format!("{s:.2}")))
                .collect::<Vec<_>>()
                .join(" / ")
        };
        let all_settle = f
            .speed
            .iter()
            .map(|(_, m)| m.settling)
            .chain(f.paper_y0.iter().map(|r| r.1.settling))
            .chain(f.rapier.iter().map(|r| r.3.settling))
            .all(|s| s.is_some_and(|s| s <= 5.0));
        t.row(vec![
            "the tip returns to equilibrium within about 3-5 s".into(),
            format!(
                "settles within 5 % of its peak after {} s at 4/6/8 km/h (eq. (7) pulse, 1 \
                 mode), {} s (eq. (6), 1 mode), {} s (rapier crossing, FE)",
                settle(f.speed.iter().map(|(_, m)| m.settling).collect()),
                settle(f.paper_y0.iter().map(|r| r.1.settling).collect()),
                settle(f.rapier.iter().map(|r| r.3.settling).collect()),
            ),
            holds(all_settle).into(),
            format!(
                "decay rates z w (1/s): axle {:.2}, suspension {:.2}, boom mode 1 {:.2}; the \
                 5 % band is reached once the slowest visible component has decayed",
                f.decay_rates[0], f.decay_rates[1], f.decay_rates[2]
            ),
        ]);
    }
    if f.speed.len() == 3 && f.rapier.len() == 3 && f.paper_y0.len() == 3 {
        let falls_most_first =
            |u: &[f64]| u[0] > u[1] && u[1] > u[2] && (u[0] - u[1]) > (u[1] - u[2]);
        let up: Vec<f64> = f.speed.iter().map(|(_, m)| m.up.0).collect();
        let y_up: Vec<f64> = f.paper_y0.iter().map(|r| r.1.up.0).collect();
        let rapier_up: Vec<f64> = f.rapier.iter().map(|r| r.3.up.0).collect();
        t.row(vec![
            "amplitude falls as speed rises, most from 4 to 6 km/h".into(),
            format!(
                "up peaks at 4/6/8 km/h: eq. (7) pulse, 1 mode: {} m; eq. (6), 1 mode: {} m; \
                 rapier crossing, FE: {} m",
                join(&up),
                join(&y_up),
                join(&rapier_up)
            ),
            format!(
                "{} for eq. (7), {} for eq. (6), {} for the rapier crossing",
                holds(falls_most_first(&up)),
                holds(falls_most_first(&y_up)),
                holds(falls_most_first(&rapier_up))
            ),
            format!(
                "the pulse impulse F0 t0 falls with speed ({} N s), so eq. (7)'s response does; \
                 eq. (6) adds the block's 0.1 m for a t0 that shortens with speed; a wheel \
                 climbing the block faster is thrown higher, so the crossing's response grows \
                 with speed",
                f.pulse_impulses
                    .iter()
                    .map(|i| format!("{i:.0}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ]);
        let period = |p: Vec<Option<f64>>| p;
        let show = |p: &[Option<f64>]| {
            p.iter()
                .map(|p| p.map_or("-".into(), |p| format!("{p:.3}")))
                .collect::<Vec<_>>()
                .join(" / ")
        };
        let falls = |p: &[Option<f64>]| match p {
            [Some(a), Some(b), Some(c)] => a > b && b > c,
            _ => false,
        };
        let p7 = period(f.speed.iter().map(|(_, m)| m.period).collect());
        let p6 = period(f.paper_y0.iter().map(|r| r.1.period).collect());
        let pr = period(f.rapier.iter().map(|r| r.3.period).collect());
        t.row(vec![
            "the period falls as speed rises".into(),
            format!(
                "dominant tip period at 4/6/8 km/h: eq. (7) pulse, 1 mode: {} s; eq. (6), 1 \
                 mode: {} s; rapier crossing, FE: {} s",
                show(&p7),
                show(&p6),
                show(&pr)
            ),
            format!(
                "{} for eq. (7), {} for eq. (6), {} for the rapier crossing",
                holds(falls(&p7)),
                holds(falls(&p6)),
                holds(falls(&pr))
            ),
            format!(
                "in a linear model the free periods are the natural periods of axle, \
                 suspension and boom, none of which depends on speed; the speed changes only \
                 the input's duration and so the mix of components at the tip. From 4 to 8 km/h \
                 the dominant period changes by {} (eq. (7), eq. (6), rapier): small and of \
                 either sign except where the dominant component switches",
                [&p7, &p6, &pr]
                    .iter()
                    .map(|p| match (p[0], p[2]) {
                        (Some(a), Some(c)) => format!("{:+.1} %", 100.0 * (c - a) / a),
                        _ => "-".into(),
                    })
                    .collect::<Vec<_>>()
                    .join(" / ")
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
    if f.section.len() == 2 && f.section_rate_errors.len() == 2 {
        let (ra, rb) = (f.section[0].1, f.section[1].1);
        let (ea, eb) = (f.section_rate_errors[0], f.section_rate_errors[1]);
        let combined = (ea * ea + eb * eb).sqrt();
        let significant = (rb - ra).abs() > 2.0 * combined;
        let (wa, wb) = (f.section[0].3, f.section[1].3);
        t.row(vec![
            "type B decays faster than type A".into(),
            format!(
                "fitted tip decay rate {ra:.3} +- {ea:.3} 1/s (A), {rb:.3} +- {eb:.3} 1/s (B): B \
                 {:.1} % faster; mode 1 alone z w1 = {wa:.3} vs {wb:.3} 1/s ({:.0} % faster)",
                100.0 * (rb - ra) / ra,
                100.0 * (wb - wa) / wa
            ),
            if rb > ra && significant {
                "holds".into()
            } else if rb > ra {
                "holds by mode, not significant on the fitted tip decay".into()
            } else {
                "does not hold".into()
            },
            format!(
                "at equal modal damping ratio each mode decays at z w and every w scales with \
                 sqrt(EI/(rho A)), larger for B. The metric that decides is the least-squares \
                 decay rate of the tip's extrema: its difference {:.3} 1/s is {} twice the \
                 fits' combined standard error {:.3} 1/s (the extrema scatter about the line \
                 because several modes beat), so it is {}significant; the measured rates exceed \
                 z w1 because higher modes carry the early motion",
                rb - ra,
                if significant { "above" } else { "below" },
                combined,
                if significant { "" } else { "not " }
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
