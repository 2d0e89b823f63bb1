//! `deposit.csv`: the dose grid as a wide table. One line per row along the track: first
//! `x_m` (the row's centre, m from the nozzle line at the record's start), then one column per
//! lateral cell, headed `y=<cell centre, m>` in increasing y; values in L/m^2.

use std::fmt::Write as _;

use crate::deposit::DepositField;

/// The grid as CSV text.
pub fn deposit_csv(field: &DepositField) -> Vec<u8> {
    let mut s = String::with_capacity((field.rows + 1) * (field.cols + 1) * 13);
    s.push_str("x_m");
    for j in 0..field.cols {
        let _ = write!(s, ",y={:.4}", field.y_center_m(j));
    }
    s.push('\n');
    for k in 0..field.rows {
        let _ = write!(s, "{:.4}", field.x_center_m(k));
        for v in field.row(k) {
            let _ = write!(s, ",{v:.6e}");
        }
        s.push('\n');
    }
    s.into_bytes()
}
