//! The report's deposit section (issue 12): the spray deposit (PHYSICS.md, "Spray deposit
//! from boom motion") under the multibody drives of [`super::multibody`]: the block under one
//! track and under both, and a class-D field, at the paper's three speeds; for the middle
//! speed the deposit map (the heat-map writer of `boomdyn deposit`) beside the tip history.
//! Every statement in the text is computed from the results.

use rayon::prelude::*;

use super::drives::{
    change_phrase, field_start_s, DriveCase, Drives, ReportRoad, FIELD_CLASS, FIELD_WINDOW_M,
};
use super::markdown::{sci, MdTable};
use super::plot::{LinePlot, Series};
use super::studies::SPEEDS_KMH;
use super::Section;
use crate::deposit::{compute_deposit, Deposit, DepositSettings, NozzleMotion, PatternChoice};
use crate::error::Error;
use crate::model::Model;
use crate::multibody::{BlockSide, DriveResult};
use crate::output::deposit::field_pictures;

/// Speed of the pictured cases, km/h (the middle one).
pub const PICTURE_SPEED_KMH: f64 = 6.0;

/// Grid cell of the report's deposits, m (`boomdyn deposit`'s default).
pub const GRID_M: f64 = 0.01;

/// The deposit settings of the report: `boomdyn deposit`'s defaults, grid [`GRID_M`].
pub fn settings() -> DepositSettings {
    DepositSettings {
        grid_m: GRID_M,
        ..DepositSettings::default()
    }
}

/// The nozzle motion of a drive from its first sample at or after `from_s` on, as `boomdyn
/// deposit --from DIR` reads it from `DIR/nozzles.csv` (times kept, so the deposit's row
/// `x` is the travel since `from_s`).
pub fn nozzle_motion(r: &DriveResult, from_s: f64, source: String) -> NozzleMotion {
    let k0 = r
        .samples
        .iter()
        .position(|s| s.t >= from_s)
        .unwrap_or(r.samples.len());
    NozzleMotion {
        source,
        lateral_positions_m: r.nozzle_y.clone(),
        time_s: r.samples[k0..].iter().map(|s| s.t).collect(),
        displacement_m: (0..r.nozzle_y.len())
            .map(|n| r.nozzles[k0..].iter().map(|row| row[n]).collect())
            .collect(),
        speed_m_s: r.summary.speed_m_s,
    }
}

fn road_name(road: ReportRoad) -> String {
    match road {
        ReportRoad::Block(BlockSide::Left) => "block under the left track".into(),
        ReportRoad::Block(BlockSide::Right) => "block under the right track".into(),
        ReportRoad::Block(BlockSide::Both) => "block under both tracks".into(),
        ReportRoad::Field => format!("class-{FIELD_CLASS:?} field"),
    }
}

fn file_stem(case: &DriveCase) -> String {
    let road = match case.road {
        ReportRoad::Block(side) => format!("block_{side}"),
        ReportRoad::Field => "field".into(),
    };
    format!("deposit_{road}_{}kmh", case.speed_kmh)
}

/// Start of the deposit record, s: the whole record for the block, the window after the
/// fade-in for the field.
fn record_start_s(model: &Model, case: &DriveCase) -> f64 {
    match case.road {
        ReportRoad::Block(_) => 0.0,
        ReportRoad::Field => field_start_s(model, case.speed_m_s()),
    }
}

/// The deposit section. Its heat maps (SVG, embedded raster) go to `pictures`.
pub fn deposit(
    model: &Model,
    drives: &mut Drives,
    pictures: &mut Vec<(String, Vec<u8>)>,
) -> Result<Section, Error> {
    let roads = [
        ReportRoad::Block(BlockSide::Left),
        ReportRoad::Block(BlockSide::Both),
        ReportRoad::Field,
    ];
    let mut cases = Vec::new();
    for v in SPEEDS_KMH {
        for road in roads {
            cases.push(match road {
                ReportRoad::Block(side) => DriveCase::block(side, v),
                ReportRoad::Field => DriveCase::field(v),
            });
        }
    }
    let runs = drives.fetch(model, &cases)?;
    let settings = settings();
    let deposits = cases
        .par_iter()
        .zip(runs.par_iter())
        .map(|(c, r)| {
            let motion = nozzle_motion(
                r,
                record_start_s(model, c),
                format!("{}, {} km/h", road_name(c.road), c.speed_kmh),
            );
            compute_deposit(&motion, &settings)
        })
        .collect::<Result<Vec<Deposit>, Error>>()?;

    // the boom at rest: the pattern overlap's own unevenness, whatever the speed
    let rest = {
        let mut m = nozzle_motion(runs[0], 0.0, "boom at rest".into());
        for d in &mut m.displacement_m {
            d.iter_mut().for_each(|v| *v = 0.0);
        }
        compute_deposit(&m, &settings)?
    };
    let mut t = MdTable::new(&[
        "road",
        "speed (km/h)",
        "cv_field (%)",
        "dose ratio min / max",
        "within +-10 % (%)",
        "within +-25 % (%)",
        "nozzle ground contacts",
    ]);
    let rows = std::iter::once((
        "boom at rest (no motion)".to_string(),
        "any".to_string(),
        &rest,
    ))
    .chain(
        cases
            .iter()
            .zip(&deposits)
            .map(|(c, d)| (road_name(c.road), format!("{}", c.speed_kmh), d)),
    );
    for (road, speed, d) in rows {
        let m = &d.metrics;
        t.row(vec![
            road,
            speed,
            format!("{:.2}", 100.0 * m.cv_field),
            format!("{:.3} / {:.3}", m.dose_ratio.min, m.dose_ratio.max),
            format!("{:.1}", 100.0 * m.within_10_percent),
            format!("{:.1}", 100.0 * m.within_25_percent),
            d.ground_contacts.len().to_string(),
        ]);
    }
    // statements: which road costs the most CV at each speed, and by how much
    let cv = |road: ReportRoad, v: f64| {
        let k = cases
            .iter()
            .position(|c| c.road == road && c.speed_kmh == v)
            .expect("case listed");
        deposits[k].metrics.cv_field
    };
    let worst: Vec<ReportRoad> = SPEEDS_KMH
        .iter()
        .map(|&v| {
            roads
                .iter()
                .copied()
                .max_by(|a, b| cv(*a, v).total_cmp(&cv(*b, v)))
                .expect("three roads")
        })
        .collect();
    let worst_text = if worst.iter().all(|w| *w == worst[0]) {
        format!(
            "The {} costs the most uniformity at every speed",
            road_name(worst[0])
        )
    } else {
        format!(
            "The road with the largest cv_field: {}",
            SPEEDS_KMH
                .iter()
                .zip(&worst)
                .map(|(v, w)| format!("{} at {v} km/h", road_name(*w)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let one_over_both: Vec<String> = SPEEDS_KMH
        .iter()
        .map(|&v| {
            format!(
                "{:.2}",
                cv(ReportRoad::Block(BlockSide::Left), v)
                    / cv(ReportRoad::Block(BlockSide::Both), v)
            )
        })
        .collect();
    let (verb, added) = change_phrase(
        &deposits
            .iter()
            .map(|d| d.metrics.cv_field - rest.metrics.cv_field)
            .collect::<Vec<_>>(),
    );
    // the dose ratio's excursion from nominal, against the boom at rest's
    let excursion =
        |d: &Deposit| (d.metrics.dose_ratio.max - 1.0).max(1.0 - d.metrics.dose_ratio.min);
    let wider = deposits
        .iter()
        .filter(|d| excursion(d) > excursion(&rest))
        .count();
    let (k_max, _) = deposits
        .iter()
        .enumerate()
        .max_by(|a, b| excursion(a.1).total_cmp(&excursion(b.1)))
        .expect("nine runs");
    let excursion_text = format!(
        "The dose ratio strays further from nominal than at rest in {wider} of {} runs; the \
         largest excursion, {:.0} % of the nominal dose, is the {} at {} km/h",
        deposits.len(),
        100.0 * excursion(&deposits[k_max]),
        road_name(cases[k_max].road),
        cases[k_max].speed_kmh
    );
    let conservation = deposits
        .iter()
        .map(|d| ((d.deposited_l - d.applied_l) / d.applied_l).abs())
        .fold(0.0, f64::max);
    let contacts: usize = deposits.iter().map(|d| d.ground_contacts.len()).sum();
    let s = &settings;
    let pattern = match &s.pattern {
        PatternChoice::Triangular => "triangular",
        PatternChoice::Elliptic => "elliptic",
        PatternChoice::Measured(_) => "measured",
    };
    // a triangular pattern overlaps evenly when its half-width is a whole number of spacings
    let half_width =
        s.rest_height_m * (0.5 * s.fan_angle_deg).to_radians().tan() / s.nozzle_spacing_m;
    let lattice = if s.pattern == PatternChoice::Triangular {
        format!(
            " (at rest the footprint's half-width is {half_width:.2} nozzle spacings, between \
             the even overlaps at {} and {}, so a height change either way can even it out)",
            half_width.floor(),
            half_width.ceil()
        )
    } else {
        String::new()
    };
    let mut md = format!(
        "## Deposit: the block under one track and under both, and the field\n\n\
         The spray deposit (PHYSICS.md, \"Spray deposit from boom motion\"; beyond the paper) \
         laid by the nozzle heights of the multibody drives above (two-way, modal booms; the \
         whole deflected shape at each nozzle): nozzles every {} m across the {:.1} m spray \
         width, rest height {} m, {} deg flat fans, {pattern} pattern, {} L/min per nozzle, \
         grid {} m (`boomdyn deposit`'s defaults); figures over the treated area. The block \
         drives give their whole {} s record; the field drives the {FIELD_WINDOW_M} m after \
         both axles are on the full profile (the same stretch of road at each speed). Same \
         as `boomdyn drive ... --out DIR` then `boomdyn deposit --from DIR` (the field's \
         window aside).\n\n{}\nThe boom at rest already gives cv_field {:.2} % (the \
         overlap of the {pattern} footprints); the boom's motion {verb} it by {} percentage \
         points over the nine runs: cv_field mixes the motion with that unevenness{lattice}. \
         {excursion_text}. {worst_text}. The one-sided block's cv_field is {} times the \
         both-sided one's at {} km/h. Nozzle ground contacts over all cases: {contacts}. \
         Conservation: the field integral equals the applied volume to {} (largest relative \
         difference).\n\n",
        s.nozzle_spacing_m,
        runs[0].nozzle_y[runs[0].nozzle_y.len() - 1] - runs[0].nozzle_y[0] + s.nozzle_spacing_m,
        s.rest_height_m,
        s.fan_angle_deg,
        s.flow_l_per_min,
        s.grid_m,
        super::drives::BLOCK_DURATION_S,
        t.render(),
        100.0 * rest.metrics.cv_field,
        added.trim_end_matches(" %"),
        one_over_both.join(", "),
        SPEEDS_KMH.map(|v| v.to_string()).join(", "),
        sci(conservation),
    );

    // pictures: the deposit map beside the tip history, against the travel
    md += &format!(
        "At {PICTURE_SPEED_KMH} km/h, the deposit map (dose over the ground, x along the \
         track, left boom at the top; white = nominal dose, dashed lines = the treated zone) \
         beside the tips over the same travel x = v (t - t0):\n\n"
    );
    let mut plots = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        if c.speed_kmh != PICTURE_SPEED_KMH {
            continue;
        }
        let (r, d) = (runs[k], &deposits[k]);
        let stem = file_stem(c);
        let title = format!(
            "Deposit, {}, {} km/h: cv_field {:.2} %",
            road_name(c.road),
            c.speed_kmh,
            100.0 * d.metrics.cv_field
        );
        let (_, svg) = field_pictures(d, &title);
        let map = format!("{stem}.svg");
        pictures.push((map.clone(), svg.into_bytes()));
        let t0 = record_start_s(model, c);
        let v = c.speed_m_s();
        let kept: Vec<_> = r.samples.iter().filter(|s| s.t >= t0).collect();
        let x: Vec<f64> = kept.iter().map(|s| v * (s.t - kept[0].t)).collect();
        let tips = format!("{stem}_tips.svg");
        plots.push((
            tips.clone(),
            LinePlot {
                title: format!("Tips, {}, {} km/h", road_name(c.road), c.speed_kmh),
                x_label: "travel x (m)".into(),
                y_label: "tip displacement (m)".into(),
                series: vec![
                    Series {
                        label: "left tip".into(),
                        x: x.clone(),
                        y: kept.iter().map(|s| s.tip_abs[0]).collect(),
                        dashed: false,
                        color: 0,
                    },
                    Series {
                        label: "right tip".into(),
                        x,
                        y: kept.iter().map(|s| s.tip_abs[1]).collect(),
                        dashed: false,
                        color: 1,
                    },
                ],
            },
        ));
        md += &format!(
            "{}:\n\n<img src=\"{map}\" width=\"52%\" alt=\"deposit map\"> \
             <img src=\"{tips}\" width=\"46%\" alt=\"tip history\">\n\n",
            road_name(c.road)
        );
    }
    Ok(Section {
        markdown: md,
        plots,
    })
}
