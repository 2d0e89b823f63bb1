//! Outputs of `boomdyn deposit`: `deposit.csv` (the dose grid, wide), the field heat map
//! (`field.svg`, `field.png`), the lateral CV profile (`cv_profile.svg`, `cv_profile.png`) and
//! `summary.json`,
//! written through the shared atomic folder writer ([`crate::output::write_folder`]).

mod font;
mod heatmap;
mod profile;
mod table;
mod text;

pub use heatmap::field_pictures;
pub use profile::{cv_profile_png, cv_profile_svg};
pub use table::deposit_csv;
pub use text::format_deposit_text;

use crate::deposit::{Deposit, DepositSummary};

/// Every output file of a deposit: `(name, bytes)`.
pub fn deposit_files(
    deposit: &Deposit,
    summary: &DepositSummary,
) -> Result<Vec<(&'static str, Vec<u8>)>, crate::error::Error> {
    let title = format!(
        "Spray deposit, {:.1} km/h, {} nozzles, {} pattern: cv_field {:.2} %",
        summary.speed_kmh,
        summary.nozzles,
        summary.settings.pattern,
        100.0 * summary.cv_field
    );
    let (png, svg) = field_pictures(deposit, &title);
    let profile_title = "Lateral CV profile (CV along the track at each y)";
    let profile_png = cv_profile_png(deposit, profile_title);
    let profile =
        cv_profile_svg(deposit, profile_title).map_err(|message| crate::error::Error::Write {
            path: "cv_profile.svg".into(),
            source: std::io::Error::other(message),
        })?;
    Ok(vec![
        ("deposit.csv", deposit_csv(&deposit.field)),
        ("field.svg", svg.into_bytes()),
        ("field.png", png),
        ("cv_profile.svg", profile.into_bytes()),
        ("cv_profile.png", profile_png),
        (
            "summary.json",
            serde_json::to_string_pretty(summary)
                .expect("summary serialises")
                .into_bytes(),
        ),
    ])
}
