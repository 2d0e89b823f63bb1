//! The lateral CV profile: `cv_along` (CV along the track at each lateral cell of the treated
//! zone) against y, with `cv_field` as a dashed reference, as an SVG (plotters).

use plotters::prelude::*;

use crate::deposit::Deposit;

/// The profile plot as an SVG document.
pub fn cv_profile_svg(deposit: &Deposit, title: &str) -> Result<String, String> {
    let d = deposit;
    let f = &d.field;
    let (c0, _) = d.treated_cols;
    let points: Vec<(f64, f64)> = d
        .metrics
        .cv_along_profile
        .iter()
        .enumerate()
        .map(|(j, cv)| (f.y_center_m(c0 + j), 100.0 * cv))
        .collect();
    let field_cv = 100.0 * d.metrics.cv_field;
    let top = points
        .iter()
        .map(|p| p.1)
        .fold(field_cv, f64::max)
        .max(1e-3)
        * 1.1;
    let (y_lo, y_hi) = (d.treated.lateral_from_m, d.treated.lateral_to_m);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(y_lo..y_hi, 0.0..top)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("lateral position y, m (treated zone)")
            .y_desc("CV along the track, %")
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(points, &BLUE))
            .map_err(e)?
            .label("cv_along(y)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(DashedLineSeries::new(
                vec![(y_lo, field_cv), (y_hi, field_cv)],
                6,
                4,
                RED.into(),
            ))
            .map_err(e)?
            .label(format!("cv_field = {field_cv:.3} %"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    Ok(svg)
}
