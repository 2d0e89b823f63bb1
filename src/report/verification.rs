//! Verification tables: FE modes against the closed form and their convergence order, FE
//! transients against the closed-form series, the three integrators against each other, and
//! the coupled model against the one-way cascade.

use super::cases::{self, Drive, TipMetrics, MANY_MODES};
use super::markdown::{m4, opt_or_undefined, sci, MdTable};
use super::Section;
use crate::error::Error;
use crate::fe::{frequency_table, Coupling, DampingModel, MassKind, Solver};
use crate::metrics::{response_agreement, ResponseAgreement};
use crate::model::{Model, KMH_TO_M_PER_S};

/// Element counts of the convergence table.
pub const CONVERGENCE_ELEMENTS: [usize; 4] = [5, 10, 20, 40];

/// Newmark step of the FE-vs-closed-form transient table, s: 10 modes reach ~300 Hz, which
/// need this step to be resolved (the report's other runs use 1 ms).
pub const TRANSIENT_DT: f64 = 1e-4;

/// The agreement of two tip histories of one grid; a measure a constant response leaves
/// undefined is `None` (shown as "undefined"), never a panic. Histories of different lengths
/// (two runs that should share a grid) are a numerical error.
pub fn agreement_of(reference: &[f64], candidate: &[f64]) -> Result<ResponseAgreement, Error> {
    response_agreement(reference, candidate).map_err(|e| {
        Error::Numerical(crate::error::NumericalError::Diverged {
            time: 0.0,
            step: 0,
            detail: format!("the two tip histories compared in the report: {e}"),
        })
    })
}

/// FE modes vs closed form, and the observed convergence order.
pub fn modes(model: &Model) -> Result<Section, Error> {
    let table40 = frequency_table(model, 40, MassKind::Consistent, MANY_MODES)?;
    let mut t = MdTable::new(&[
        "mode",
        "closed form (Hz)",
        "FE, 40 elements (Hz)",
        "rel. error",
    ]);
    for r in &table40.modes {
        t.row(vec![
            r.index.to_string(),
            format!("{:.6}", r.closed_form_hz),
            format!("{:.6}", r.fe_hz),
            sci(r.rel_error),
        ]);
    }
    let errors: Vec<Vec<f64>> = CONVERGENCE_ELEMENTS
        .iter()
        .map(|&n| {
            frequency_table(model, n, MassKind::Consistent, 3)
                .map(|f| f.modes.iter().map(|r| r.rel_error.abs()).collect())
        })
        .collect::<Result<_, _>>()?;
    let mut c = MdTable::new(&[
        "elements N -> 2N",
        "order, mode 1",
        "order, mode 2",
        "order, mode 3",
    ]);
    for k in 0..CONVERGENCE_ELEMENTS.len() - 1 {
        let mut row = vec![format!(
            "{} -> {}",
            CONVERGENCE_ELEMENTS[k],
            CONVERGENCE_ELEMENTS[k + 1]
        )];
        for (coarse, fine) in errors[k].iter().zip(&errors[k + 1]) {
            row.push(format!("{:.2}", (coarse / fine).log2()));
        }
        c.row(row);
    }
    Ok(Section {
        markdown: format!(
            "## Verification: modes\n\nFE (Hermite cubic, consistent mass) against the \
             closed-form roots of cos(bL) cosh(bL) = -1, type A, L = 5 m (`boomdyn modes`).\n\n{}\n\
             Observed order log2(e_N / e_2N) of the frequency error (expected 4):\n\n{}\n",
            t.render(),
            c.render()
        ),
        plots: vec![],
    })
}

/// FE one-way transients against the closed-form series (1 and 10 modes), same damping.
pub fn transients(model: &Model) -> Result<Section, Error> {
    let mut t = MdTable::new(&[
        "speed (km/h)",
        "closed-form modes",
        "correlation",
        "max abs diff / peak",
        "peak rel. error",
    ]);
    // modal damping on the FE side: every mode at the model's ratio, as the closed form
    let fe = cases::fe_request(Solver::Newmark, Coupling::OneWay, DampingModel::Modal);
    for v in super::studies::SPEEDS_KMH {
        for modes in [1, MANY_MODES] {
            let (cf, f) = cases::run_both_at(
                model,
                v * KMH_TO_M_PER_S,
                Drive::Pulse,
                modes,
                fe,
                TRANSIENT_DT,
            )?;
            let a = agreement_of(&cf.tip_abs, &f.tip_abs)?;
            t.row(vec![
                format!("{v}"),
                modes.to_string(),
                opt_or_undefined(a.correlation, |r| format!("{r:.6}")),
                opt_or_undefined(a.max_abs_diff_over_peak, sci),
                opt_or_undefined(a.peak_rel_error, sci),
            ]);
        }
    }
    Ok(Section {
        markdown: format!(
            "## Verification: FE against the closed-form series\n\nOne-way FE (40 elements, \
             Newmark, dt = {TRANSIENT_DT} s, modal damping 0.12 on every mode) against the \
             closed form with 1 mode (the paper) and {MANY_MODES} modes, absolute tip, paper's \
             pulse. With 10 modes the two agree to the Newmark step error; with 1 mode the gap \
             is the paper's modal truncation.\n\n{}\n",
            t.render()
        ),
        plots: vec![],
    })
}

/// Newmark vs HHT vs diffsol, and coupled vs one-way.
pub fn solvers_and_coupling(model: &Model) -> Result<Section, Error> {
    let speed = 4.0 * KMH_TO_M_PER_S;
    let rayleigh = DampingModel::default();
    let (_, reference) = cases::run_both(
        model,
        speed,
        Drive::Pulse,
        1,
        cases::fe_request(Solver::diffsol(), Coupling::OneWay, rayleigh),
    )?;
    let mut t = MdTable::new(&[
        "integrator",
        "tip up (m)",
        "tip down (m)",
        "max abs diff / peak vs diffsol",
    ]);
    for (name, solver) in [
        ("Newmark (average acceleration), dt = 1 ms", Solver::Newmark),
        ("HHT-alpha (default alpha), dt = 1 ms", Solver::hht()),
        ("diffsol ESDIRK34, rtol 1e-9", Solver::diffsol()),
    ] {
        let (_, f) = cases::run_both(
            model,
            speed,
            Drive::Pulse,
            1,
            cases::fe_request(solver, Coupling::OneWay, rayleigh),
        )?;
        let m = TipMetrics::of(&f.time, &f.tip_abs);
        let a = agreement_of(&reference.tip_abs, &f.tip_abs)?;
        t.row(vec![
            name.into(),
            m4(m.up.0),
            m4(m.down.0),
            opt_or_undefined(a.max_abs_diff_over_peak, sci),
        ]);
    }
    let mut c = MdTable::new(&[
        "speed (km/h)",
        "one-way tip up / down (m)",
        "coupled tip up / down (m)",
        "coupled / one-way peak",
    ]);
    for v in super::studies::SPEEDS_KMH {
        let s = v * KMH_TO_M_PER_S;
        let (_, one) = cases::run_both(
            model,
            s,
            Drive::Pulse,
            1,
            cases::fe_request(Solver::Newmark, Coupling::OneWay, rayleigh),
        )?;
        let (_, two) = cases::run_both(
            model,
            s,
            Drive::Pulse,
            1,
            cases::fe_request(Solver::Newmark, Coupling::Coupled, rayleigh),
        )?;
        let (a, b) = (
            TipMetrics::of(&one.time, &one.tip_abs),
            TipMetrics::of(&two.time, &two.tip_abs),
        );
        let peak = |m: &TipMetrics| m.up.0.max(-m.down.0);
        c.row(vec![
            format!("{v}"),
            format!("{} / {}", m4(a.up.0), m4(a.down.0)),
            format!("{} / {}", m4(b.up.0), m4(b.down.0)),
            format!("{:.3}", peak(&b) / peak(&a)),
        ]);
    }
    let boom_mass = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
    let mut r = MdTable::new(&[
        "m2 (kg)",
        "one-way, m2 + booms: tip up / down (m)",
        "coupled: tip up / down (m)",
        "coupled / one-way (booms in m2) peak",
    ]);
    for m2 in COUPLING_ROOT_MASSES_KG {
        let (one, two) = coupled_and_one_way_with_booms(model, m2)?;
        let peak = |m: &TipMetrics| m.up.0.max(-m.down.0);
        r.row(vec![
            format!("{m2}"),
            format!("{} / {}", m4(one.up.0), m4(one.down.0)),
            format!("{} / {}", m4(two.up.0), m4(two.down.0)),
            format!("{:.3}", peak(&two) / peak(&one)),
        ]);
    }
    Ok(Section {
        markdown: format!(
            "## Verification: integrators\n\nOne-way FE, 40 elements, Rayleigh 0.12 at modes 1 \
             and 2, 4 km/h pulse.\n\n{}\n\n## Coupled against one-way\n\nThe coupled model \
             solves axle, suspension and both booms as one system: the booms' {:.1} kg (against \
             m2 = {} kg) load the suspension, which the paper's one-way cascade ignores. Mass \
             bookkeeping: the paper's m1 is the front axle's share of the whole sprayer, booms \
             and m2 included, so the coupled axle's own mass is m1 - m2 - 2 rho A L and the \
             chain's total is m1. FE, 40 elements per boom, Newmark, dt = 1 ms, paper's pulse \
             at 4/6/8 km/h.\n\n{}\n\n\
             Part of the coupled model's lower tip is the booms' mass that the one-way model \
             leaves out of m2. The fair one-way comparison puts the booms in m2 (m2 + 2 rho A \
             L): the ratio below, per m2, is what the coupling itself does (the suspension's \
             feedback on the axle and the booms' elastic inertia on the root). 4 km/h pulse, FE, 40 elements, Newmark, dt = 1 ms, modal damping 0.12 on \
             every mode (checked against an exact modal coupled system by \
             tests/it/report/coupling_ratio.rs).\n\n{}\n",
            t.render(),
            boom_mass,
            model.suspension.fixed_end_mass,
            c.render(),
            r.render()
        ),
        plots: vec![],
    })
}

/// Fixed-end masses of the coupled-against-one-way (booms in m2) comparison, kg.
pub const COUPLING_ROOT_MASSES_KG: [f64; 5] = [25.0, 50.0, 100.0, 200.0, 400.0];

/// The one-way model with the booms' mass in m2 (`m2 + 2 rho A L`) and the coupled model with
/// m2 (axle `m1 - m2 - 2 rho A L`), tip metrics, at 4 km/h under the paper's pulse: FE, 40
/// elements, Newmark, dt = 1 ms, modal damping (the closed form's per-mode ratios).
pub fn coupled_and_one_way_with_booms(
    model: &Model,
    root_mass_kg: f64,
) -> Result<(TipMetrics, TipMetrics), Error> {
    let speed = 4.0 * KMH_TO_M_PER_S;
    let booms = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
    let modal = DampingModel::Modal;
    let one_way_model = cases::variant(model, |m| {
        m.suspension.fixed_end_mass = root_mass_kg + booms;
    });
    let coupled_model = cases::variant(model, |m| m.suspension.fixed_end_mass = root_mass_kg);
    let (_, one) = cases::run_both(
        &one_way_model,
        speed,
        Drive::Pulse,
        1,
        cases::fe_request(Solver::Newmark, Coupling::OneWay, modal),
    )?;
    let (_, two) = cases::run_both(
        &coupled_model,
        speed,
        Drive::Pulse,
        1,
        cases::fe_request(Solver::Newmark, Coupling::Coupled, modal),
    )?;
    Ok((
        TipMetrics::of(&one.time, &one.tip_abs),
        TipMetrics::of(&two.time, &two.tip_abs),
    ))
}
