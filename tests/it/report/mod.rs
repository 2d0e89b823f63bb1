//! The validation report: the committed REPORT.md is what the code generates.

mod coupling_ratio;
mod validation_report;
