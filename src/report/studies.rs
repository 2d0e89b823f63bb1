//! The paper's parameter studies, regenerated: speed (paper Figure 12), boom length
//! (Figure 13), cross-section (Figure 14), and the sensitivity to the values the paper does
//! not report.

use super::cases::{self, Drive, TipMetrics, MANY_MODES};
use super::markdown::{m4, opt_s3, s3, MdTable};
use super::plot::{LinePlot, Series};
use super::Section;
use crate::error::Error;
use crate::fe::FeRequest;
use crate::model::{parse_model, Model, DEFAULT_MODEL_TYPE_B_TOML, KMH_TO_M_PER_S};

/// The paper's three speeds, km/h.
pub const SPEEDS_KMH: [f64; 3] = [4.0, 6.0, 8.0];
/// Seven one-side lengths, m (paper Figure 13).
pub const LENGTHS_M: [f64; 7] = [3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
/// Unreported fixed-end masses tried, kg.
pub const ROOT_MASSES_KG: [f64; 6] = [25.0, 50.0, 100.0, 200.0, 400.0, 800.0];

/// Numbers the claims table needs from the studies.
#[derive(Debug, Clone, Default)]
pub struct Findings {
    /// Per speed: (speed km/h, metrics of tip_abs, 1 mode).
    pub speed: Vec<(f64, TipMetrics)>,
    /// Per length: (L, first peak, second peak, static sag), converged series.
    pub length_peaks: Vec<(f64, Option<f64>, Option<f64>, f64)>,
    /// The same with 1 mode, as the paper.
    pub length_peaks_one_mode: Vec<(f64, Option<f64>, Option<f64>, f64)>,
    /// Per section: (name, measured decay rate 1/s, metrics, z w1 1/s).
    pub section: Vec<(String, f64, TipMetrics, f64)>,
    /// Per section: standard error of the measured decay rate, 1/s.
    pub section_rate_errors: Vec<f64>,
    /// Per m2: (m2, up, down).
    pub root_mass: Vec<(f64, f64, f64)>,
    /// Largest |y1| at 4 km/h, m.
    pub axle_peak_4kmh: f64,
    /// Pulse impulse F0 t0 per speed, N s.
    pub pulse_impulses: Vec<f64>,
    /// Modal decay rates z w of axle, suspension and boom mode 1, 1/s.
    pub decay_rates: [f64; 3],
    /// Per speed, pulse: (speed, closed form 10 modes, FE).
    pub speed_converged: Vec<(f64, TipMetrics, TipMetrics)>,
    /// Per wheel radius: (R, front peak force N, tip up m).
    pub wheel_radius: Vec<(f64, f64, f64)>,
    /// Per speed, rapier: (speed, CF 1 mode, CF 10 modes, FE, largest |y1| m).
    pub rapier: Vec<(f64, TipMetrics, TipMetrics, TipMetrics, f64)>,
    /// Per speed, eq. (6) pulse + Y0: (speed, CF 1 mode, CF 10 modes, largest |y1| m).
    pub paper_y0: Vec<(f64, TipMetrics, TipMetrics, f64)>,
}

fn metrics_row(label: String, m: &TipMetrics) -> Vec<String> {
    vec![
        label,
        m4(m.up.0),
        s3(m.up.1),
        m4(m.down.0),
        s3(m.down.1),
        opt_s3(m.period),
        opt_s3(m.settling),
    ]
}

const METRIC_HEADER: [&str; 7] = [
    "case",
    "up (m)",
    "t up (s)",
    "down (m)",
    "t down (s)",
    "period (s)",
    "settles (s)",
];

/// Speed study: 4, 6, 8 km/h; the paper's pulse and the rapier crossing; closed form (1 mode
/// as the paper, and 10 modes) and FE (40 elements, Newmark, one-way).
pub fn speed(model: &Model, findings: &mut Findings) -> Result<Section, Error> {
    let mut table = MdTable::new(&METRIC_HEADER);
    let axle = crate::closed_form::Sdof::from_mck(
        model.sprayer.front_axle_mass,
        model.sprayer.tyre_damping,
        model.sprayer.tyre_stiffness,
    );
    let suspension = crate::closed_form::Sdof::from_mck(
        model.suspension.fixed_end_mass,
        model.suspension.damping,
        model.suspension.stiffness,
    );
    let boom1 = crate::closed_form::cantilever_modes(
        &model.boom.section,
        model.boom.length,
        1,
        model.boom.damping_ratio,
    )?[0];
    findings.decay_rates = [
        axle.damping_ratio * axle.angular_frequency,
        suspension.damping_ratio * suspension.angular_frequency,
        boom1.damping_ratio * boom1.angular_frequency,
    ];
    let mut plots = Vec::new();
    for drive in [Drive::Pulse, Drive::PaperY0, Drive::Rapier] {
        let mut series = Vec::new();
        for (color, v) in SPEEDS_KMH.into_iter().enumerate() {
            let speed = v * KMH_TO_M_PER_S;
            let name = match drive {
                Drive::Pulse => "pulse",
                Drive::PaperY0 => "eq. (6) pulse + Y0",
                Drive::Rapier => "rapier",
            };
            let cf1 = cases::closed_form_case(model, speed, drive, 1)?;
            let m1 = TipMetrics::of(&cf1.time, &cf1.tip_abs);
            let y1_peak = largest_abs(cf1.y1.as_deref().unwrap_or(&[]));
            let (cf, fe) = if drive == Drive::PaperY0 {
                (
                    cases::closed_form_case(model, speed, drive, MANY_MODES)?,
                    None,
                )
            } else {
                let (cf, fe) =
                    cases::run_both(model, speed, drive, MANY_MODES, FeRequest::default())?;
                (cf, Some(fe))
            };
            let m10 = TipMetrics::of(&cf.time, &cf.tip_abs);
            let mfe = fe.as_ref().map(|fe| TipMetrics::of(&fe.time, &fe.tip_abs));
            match (drive, mfe) {
                (Drive::Pulse, Some(mfe)) => {
                    findings.speed.push((v, m1));
                    findings.speed_converged.push((v, m10, mfe));
                    if v == SPEEDS_KMH[0] {
                        findings.axle_peak_4kmh = y1_peak;
                    }
                    findings.pulse_impulses.push(
                        model.pulse_force_at(cases::forward(speed)?)?
                            * model.pulse_duration_at(cases::forward(speed)?),
                    );
                }
                (Drive::Rapier, Some(mfe)) => {
                    findings.rapier.push((v, m1, m10, mfe, y1_peak));
                }
                _ => findings.paper_y0.push((v, m1, m10, y1_peak)),
            }
            table.row(metrics_row(
                format!("{v} km/h, {name}, closed form, 1 mode"),
                &m1,
            ));
            table.row(metrics_row(
                format!("{v} km/h, {name}, closed form, {MANY_MODES} modes"),
                &m10,
            ));
            if let Some(mfe) = &mfe {
                table.row(metrics_row(
                    format!("{v} km/h, {name}, FE, 40 elements"),
                    mfe,
                ));
            }
            series.push(Series {
                label: format!("{v} km/h, closed form, {MANY_MODES} modes"),
                x: cf.time.clone(),
                y: cf.tip_abs.clone(),
                dashed: false,
                color,
            });
            match &fe {
                Some(fe) => series.push(Series {
                    label: format!("{v} km/h, FE"),
                    x: fe.time.clone(),
                    y: fe.tip_abs.clone(),
                    dashed: true,
                    color,
                }),
                None => series.push(Series {
                    label: format!("{v} km/h, closed form, 1 mode"),
                    x: cf1.time.clone(),
                    y: cf1.tip_abs.clone(),
                    dashed: true,
                    color,
                }),
            }
        }
        let (file, what) = match drive {
            Drive::Pulse => ("speed.svg", "paper's pulse, t = 0 at the block's edge"),
            Drive::PaperY0 => (
                "speed_paper_y0.svg",
                "eq. (6) pulse + Y0, t = 0 at the block's edge",
            ),
            Drive::Rapier => ("speed_rapier.svg", "rapier crossing, t = 0 at first touch"),
        };
        plots.push((
            file.to_string(),
            LinePlot {
                title: format!("Absolute tip vs speed (paper Figure 12), {what}, type A, L = 5 m"),
                x_label: "time t (s)".into(),
                y_label: "tip displacement y2 + w(L) (m)".into(),
                series,
            },
        ));
    }
    let lead = first_touch_lead(model);
    let leads = SPEEDS_KMH
        .iter()
        .map(|v| format!("{:.3}", lead / (v * KMH_TO_M_PER_S)))
        .collect::<Vec<_>>()
        .join(" / ");
    Ok(Section {
        markdown: format!(
            "## Speed (paper Figure 12)\n\nThree excitations: the paper's pulse (F0 = 4800, \
             5200, 6320 N for t0 = 0.1 m / speed) and the rapier chassis crossing the 0.1 x \
             0.1 m block (its road-equivalent front-axle force F_dyn + k1 y1 + c1 y1', see \
             `boomdyn obstacle`). Tip displacement is absolute (root + deflection), from static \
             equilibrium. FE: 40 elements, Newmark, dt = 1 ms, one-way, Rayleigh 0.12 at modes \
             1 and 2 (the `boomdyn run` defaults); closed form at 0.12 on every mode.\n\n\
             A third reading, `--excitation paper-y0`, is the paper's own eq. (6), `Y1 = Z + Y0`: \
             the pulse response plus the block's height h = {h} m on the axle for 0 <= t < t0 \
             (eq. (7) drops Y0, and so does the force-driven stage 1). The axle motion with its \
             two steps drives the suspension, `m2 y2'' + c2 (y2' - y1') + k2 (y2 - y1) = 0`: \
             the root does not jump, but the damper's impulse c2 h kicks its velocity by \
             c2 h / m2 (and each boom mode's rate by -eta_i c2 h / m2). Closed form only: the FE \
             models are driven by the axle force (FE column not run; the dashed curves are the \
             1-mode closed form).\n\n\
             Time origins: the pulse and eq. (6) start at t = 0 when the wheel reaches the \
             block's edge; the rapier crossing's t = 0 is the first touch of the tyre circle \
             (statically compressed) with the edge, {lead:.3} m before it, that is {leads} s \
             earlier at 4/6/8 km/h. The plots are separate and not aligned: subtract those \
             times from the rapier's to compare with the pulse's.\n\n\
             ![speed study, pulse](speed.svg)\n\n\
             ![speed study, eq. (6)](speed_paper_y0.svg)\n\n\
             ![speed study, rapier](speed_rapier.svg)\n\n{}\n",
            table.render(),
            h = model.obstacle.height,
        ),
        plots,
    })
}

/// Distance from the rapier crossing's first touch (t = 0) to the block's edge, m: the tyre
/// circle of radius R, its hub at R less the static deflection m1 g / k1, meets the edge's
/// corner at height h `sqrt(R^2 - (R - d0 - h)^2)` ahead of the hub.
pub fn first_touch_lead(model: &Model) -> f64 {
    let r = model.chassis.wheel_radius;
    let d0 = model.sprayer.front_axle_mass * crate::model::GRAVITY / model.sprayer.tyre_stiffness;
    (r * r - (r - d0 - model.obstacle.height).powi(2)).sqrt()
}

/// Adds a case's closed-form tip (solid) and FE tip (dashed) in one colour.
fn push_closed_form_and_fe(
    series: &mut Vec<Series>,
    label: &str,
    color: usize,
    cf: &crate::closed_form::CascadeResponse,
    fe: &crate::fe::FeResponse,
) {
    series.push(Series {
        label: label.to_string(),
        x: cf.time.clone(),
        y: cf.tip_abs.clone(),
        dashed: false,
        color,
    });
    series.push(Series {
        label: format!("{label}, FE"),
        x: fe.time.clone(),
        y: fe.tip_abs.clone(),
        dashed: true,
        color,
    });
}

/// Prominence threshold for the studies' peaks, as a fraction of the largest |x|.
const PEAK_PROMINENCE_FRACTION: f64 = 0.05;

fn largest_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The first two upward peaks (prominence above 5 % of the largest |x|), in time order.
fn first_two_peaks(t: &[f64], x: &[f64]) -> (Option<f64>, Option<f64>) {
    let peaks = crate::metrics::find_peaks(t, x, PEAK_PROMINENCE_FRACTION * largest_abs(x));
    (
        peaks.first().map(|p| p.value),
        peaks.get(1).map(|p| p.value),
    )
}

/// The length the length study also runs with Rayleigh damping, m (mode 3 near the
/// suspension frequency).
pub const RAYLEIGH_SHOWN_AT_M: f64 = 8.0;

/// The report's FE set-up with modal damping (the closed form's per-mode ratios).
fn modal_fe() -> FeRequest {
    FeRequest {
        damping: crate::fe::DampingModel::Modal,
        ..FeRequest::default()
    }
}

/// Length study: seven one-side lengths at 6 km/h, type A.
pub fn length(model: &Model, findings: &mut Findings) -> Result<Section, Error> {
    let e = cases::paper_pulse(model, 6.0 * KMH_TO_M_PER_S)?;
    let mut header = METRIC_HEADER.to_vec();
    header.extend([
        "1st / 2nd peak, 1 mode (m)",
        "1st / 2nd peak (m)",
        "FE up / down (m)",
        "f1 (Hz)",
        "static sag (m)",
    ]);
    let mut table = MdTable::new(&header);
    let mut series = Vec::new();
    let mut rayleigh_note = String::new();
    let opt_m4 = |p: Option<f64>| p.map_or_else(|| "-".to_string(), m4);
    for l in LENGTHS_M {
        let m = cases::variant(model, |m| m.boom.length = l);
        let (r, fe) = cases::run_both(
            &m,
            6.0 * KMH_TO_M_PER_S,
            Drive::Pulse,
            MANY_MODES,
            modal_fe(),
        )?;
        if l == RAYLEIGH_SHOWN_AT_M {
            let (_, ray) = cases::run_both(
                &m,
                6.0 * KMH_TO_M_PER_S,
                Drive::Pulse,
                MANY_MODES,
                FeRequest::default(),
            )?;
            let (a, b, c) = (
                TipMetrics::of(&r.time, &r.tip_abs),
                TipMetrics::of(&fe.time, &fe.tip_abs),
                TipMetrics::of(&ray.time, &ray.tip_abs),
            );
            let z3 = ray
                .report
                .modes
                .get(2)
                .map_or(f64::NAN, |m| m.damping_ratio);
            rayleigh_note = format!(
                "\n\nThe FE curves use modal damping (0.12 on every mode, as the closed form). \
                 With the `boomdyn run` default, Rayleigh fitted to 0.12 at modes 1 and 2, mode 3 \
                 gets z = {z3:.2}; at L = {l} m, where mode 3 sits near the suspension frequency, \
                 the FE tip up / down is then {} / {} m against {} / {} m with modal damping and \
                 {} / {} m for the closed form.",
                m4(c.up.0),
                m4(c.down.0),
                m4(b.up.0),
                m4(b.down.0),
                m4(a.up.0),
                m4(a.down.0)
            );
        }
        let r1 = cases::closed_form(&m, &e, 1)?;
        let tfe = TipMetrics::of(&fe.time, &fe.tip_abs);
        let tm = TipMetrics::of(&r.time, &r.tip_abs);
        let (p1, p2) = first_two_peaks(&r.time, &r.tip_abs);
        let (q1, q2) = first_two_peaks(&r1.time, &r1.tip_abs);
        let sag = m.boom.static_tip_sag();
        findings.length_peaks.push((l, p1, p2, sag));
        findings.length_peaks_one_mode.push((l, q1, q2, sag));
        let f1 =
            crate::closed_form::cantilever_modes(&m.boom.section, l, 1, 0.0)?[0].frequency_hz();
        let mut row = metrics_row(format!("L = {l} m"), &tm);
        row.extend([
            format!("{} / {}", opt_m4(q1), opt_m4(q2)),
            format!("{} / {}", opt_m4(p1), opt_m4(p2)),
            format!("{} / {}", m4(tfe.up.0), m4(tfe.down.0)),
            format!("{f1:.4}"),
            m4(sag),
        ]);
        table.row(row);
        let color = series.len() / 2;
        push_closed_form_and_fe(&mut series, &format!("L = {l} m"), color, &r, &fe);
    }
    let plot = LinePlot {
        title: "Absolute tip displacement vs boom length (paper Figure 13), 6 km/h".into(),
        x_label: "time t (s)".into(),
        y_label: "tip displacement y2 + w(L) (m)".into(),
        series,
    };
    Ok(Section {
        markdown: format!(
            "## Boom length (paper Figure 13)\n\nType A section, 6 km/h, closed form with \
             {MANY_MODES} modes (solid curves and metrics), FE (dashed), and 1 mode as the \
             paper (peaks column). The static self-weight sag rho A g L^4 / (8 E I) is listed \
             apart: the dynamics are about static equilibrium.{rayleigh_note}\n\n\
             ![length study](length.svg)\n\n{}\n",
            table.render()
        ),
        plots: vec![("length.svg".into(), plot)],
    })
}

/// Decay rate (1/s) of the relative tip motion: least-squares slope of ln|extremum| over
/// its peaks and valleys (prominence above 2 % of the largest |x|), with the slope's standard
/// error `sqrt(sum r^2 / (n - 2) / Sxx)` (the scatter of the extrema about the fitted line).
fn decay_rate(t: &[f64], x: &[f64]) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = crate::metrics::find_extrema(t, x, 0.02 * largest_abs(x))
        .iter()
        .map(|e| (e.time, e.value.abs().ln()))
        .collect();
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx).powi(2))
    });
    let slope = sxy / sxx;
    let residuals: f64 = pts
        .iter()
        .map(|p| (p.1 - my - slope * (p.0 - mx)).powi(2))
        .sum();
    (-slope, (residuals / (n - 2.0) / sxx).sqrt())
}

/// Section study: type A vs type B at 5 m, 6 km/h.
pub fn section(model: &Model, findings: &mut Findings) -> Result<Section, Error> {
    let b = parse_model(DEFAULT_MODEL_TYPE_B_TOML, "<embedded type B model>")?;
    let mut header = METRIC_HEADER.to_vec();
    header.extend([
        "FE up / down (m)",
        "f1 (Hz)",
        "decay rate +- s.e. (1/s)",
        "FE decay rate (1/s)",
    ]);
    let mut table = MdTable::new(&header);
    let mut series = Vec::new();
    for m in [model, &b] {
        let (r, fe) = cases::run_both(
            m,
            6.0 * KMH_TO_M_PER_S,
            Drive::Pulse,
            MANY_MODES,
            FeRequest::default(),
        )?;
        let tfe = TipMetrics::of(&fe.time, &fe.tip_abs);
        let (fe_rate, _) = decay_rate(&fe.time, &fe.tip_rel);
        let tm = TipMetrics::of(&r.time, &r.tip_abs);
        let (rate, rate_error) = decay_rate(&r.time, &r.tip_rel);
        let name = format!("type {}", m.boom.section_name);
        let mode1 = crate::closed_form::cantilever_modes(
            &m.boom.section,
            m.boom.length,
            1,
            m.boom.damping_ratio,
        )?[0];
        let f1 = mode1.frequency_hz();
        findings.section.push((
            name.clone(),
            rate,
            tm,
            mode1.damping_ratio * mode1.angular_frequency,
        ));
        findings.section_rate_errors.push(rate_error);
        let mut row = metrics_row(name.clone(), &tm);
        row.extend([
            format!("{} / {}", m4(tfe.up.0), m4(tfe.down.0)),
            format!("{f1:.4}"),
            format!("{rate:.3} +- {rate_error:.3}"),
            format!("{fe_rate:.3}"),
        ]);
        table.row(row);
        let color = series.len() / 2;
        push_closed_form_and_fe(&mut series, &name, color, &r, &fe);
    }
    let plot = LinePlot {
        title: "Absolute tip displacement, type A vs type B (paper Figure 14), 6 km/h".into(),
        x_label: "time t (s)".into(),
        y_label: "tip displacement y2 + w(L) (m)".into(),
        series,
    };
    Ok(Section {
        markdown: format!(
            "## Cross-section (paper Figure 14)\n\nL = 5 m, 6 km/h, closed form with \
             {MANY_MODES} modes (solid) and FE (dashed), both at the same modal damping ratio. The decay rate is the \
             least-squares slope of ln|extremum| of the tip deflection relative to the root, \
             with its standard error (the extrema's scatter about the line): for one \
             dominant mode it is z w1.\n\n![section study](section.svg)\n\n{}\n",
            table.render()
        ),
        plots: vec![("section.svg".into(), plot)],
    })
}

/// Sensitivity to the unreported fixed-end mass m2, 4 km/h.
pub fn root_mass(model: &Model, findings: &mut Findings) -> Result<Section, Error> {
    let e = cases::paper_pulse(model, 4.0 * KMH_TO_M_PER_S)?;
    let mut header = METRIC_HEADER.to_vec();
    let ten_modes = format!("up / down, {MANY_MODES} modes (m)");
    header.extend([ten_modes.as_str(), "suspension f (Hz)"]);
    let mut table = MdTable::new(&header);
    let mut series = Vec::new();
    for m2 in ROOT_MASSES_KG {
        let m = cases::variant(model, |m| m.suspension.fixed_end_mass = m2);
        let r = cases::closed_form(&m, &e, 1)?;
        let r10 = cases::closed_form(&m, &e, MANY_MODES)?;
        let tm = TipMetrics::of(&r.time, &r.tip_abs);
        let t10 = TipMetrics::of(&r10.time, &r10.tip_abs);
        findings.root_mass.push((m2, tm.up.0, tm.down.0));
        findings.root_mass.push((m2, t10.up.0, t10.down.0));
        let f2 = (m.suspension.stiffness / m2).sqrt() / (2.0 * std::f64::consts::PI);
        let mut row = metrics_row(format!("m2 = {m2} kg"), &tm);
        row.push(format!("{} / {}", m4(t10.up.0), m4(t10.down.0)));
        row.push(format!("{f2:.3}"));
        table.row(row);
        series.push(Series {
            label: format!("m2 = {m2} kg"),
            x: r.time,
            y: r.tip_abs,
            dashed: false,
            color: series.len(),
        });
    }
    let plot = LinePlot {
        title: "Sensitivity to the unreported fixed-end mass m2, 4 km/h, 1 mode".into(),
        x_label: "time t (s)".into(),
        y_label: "tip displacement y2 + w(L) (m)".into(),
        series,
    };
    Ok(Section {
        markdown: format!(
            "## Sensitivity to the fixed-end mass m2\n\nThe paper does not report m2; the \
             model assumes 100 kg. 4 km/h, closed form, 1 mode as the paper (curves and \
             metrics) and {MANY_MODES} modes.\n\n\
             ![m2 sensitivity](root_mass.svg)\n\n{}\n",
            table.render()
        ),
        plots: vec![("root_mass.svg".into(), plot)],
    })
}

/// Wheel radii tried in the rapier sensitivity, m.
pub const WHEEL_RADII_M: [f64; 5] = [0.3, 0.375, 0.45, 0.55, 0.65];

/// Sensitivity of the rapier crossing to the unreported wheel radius, 6 km/h.
pub fn wheel_radius(model: &Model, findings: &mut Findings) -> Result<Section, Error> {
    use crate::chassis::{run_crossing, CrossingConfig};
    let speed = 6.0 * KMH_TO_M_PER_S;
    let mut table = MdTable::new(&[
        "wheel radius (m)",
        "first lobe peak (N)",
        "first lobe impulse (N s)",
        "landing peak (N)",
        "airborne (s)",
        "tip up / down, closed form 10 modes (m)",
        "tip up / down, FE (m)",
    ]);
    let mut series = Vec::new();
    for r in WHEEL_RADII_M {
        let m = cases::variant(model, |m| m.chassis.wheel_radius = r);
        let crossing = run_crossing(&m, &CrossingConfig::defaults(&m, cases::forward(speed)?))?;
        let f = &crossing.summary.front;
        let (cf, fe) = cases::run_both(&m, speed, Drive::Rapier, MANY_MODES, FeRequest::default())?;
        let (a, b) = (
            TipMetrics::of(&cf.time, &cf.tip_abs),
            TipMetrics::of(&fe.time, &fe.tip_abs),
        );
        findings.wheel_radius.push((r, f.peak_force_n, a.up.0));
        table.row(vec![
            format!("{r}"),
            format!("{:.0}", f.first_lobe_peak_n),
            format!("{:.1}", f.impulse_n_s),
            format!("{:.0}", f.peak_force_n),
            format!("{:.3}", f.airborne_s),
            format!("{} / {}", m4(a.up.0), m4(a.down.0)),
            format!("{} / {}", m4(b.up.0), m4(b.down.0)),
        ]);
        series.push(Series {
            label: format!("R = {r} m"),
            x: crossing.time.clone(),
            y: crossing
                .front
                .force_dynamic
                .iter()
                .map(|v| v / 1000.0)
                .collect(),
            dashed: false,
            color: series.len(),
        });
    }
    let plot = LinePlot {
        title: "rapier front-axle dynamic tyre force vs wheel radius, 6 km/h".into(),
        x_label: "time from first contact t (s)".into(),
        y_label: "front-axle dynamic force F_dyn (kN)".into(),
        series,
    };
    Ok(Section {
        markdown: format!(
            "## Sensitivity to the wheel radius (rapier)\n\nThe paper does not report the \
             wheel geometry; the model assumes R = 0.45 m. 6 km/h. A rigid circle meets the \
             block's edge sqrt(2 R h - h^2) before it, so the climb is longer and gentler for \
             larger wheels; after it the axle flies and lands. The headline figures are the \
             first lobe's peak and impulse (the climb); the landing peak, the largest force of \
             the run, is a short spike set by how the tyre's damper acts at touch-down (a \
             modelling detail, not a property of the crossing) and is kept in the table only. \
             Modelling choices that these figures rest on: the tyre is one radial \
             spring-damper on the enveloping circle (the section \"Tyre model uncertainty\" \
             measures a distributed radial-spring tyre and the damper's onset against it); the \
             forward-speed lock holds the \
             speed whatever the climb costs, so it absorbs the edge force's longitudinal \
             impulse instead of slowing the sprayer; and the centre of mass sits at axle height \
             (not reported), which keeps that longitudinal force from pitching the body.\n\n\
             ![wheel radius](wheel_radius.svg)\n\n{}\n",
            table.render()
        ),
        plots: vec![("wheel_radius.svg".into(), plot)],
    })
}
