//! The tyre model's uncertainty in the rapier crossing: the first lobe and the landing peak of
//! the front-axle force under the three contact geometries (point, envelope, distributed
//! radial springs: [`crate::chassis::contact`]) and the two damper onsets, at the paper's
//! three speeds (sec. 2.3). Beyond the paper, which takes its axle force from RecurDyn.

use super::markdown::MdTable;
use super::Section;
use crate::chassis::{
    run_crossing, AxleSummary, Crossing, CrossingConfig, DamperOnset, TyreContact, TyreModel,
};
use crate::error::Error;
use crate::model::{Model, KMH_TO_M_PER_S};

/// Speeds of the study, km/h (the paper's).
pub const SPEEDS_KMH: [f64; 3] = [4.0, 6.0, 8.0];

/// One crossing's figures.
#[derive(Debug, Clone, Copy)]
struct Figures {
    front: AxleSummary,
    /// Rearward impulse of the front tyres' forward force (its negative part), N s: what the
    /// forward-speed lock absorbs while the wheels climb.
    rearward_impulse: f64,
}

fn figures(crossing: &Crossing) -> Figures {
    let (t, fx) = (&crossing.time, &crossing.front.force_longitudinal);
    let mut rearward = 0.0;
    for k in 0..t.len().saturating_sub(1) {
        rearward += 0.5 * (fx[k].min(0.0) + fx[k + 1].min(0.0)) * (t[k + 1] - t[k]);
    }
    Figures {
        front: crossing.summary.front,
        rearward_impulse: 0.0 - rearward,
    }
}

fn run(
    model: &Model,
    kmh: f64,
    contact: TyreContact,
    onset: DamperOnset,
) -> Result<Figures, Error> {
    let mut config = CrossingConfig::defaults(model, super::cases::forward(kmh * KMH_TO_M_PER_S)?);
    config.tyre = TyreModel {
        contact,
        damper_onset: onset,
    };
    Ok(figures(&run_crossing(model, &config)?))
}

/// `100 (a - b) / b`.
fn percent(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

/// `"x to y %"` of the smallest and largest of `values`, signed.
fn range(values: &[f64]) -> String {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    format!("{lo:+.1} to {hi:+.1} %")
}

/// `"x to y %"` of the smallest and largest of `values`, unsigned.
fn unsigned_range(values: &[f64]) -> String {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    format!("{lo:.1} to {hi:.1} %")
}

/// Largest magnitude of `values`.
fn largest(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// The section.
pub fn tyre_uncertainty(model: &Model) -> Result<Section, Error> {
    let contacts = [
        TyreContact::Envelope,
        TyreContact::radial_springs(),
        TyreContact::Point,
    ];
    let mut table = MdTable::new(&[
        "speed (km/h)",
        "contact",
        "damper onset",
        "first lobe peak (N)",
        "vs envelope",
        "first lobe impulse (N s)",
        "vs envelope",
        "landing peak (N)",
        "vs immediate",
        "rearward impulse (N s)",
    ]);
    let (mut radial_peak, mut radial_impulse) = (Vec::new(), Vec::new());
    let (mut point_peak, mut point_impulse) = (Vec::new(), Vec::new());
    let (mut landing_env, mut landing_radial) = (Vec::new(), Vec::new());
    let (mut onset_lobe, mut onset_impulse) = (Vec::new(), Vec::new());
    let (mut onset_lobe_radial, mut onset_impulse_radial) = (Vec::new(), Vec::new());
    let mut speed_change = Vec::new();
    let mass = model.sprayer.total_mass;
    for kmh in SPEEDS_KMH {
        let reference = run(model, kmh, TyreContact::Envelope, DamperOnset::Immediate)?;
        let r = &reference.front;
        for contact in contacts {
            let immediate = if contact == TyreContact::Envelope {
                reference
            } else {
                run(model, kmh, contact, DamperOnset::Immediate)?
            };
            let ramped = run(model, kmh, contact, DamperOnset::Ramped)?;
            for (onset, f) in [
                (DamperOnset::Immediate, immediate),
                (DamperOnset::Ramped, ramped),
            ] {
                let a = &f.front;
                let dp = percent(a.first_lobe_peak_n, r.first_lobe_peak_n);
                let di = percent(a.impulse_n_s, r.impulse_n_s);
                let dl = percent(a.peak_force_n, immediate.front.peak_force_n);
                let is_reference =
                    contact == TyreContact::Envelope && onset == DamperOnset::Immediate;
                match (contact, onset) {
                    (TyreContact::RadialSprings(_), DamperOnset::Immediate) => {
                        radial_peak.push(dp);
                        radial_impulse.push(di);
                    }
                    (TyreContact::Point, DamperOnset::Immediate) => {
                        point_peak.push(dp);
                        point_impulse.push(di);
                    }
                    (TyreContact::Envelope, DamperOnset::Ramped) => {
                        landing_env.push(dl);
                        onset_lobe.push(dp);
                        onset_impulse.push(di);
                    }
                    (TyreContact::RadialSprings(_), DamperOnset::Ramped) => {
                        landing_radial.push(dl);
                        onset_lobe_radial.push(percent(
                            a.first_lobe_peak_n,
                            immediate.front.first_lobe_peak_n,
                        ));
                        onset_impulse_radial
                            .push(percent(a.impulse_n_s, immediate.front.impulse_n_s));
                    }
                    (TyreContact::Envelope, DamperOnset::Immediate) => {
                        speed_change
                            .push(100.0 * f.rearward_impulse / mass / (kmh * KMH_TO_M_PER_S));
                    }
                    _ => {}
                }
                let relative = |x: f64, none: bool| {
                    if none {
                        "-".to_string()
                    } else {
                        format!("{x:+.1} %")
                    }
                };
                table.row(vec![
                    format!("{kmh}"),
                    contact.name().to_string(),
                    onset.name().to_string(),
                    format!("{:.0}", a.first_lobe_peak_n),
                    relative(dp, is_reference),
                    format!("{:.1}", a.impulse_n_s),
                    relative(di, is_reference),
                    format!("{:.0}", a.peak_force_n),
                    relative(dl, onset == DamperOnset::Immediate),
                    format!("{:.1}", f.rearward_impulse),
                ]);
            }
        }
    }
    let springs = match TyreContact::radial_springs() {
        TyreContact::RadialSprings(s) => s.count,
        _ => unreachable!("the radial-spring contact"),
    };
    let markdown = format!(
        "## Tyre model uncertainty (rapier crossing)\n\n\
         The crossing's tyre is the paper's k1, c1 split over the two front wheels; how it \
         meets the block is the model's choice, not the paper's. Three contact geometries \
         (`boomdyn obstacle --contact point|envelope|radial-springs`): `point`, the road \
         height under the hub (the block's face is a 0.1 m jump of the deflection); \
         `envelope`, the rigid circle on the block's corner, one radial spring along the \
         corner's normal (the reference of every other rapier figure); `radial-springs`, a \
         distributed tyre, {springs} linear springs over the lower half circle, each \
         compressed by the block's intrusion along its ray, their vector sum mapped through \
         the flat-ground law so that on flat ground it is exactly the point tyre's k d \
         (Davis' equivalent deflection; linear radial springs alone stiffen as d^1.5). Two \
         damper onsets (`--damper-onset`): `immediate`, c d' in full from the first contact, \
         and `ramped`, c d' scaled by min(1, d / d_s) with d_s the static deflection (the \
         same about equilibrium). Front axle, dynamic force; the landing peak is the largest \
         dynamic force of the run (`peak_force_n`).\n\n\
         Measured (the table): against the envelope, the radial-spring tyre changes the first \
         lobe's peak by {} and its impulse by {} at 4-8 km/h; the point follower, whose \
         first lobe is the step's jump k1 h, by {} and {}. The spread between the envelope \
         and the radial springs is the tyre model's uncertainty in the headline figures (the \
         point follower is no model of a tyre on a 0.1 m step: its row shows what reading \
         the road under the hub does). Ramping the damper's onset moves the landing peak by \
         {} (envelope) and {} (radial springs), so in boomdyn the landing peak moves by up \
         to {:.1} % with the damper's onset, while the first lobe's peak moves by at most \
         {:.1} % and its impulse by at most {:.1} %.\n\n\
         Modelling choices these figures rest on (not measured against anything): the \
         forward-speed lock absorbs the rearward impulse of the edge force (last column; \
         unlocked, the envelope's would slow the {mass} kg sprayer by {} of its speed at \
         4-8 km/h, front axle alone), and the centre of mass sits at axle height (not reported), which \
         keeps that force from pitching the body.\n\n{}\n",
        range(&radial_peak),
        range(&radial_impulse),
        range(&point_peak),
        range(&point_impulse),
        range(&landing_env),
        range(&landing_radial),
        largest(&landing_env).max(largest(&landing_radial)),
        largest(&onset_lobe).max(largest(&onset_lobe_radial)),
        largest(&onset_impulse).max(largest(&onset_impulse_radial)),
        unsigned_range(&speed_change),
        table.render()
    );
    Ok(Section {
        markdown,
        plots: Vec::new(),
    })
}
