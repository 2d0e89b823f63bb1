//! The validation report: the committed REPORT.md is what the code generates.

mod coupling_ratio;
mod multibody_deposit;
mod validation_report;
