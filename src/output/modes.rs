//! The terminal text of `boomdyn modes`: the FE natural frequencies beside the closed form's,
//! with their relative errors ([`crate::fe::FrequencyTable`]).

use std::fmt::Write;

use crate::fe::FrequencyTable;
use crate::model::Model;

/// Formats the frequency table of `model` at `elements` elements for a terminal.
pub fn format_modes_text(model: &Model, elements: usize, table: &FrequencyTable) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} ({}): {} elements",
        model.name, model.source, elements
    );
    let _ = writeln!(out, "mode  closed form Hz        FE Hz   rel. error");
    for r in &table.modes {
        let _ = writeln!(
            out,
            "{:>4}  {:>14.6}  {:>11.6}  {:>+11.3e}",
            r.index, r.closed_form_hz, r.fe_hz, r.rel_error
        );
    }
    out
}
