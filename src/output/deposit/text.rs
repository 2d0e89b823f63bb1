//! The terminal summary of `boomdyn deposit`.

use crate::deposit::DepositSummary;

/// A few lines for the terminal.
pub fn format_deposit_text(s: &DepositSummary) -> String {
    let mut out = format!(
        "deposit from {}\n{} nozzles, {:.2} km/h, nominal dose {:.5} L/m^2 ({:.1} L/ha)\n\
         treated span: y {:+.3}..{:+.3} m ({} swaths) x {:.3} m along the track\n\
         cv_field {:.3} %   cv_across {:.3}/{:.3}/{:.3} %   cv_along {:.3}/{:.3}/{:.3} % (min/mean/max)\n\
         dose ratio {:.4}..{:.4}   within 10 %: {:.1} %   within 25 %: {:.1} %\n\
         conservation: applied {:.6} L, deposited {:.6} L (relative {:+.2e})\n",
        s.source,
        s.nozzles,
        s.speed_kmh,
        s.nominal_dose.l_per_m2,
        s.nominal_dose.l_per_ha,
        s.treated_span.lateral_from_m,
        s.treated_span.lateral_to_m,
        s.treated_span.swaths,
        s.treated_span.length_m,
        100.0 * s.cv_field,
        100.0 * s.cv_across.min,
        100.0 * s.cv_across.mean,
        100.0 * s.cv_across.max,
        100.0 * s.cv_along.min,
        100.0 * s.cv_along.mean,
        100.0 * s.cv_along.max,
        s.dose_ratio.min,
        s.dose_ratio.max,
        100.0 * s.within_10_percent,
        100.0 * s.within_25_percent,
        s.conservation.applied_l,
        s.conservation.deposited_l,
        s.conservation.relative_error,
    );
    if !s.ground_contacts.is_empty() {
        out.push_str(&format!(
            "{} ground contact(s): see warnings\n",
            s.ground_contacts.len()
        ));
    }
    out
}
