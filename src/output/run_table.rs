//! The columns of a run's `timeseries.csv`: `t, force|accel, y1, y2, tip_rel, tip_abs` of the
//! method run (the paper's stage outputs: axle y1, eq. (7); root y2, eq. (10); the tip's
//! elastic and absolute displacement, eqs. (21)-(22)); with both methods, each method's
//! columns with its suffix (`y1_closed_form`, ..., `tip_abs_fe`).

use super::TableView;
use crate::closed_form::CascadeResponse;
use crate::fe::FeResponse;

/// Which responses a run's table shows.
#[derive(Debug, Clone, Copy)]
pub enum RunColumns<'a> {
    /// The closed form only.
    ClosedForm(&'a CascadeResponse),
    /// The FE model's columns (time and input from the closed form, which drives it).
    Fe(&'a CascadeResponse, &'a FeResponse),
    /// Both, suffixed `_closed_form` and `_fe`.
    Both(&'a CascadeResponse, &'a FeResponse),
}

/// The run's table, borrowed from its responses (written without copying).
pub fn run_timeseries_view(columns: RunColumns<'_>) -> TableView<'_> {
    let r = match columns {
        RunColumns::ClosedForm(r) | RunColumns::Fe(r, _) | RunColumns::Both(r, _) => r,
    };
    let mut t = TableView::new();
    t.push("t", &r.time);
    let input_name = if r.y1.is_some() { "force" } else { "accel" };
    t.push(input_name, &r.input);
    fn push_method<'a>(
        t: &mut TableView<'a>,
        suffix: &str,
        y1: &'a Option<Vec<f64>>,
        y2: &'a [f64],
        rel: &'a [f64],
        abs: &'a [f64],
    ) {
        if let Some(y1) = y1 {
            t.push(format!("y1{suffix}"), y1);
        }
        t.push(format!("y2{suffix}"), y2);
        t.push(format!("tip_rel{suffix}"), rel);
        t.push(format!("tip_abs{suffix}"), abs);
    }
    match columns {
        RunColumns::Fe(_, f) => push_method(&mut t, "", &f.y1, &f.y2, &f.tip_rel, &f.tip_abs),
        RunColumns::Both(r, f) => {
            push_method(&mut t, "_closed_form", &r.y1, &r.y2, &r.tip_rel, &r.tip_abs);
            push_method(&mut t, "_fe", &f.y1, &f.y2, &f.tip_rel, &f.tip_abs);
        }
        RunColumns::ClosedForm(r) => push_method(&mut t, "", &r.y1, &r.y2, &r.tip_rel, &r.tip_abs),
    }
    t
}
