//! The report's multibody section (issue 13): the flexible multibody sprayer (`boomdyn drive`,
//! PHYSICS.md "The flexible multibody model") over the model's block under the left track
//! and under both at the paper's three speeds, the booms two-way against one-way coupled, and
//! a class-D field. Every statement in the text is computed from the runs.

use super::drives::{
    change_phrase, field_start_s, peak_abs, rms_from, DriveCase, Drives, BLOCK_DURATION_S,
    FIELD_CLASS, FIELD_SEED, FIELD_WINDOW_M,
};
use super::markdown::{m4, sci, MdTable};
use super::plot::{LinePlot, Series};
use super::studies::SPEEDS_KMH;
use super::Section;
use crate::error::Error;
use crate::model::Model;
use crate::multibody::{BlockSide, DriveResult, Sample};

/// Speed of the plotted block histories and of the field run, km/h (the middle one).
pub const PLOT_SPEED_KMH: f64 = 6.0;

/// mrad per rad.
const MRAD: f64 = 1e3;

/// Wheel names in the contract's order, as table headers.
const WHEELS: [(&str, &str); 4] = [
    ("front_left", "front left"),
    ("front_right", "front right"),
    ("rear_left", "rear left"),
    ("rear_right", "rear right"),
];

/// An angle in rad as mrad with 2 decimals, a rounded zero without its sign.
fn mrad2(rad: f64) -> String {
    let s = format!("{:.2}", MRAD * rad);
    if s == "-0.00" {
        "0.00".into()
    } else {
        s
    }
}

fn side_name(side: BlockSide) -> &'static str {
    match side {
        BlockSide::Left => "left track",
        BlockSide::Right => "right track",
        BlockSide::Both => "both tracks",
    }
}

fn column(r: &DriveResult, f: impl Fn(&Sample) -> f64) -> Vec<f64> {
    r.samples.iter().map(f).collect()
}

fn times(r: &DriveResult) -> Vec<f64> {
    column(r, |s| s.t)
}

/// Largest |tip| of the left and right tip.
fn tip_peaks(r: &DriveResult) -> [f64; 2] {
    let t = &r.summary.tips;
    [t.left.max.max(-t.left.min), t.right.max.max(-t.right.min)]
}

fn roll_peak(r: &DriveResult) -> f64 {
    r.summary.roll.max.max(-r.summary.roll.min)
}

fn line(label: String, x: Vec<f64>, y: Vec<f64>, dashed: bool, color: usize) -> Series {
    Series {
        label,
        x,
        y,
        dashed,
        color,
    }
}

/// The settings paragraph, from what ran.
fn settings_text(model: &Model, r: &DriveResult) -> String {
    let s = &r.summary;
    let l = &s.layout;
    let roll = match l.frame.roll_stiffness_n_m_per_rad {
        Some(k) => format!(
            "the frame's roll on its spring ({k} N m/rad, {} N m s/rad)",
            l.frame.roll_damping_n_m_s_per_rad
        ),
        None => "the frame's roll locked to the chassis".to_string(),
    };
    format!(
        "Settings: {} tyre contact, {roll}, booms coupled {} unless stated, each boom {} clamped \
         modes of a {}-element Hermite FE cantilever (the modal fast path), output step dt = {} \
         s (rapier and the booms stepped once per output step), {} s per block drive; the block \
         is {} m high and {} m long, its leading face {} m ahead of the front axle at rest. \
         Each case is `boomdyn drive` through its library path (`multibody::run_layout`); \
         e.g. `{}`.",
        s.contact,
        s.coupling,
        l.booms.modes.map_or("all".to_string(), |m| m.to_string()),
        l.booms.elements,
        s.dt_s,
        BLOCK_DURATION_S,
        model.obstacle.height,
        model.obstacle.length,
        crate::multibody::BLOCK_LEADING_EDGE_M,
        DriveCase::block(BlockSide::Left, PLOT_SPEED_KMH).command(model),
    )
}

/// The multibody section: block one-sided vs both-sided, roll, coupling, the field run.
pub fn multibody(model: &Model, drives: &mut Drives) -> Result<Section, Error> {
    let sides = [BlockSide::Left, BlockSide::Both];
    let mut cases = Vec::new();
    for side in sides {
        for v in SPEEDS_KMH {
            cases.push(DriveCase::block(side, v));
            cases.push(DriveCase::block(side, v).one_way());
        }
    }
    let field = DriveCase::field(PLOT_SPEED_KMH);
    cases.push(field);
    cases.push(field.one_way());
    let fe_check = DriveCase::block(BlockSide::Left, PLOT_SPEED_KMH);
    cases.push(fe_check.full_fe());
    let runs = drives.fetch(model, &cases)?;
    let get = |c: DriveCase| runs[cases.iter().position(|x| *x == c).expect("case listed")];

    let mut md = String::from(
        "## Multibody: the block under one track and under both, roll, the field run\n\n\
         The flexible multibody sprayer of `boomdyn drive` (PHYSICS.md, \"The flexible \
         multibody model\"; beyond the paper): the chassis on four tyres (heave, pitch, roll \
         free), the boom frame on its suspension and both FE booms acting on each other. Tip \
         displacements are absolute (`tip_left_abs`, `tip_right_abs`: vertical, from static \
         equilibrium, up positive); roll is the chassis's (positive raises the left side). ",
    );
    md += &settings_text(model, get(DriveCase::block(BlockSide::Left, 4.0)));
    md += "\n\n";

    // modal booms against full FE
    let (modal, full) = (get(fe_check), get(fe_check.full_fe()));
    let diff = |f: fn(&Sample) -> f64| -> Result<String, Error> {
        let a = super::verification::agreement_of(&column(full, f), &column(modal, f))?;
        Ok(a.max_abs_diff_over_peak.map_or("undefined".into(), sci))
    };
    md += &format!(
        "Modal booms against full FE ({} elements per boom) on the block under the left \
         track at {PLOT_SPEED_KMH} km/h: max |difference| / peak {} (left tip), {} (right \
         tip), {} (roll); the modal booms stand for the FE booms below.\n\n",
        full.summary.layout.booms.elements,
        diff(|s| s.tip_abs[0])?,
        diff(|s| s.tip_abs[1])?,
        diff(|s| s.roll)?,
    );

    // block table
    let mut t = MdTable::new(&[
        "block under",
        "speed (km/h)",
        "left tip up / down (m)",
        "right tip up / down (m)",
        "roll max / min (mrad)",
        "frame roll peak (mrad)",
    ]);
    let mut w = MdTable::new(
        &["block under", "speed (km/h)"]
            .into_iter()
            .chain(WHEELS.map(|(_, header)| header))
            .collect::<Vec<_>>(),
    );
    for side in sides {
        for v in SPEEDS_KMH {
            let r = get(DriveCase::block(side, v));
            let s = &r.summary;
            t.row(vec![
                side_name(side).into(),
                format!("{v}"),
                format!("{} / {}", m4(s.tips.left.max), m4(s.tips.left.min)),
                format!("{} / {}", m4(s.tips.right.max), m4(s.tips.right.min)),
                format!("{} / {}", mrad2(s.roll.max), mrad2(s.roll.min)),
                mrad2(peak_abs(r.samples.iter().map(|x| x.frame_roll))),
            ]);
            let mut row = vec![side_name(side).into(), format!("{v}")];
            for (key, _) in WHEELS {
                let wh = &s.wheels[key];
                row.push(format!(
                    "{} / {:.3}",
                    wh.first_lift_off_s
                        .map_or("-".to_string(), |x| format!("{x:.3}")),
                    wh.airborne_s
                ));
            }
            w.row(row);
        }
    }
    // statements: roll and the one-sided against the both-sided tips
    let one: Vec<&DriveResult> = SPEEDS_KMH
        .iter()
        .map(|&v| get(DriveCase::block(BlockSide::Left, v)))
        .collect();
    let both: Vec<&DriveResult> = SPEEDS_KMH
        .iter()
        .map(|&v| get(DriveCase::block(BlockSide::Both, v)))
        .collect();
    let one_roll: Vec<f64> = one.iter().map(|r| roll_peak(r)).collect();
    let both_roll = both.iter().map(|r| roll_peak(r)).fold(0.0, f64::max);
    let largest = |r: &DriveResult| tip_peaks(r)[0].max(tip_peaks(r)[1]);
    let ratio: Vec<f64> = one
        .iter()
        .zip(&both)
        .map(|(a, b)| largest(a) / largest(b))
        .collect();
    let (lo, hi) = (
        ratio.iter().copied().fold(f64::INFINITY, f64::min),
        ratio.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let right_larger = one
        .iter()
        .filter(|r| tip_peaks(r)[1] > tip_peaks(r)[0])
        .count();
    let airborne_one = one
        .iter()
        .map(|r| {
            r.summary
                .wheels
                .values()
                .filter(|w| w.airborne_s > 0.0)
                .count()
        })
        .collect::<Vec<_>>();
    md += &format!(
        "{}\nUnder one track the chassis rolls: its peak |roll| is {} mrad at {} km/h; under \
         both tracks |roll| stays below {} rad (the symmetric input). The largest tip \
         excursion (either tip, up or down) under one track is {:.0} to {:.0} % of that under \
         both tracks over the three speeds; the right tip (away from the block) has the \
         larger peak at {right_larger} of {} speeds. Wheels that leave the ground under one \
         track: {} of 4 at {} km/h.\n\nEach wheel's first lift-off and its total airborne time \
         (s; `-`: never airborne):\n\n{}\n",
        t.render(),
        one_roll
            .iter()
            .map(|r| format!("{:.1}", MRAD * r))
            .collect::<Vec<_>>()
            .join(", "),
        SPEEDS_KMH.map(|v| v.to_string()).join(", "),
        sci(both_roll),
        100.0 * lo,
        100.0 * hi,
        SPEEDS_KMH.len(),
        airborne_one
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        SPEEDS_KMH.map(|v| v.to_string()).join(", "),
        w.render(),
    );

    // plots: tips and roll, one-sided vs both
    let mut plots = Vec::new();
    let (a, b) = (
        get(DriveCase::block(BlockSide::Left, PLOT_SPEED_KMH)),
        get(DriveCase::block(BlockSide::Both, PLOT_SPEED_KMH)),
    );
    let mut series = Vec::new();
    for (r, name, dashed) in [(a, "left track", false), (b, "both tracks", true)] {
        series.push(line(
            format!("left tip, block under {name}"),
            times(r),
            column(r, |s| s.tip_abs[0]),
            dashed,
            0,
        ));
        series.push(line(
            format!("right tip, block under {name}"),
            times(r),
            column(r, |s| s.tip_abs[1]),
            dashed,
            1,
        ));
    }
    plots.push((
        "multibody_block_tips.svg".to_string(),
        LinePlot {
            title: format!("Absolute tips, block under one track vs both, {PLOT_SPEED_KMH} km/h"),
            x_label: "t (s)".into(),
            y_label: "tip displacement (m)".into(),
            series,
        },
    ));
    let mut series = Vec::new();
    for (color, v) in SPEEDS_KMH.into_iter().enumerate() {
        for (side, dashed) in [(BlockSide::Left, false), (BlockSide::Both, true)] {
            let r = get(DriveCase::block(side, v));
            series.push(line(
                format!("{v} km/h, block under {}", side_name(side)),
                times(r),
                column(r, |s| MRAD * s.roll),
                dashed,
                color,
            ));
        }
    }
    plots.push((
        "multibody_block_roll.svg".to_string(),
        LinePlot {
            title: "Chassis roll, block under the left track vs both".into(),
            x_label: "t (s)".into(),
            y_label: "roll (mrad)".into(),
            series,
        },
    ));
    md += "![tips, one-sided vs both-sided block](multibody_block_tips.svg)\n\n\
           ![roll, one-sided vs both-sided block](multibody_block_roll.svg)\n\n";

    // coupling
    let mut c = MdTable::new(&[
        "block under",
        "speed (km/h)",
        "two-way left / right tip peak (m)",
        "one-way left / right tip peak (m)",
        "one-way / two-way - 1, left / right",
        "roll peak two-way / one-way (mrad)",
    ]);
    let mut changes: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    for (k, side) in sides.into_iter().enumerate() {
        for v in SPEEDS_KMH {
            let two = get(DriveCase::block(side, v));
            let onew = get(DriveCase::block(side, v).one_way());
            let (p2, p1) = (tip_peaks(two), tip_peaks(onew));
            let ch = [p1[0] / p2[0] - 1.0, p1[1] / p2[1] - 1.0];
            changes[k].extend(ch);
            c.row(vec![
                side_name(side).into(),
                format!("{v}"),
                format!("{} / {}", m4(p2[0]), m4(p2[1])),
                format!("{} / {}", m4(p1[0]), m4(p1[1])),
                format!("{:+.1} % / {:+.1} %", 100.0 * ch[0], 100.0 * ch[1]),
                format!("{} / {}", mrad2(roll_peak(two)), mrad2(roll_peak(onew))),
            ]);
        }
    }
    let (verb1, range1) = change_phrase(&changes[0]);
    let (verb2, range2) = change_phrase(&changes[1]);
    let (ta, tb) = (
        a,
        get(DriveCase::block(BlockSide::Left, PLOT_SPEED_KMH).one_way()),
    );
    plots.push((
        "multibody_coupling.svg".to_string(),
        LinePlot {
            title: format!(
                "Two-way vs one-way booms, block under the left track, {PLOT_SPEED_KMH} km/h"
            ),
            x_label: "t (s)".into(),
            y_label: "tip displacement (m)".into(),
            series: vec![
                line(
                    "left tip, two-way".into(),
                    times(ta),
                    column(ta, |s| s.tip_abs[0]),
                    false,
                    0,
                ),
                line(
                    "right tip, two-way".into(),
                    times(ta),
                    column(ta, |s| s.tip_abs[1]),
                    false,
                    1,
                ),
                line(
                    "left tip, one-way".into(),
                    times(tb),
                    column(tb, |s| s.tip_abs[0]),
                    true,
                    0,
                ),
                line(
                    "right tip, one-way".into(),
                    times(tb),
                    column(tb, |s| s.tip_abs[1]),
                    true,
                    1,
                ),
            ],
        },
    ));
    md += &format!(
        "### Two-way against one-way booms\n\n`one-way` drives the booms by the frame's motion \
         without their reaction on it (the paper's assumption; their rigid mass stays on the \
         frame); `two-way` is the default. Peaks are the largest |tip|.\n\n{}\nLeaving out the \
         booms' reaction {verb1} the one-sided tip peaks by {range1} and {verb2} the \
         both-sided ones by {range2} (both tips, {} km/h).\n\n\
         ![two-way vs one-way](multibody_coupling.svg)\n\n",
        c.render(),
        SPEEDS_KMH.map(|v| v.to_string()).join(", "),
    );

    // the field run
    let from = field_start_s(model, field.speed_m_s());
    let mut f = MdTable::new(&[
        "coupling",
        "left tip RMS (m)",
        "right tip RMS (m)",
        "left / right tip peak (m)",
        "chassis roll RMS (mrad)",
        "frame roll RMS (mrad)",
    ]);
    let mut rms = Vec::new();
    for case in [field, field.one_way()] {
        let r = get(case);
        let t = times(r);
        let row = [
            rms_from(&t, r.samples.iter().map(|s| s.tip_abs[0]), from),
            rms_from(&t, r.samples.iter().map(|s| s.tip_abs[1]), from),
            rms_from(&t, r.samples.iter().map(|s| s.roll), from),
            rms_from(&t, r.samples.iter().map(|s| s.frame_roll), from),
        ];
        let window = |k: usize| {
            peak_abs(
                r.samples
                    .iter()
                    .filter(|s| s.t >= from)
                    .map(move |s| s.tip_abs[k]),
            )
        };
        f.row(vec![
            r.summary.coupling.clone(),
            m4(row[0]),
            m4(row[1]),
            format!("{} / {}", m4(window(0)), m4(window(1))),
            format!("{:.2}", MRAD * row[2]),
            format!("{:.2}", MRAD * row[3]),
        ]);
        rms.push(row);
    }
    let fr = get(field);
    plots.push((
        "multibody_field_tips.svg".to_string(),
        LinePlot {
            title: format!("Absolute tips, class {FIELD_CLASS:?} field, {PLOT_SPEED_KMH} km/h"),
            x_label: "t (s)".into(),
            y_label: "tip displacement (m)".into(),
            series: vec![
                line(
                    "left tip".into(),
                    times(fr),
                    column(fr, |s| s.tip_abs[0]),
                    false,
                    0,
                ),
                line(
                    "right tip".into(),
                    times(fr),
                    column(fr, |s| s.tip_abs[1]),
                    false,
                    1,
                ),
            ],
        },
    ));
    plots.push((
        "multibody_field_roll.svg".to_string(),
        LinePlot {
            title: format!("Roll, class {FIELD_CLASS:?} field, {PLOT_SPEED_KMH} km/h"),
            x_label: "t (s)".into(),
            y_label: "roll (mrad)".into(),
            series: vec![
                line(
                    "chassis roll".into(),
                    times(fr),
                    column(fr, |s| MRAD * s.roll),
                    false,
                    2,
                ),
                line(
                    "frame roll (absolute)".into(),
                    times(fr),
                    column(fr, |s| MRAD * s.frame_roll),
                    false,
                    3,
                ),
            ],
        },
    ));
    let contact = &fr.summary.contact;
    let (verb_f, range_f) =
        change_phrase(&[rms[1][0] / rms[0][0] - 1.0, rms[1][1] / rms[0][1] - 1.0]);
    md += &format!(
        "### Class-{FIELD_CLASS:?} field at {PLOT_SPEED_KMH} km/h\n\nISO 8608 class \
         {FIELD_CLASS:?} (seed {FIELD_SEED}, left and right tracks independent, faded in \
         over the first {} m), {contact} contact, {} s; RMS and peaks over t >= {:.3} s, \
         once both axles are on the full profile, the next {FIELD_WINDOW_M} m of travel \
         (`{}`).\n\n{}\nThe frame's roll RMS is {:.0} % of the chassis's (two-way); leaving \
         out the booms' reaction {verb_f} the tip RMS by {range_f}.\n\n\
         ![field tips](multibody_field_tips.svg)\n\n![field roll](multibody_field_roll.svg)\n",
        crate::multibody::ISO_FADE_IN_M,
        fr.summary.duration_s,
        from,
        field.command(model),
        f.render(),
        100.0 * rms[0][3] / rms[0][2],
    );
    Ok(Section {
        markdown: md,
        plots,
    })
}
