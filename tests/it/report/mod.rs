//! The validation report: the committed REPORT.md is what the code generates.

mod validation_report;
