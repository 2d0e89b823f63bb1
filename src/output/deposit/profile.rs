//! The lateral CV profile: `cv_along` (CV along the track at each lateral cell of the treated
//! zone) against y, with `cv_field` as a dashed reference, as an SVG (plotters) and as a PNG
//! drawn like the heat map's (own raster and 5 x 7 font, no system font).

use plotters::prelude::*;

use super::font::{text_width, Raster};
use super::heatmap::{nice_step, ticks};
use crate::deposit::Deposit;

const PNG_WIDTH: usize = 900;
const PNG_HEIGHT: usize = 420;
const PNG_LEFT: usize = 90;
const PNG_TOP: usize = 60;
const PNG_PLOT_W: usize = 780;
const PNG_PLOT_H: usize = 300;
const BLACK_RGB: [u8; 3] = [0, 0, 0];
const BLUE_RGB: [u8; 3] = [0, 0, 255];
const RED_RGB: [u8; 3] = [255, 0, 0];

/// The profile's points `(y, CV %)`, `cv_field` in %, and the axes' ranges.
struct ProfileData {
    points: Vec<(f64, f64)>,
    field_cv: f64,
    top: f64,
    y_range: (f64, f64),
}

impl ProfileData {
    fn new(d: &Deposit) -> Self {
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
        Self {
            points,
            field_cv,
            top,
            y_range: (d.treated.lateral_from_m, d.treated.lateral_to_m),
        }
    }
}

/// Decimals that show a tick step.
fn decimals(step: f64) -> usize {
    (-step.log10().floor()).max(0.0) as usize
}

/// Draws a 2-px line from `a` to `b` (pixel coordinates), dashed if `dash` is given
/// (`(on, off)` px).
fn line(img: &mut Raster, a: (f64, f64), b: (f64, f64), c: [u8; 3], dash: Option<(f64, f64)>) {
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let n = len.ceil().max(1.0) as usize;
    for i in 0..=n {
        let s = i as f64 / n as f64;
        if let Some((on, off)) = dash {
            if (s * len) % (on + off) >= on {
                continue;
            }
        }
        let x = a.0 + s * (b.0 - a.0);
        let y = a.1 + s * (b.1 - a.1);
        img.fill(x.round() as usize, y.round() as usize, 2, 2, c);
    }
}

/// The profile plot as a PNG file.
pub fn cv_profile_png(deposit: &Deposit, title: &str) -> Vec<u8> {
    let p = ProfileData::new(deposit);
    let (y_lo, y_hi) = p.y_range;
    let span = (y_hi - y_lo).max(f64::MIN_POSITIVE);
    let px = |y: f64| PNG_LEFT as f64 + (y - y_lo) / span * PNG_PLOT_W as f64;
    let py = |cv: f64| PNG_TOP as f64 + (1.0 - cv / p.top) * PNG_PLOT_H as f64;
    let mut img = Raster::new(PNG_WIDTH, PNG_HEIGHT);
    let (l, t, w, h) = (PNG_LEFT, PNG_TOP, PNG_PLOT_W, PNG_PLOT_H);
    img.fill(l - 1, t - 1, w + 2, 1, BLACK_RGB);
    img.fill(l - 1, t + h, w + 2, 1, BLACK_RGB);
    img.fill(l - 1, t - 1, 1, h + 2, BLACK_RGB);
    img.fill(l + w, t - 1, 1, h + 2, BLACK_RGB);
    let x_dec = decimals(nice_step(y_hi - y_lo));
    for y in ticks(y_lo, y_hi) {
        let x = (px(y).round() as usize).min(l + w);
        img.fill(x, t + h, 1, 6, BLACK_RGB);
        let label = format!("{y:.x_dec$}");
        let half = text_width(&label, 2) / 2;
        img.text(x.saturating_sub(half), t + h + 10, &label, 2, BLACK_RGB);
    }
    let cv_dec = decimals(nice_step(p.top));
    for cv in ticks(0.0, p.top) {
        let y = (py(cv).round() as usize).clamp(t, t + h);
        img.fill(l - 6, y, 6, 1, BLACK_RGB);
        let label = format!("{cv:.cv_dec$}");
        img.text(
            l.saturating_sub(10 + text_width(&label, 2)),
            y.saturating_sub(7),
            &label,
            2,
            BLACK_RGB,
        );
    }
    line(
        &mut img,
        (px(y_lo), py(p.field_cv)),
        (px(y_hi), py(p.field_cv)),
        RED_RGB,
        Some((6.0, 4.0)),
    );
    for pair in p.points.windows(2) {
        line(
            &mut img,
            (px(pair[0].0), py(pair[0].1)),
            (px(pair[1].0), py(pair[1].1)),
            BLUE_RGB,
            None,
        );
    }
    let xl = "LATERAL POSITION Y, M (TREATED ZONE)";
    img.text(
        l + w / 2 - text_width(xl, 2) / 2,
        t + h + 34,
        xl,
        2,
        BLACK_RGB,
    );
    img.text(8, t - 22, "CV ALONG THE TRACK, %", 2, BLACK_RGB);
    img.text(8, 8, title, 2, BLACK_RGB);
    // legend, above the plot on the right (the cv_field line runs near the top)
    let (lx, ly) = (l + w - 420, t - 22);
    img.fill(lx, ly + 6, 24, 2, BLUE_RGB);
    img.text(lx + 30, ly, "CV_ALONG(Y)", 2, BLACK_RGB);
    let fx = lx + 30 + text_width("CV_ALONG(Y)", 2) + 16;
    line(
        &mut img,
        (fx as f64, (ly + 6) as f64),
        ((fx + 24) as f64, (ly + 6) as f64),
        RED_RGB,
        Some((6.0, 4.0)),
    );
    let fl = format!("CV_FIELD {:.3} %", p.field_cv);
    img.text(fx + 30, ly, &fl, 2, BLACK_RGB);
    img.to_png()
}

/// The profile plot as an SVG document.
pub fn cv_profile_svg(deposit: &Deposit, title: &str) -> Result<String, String> {
    let ProfileData {
        points,
        field_cv,
        top,
        y_range: (y_lo, y_hi),
    } = ProfileData::new(deposit);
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
