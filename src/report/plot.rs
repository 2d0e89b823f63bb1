//! Line plots as SVG (plotters), for the validation report: labelled axes with units, a
//! legend, deterministic output (same data, same bytes).

use plotters::prelude::*;

/// One curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Dashed line (e.g. for a second method on the same case).
    pub dashed: bool,
    /// Colour index into the palette: curves of the same case share a colour.
    pub color: usize,
}

/// A line plot.
#[derive(Debug, Clone)]
pub struct LinePlot {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
}

/// Largest number of points drawn per curve; longer curves are thinned keeping each bucket's
/// minimum and maximum, so peaks survive.
const MAX_POINTS: usize = 1200;

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(127, 127, 127),
];

fn thin(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    if x.len() <= MAX_POINTS {
        return x.iter().copied().zip(y.iter().copied()).collect();
    }
    let buckets = MAX_POINTS / 2;
    let per = x.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(2 * buckets + 1);
    for start in (0..x.len()).step_by(per) {
        let end = (start + per).min(x.len());
        let (mut lo, mut hi) = (start, start);
        for k in start..end {
            if y[k] < y[lo] {
                lo = k;
            }
            if y[k] > y[hi] {
                hi = k;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((x[a], y[a]));
        if b != a {
            out.push((x[b], y[b]));
        }
    }
    out
}

impl LinePlot {
    /// Renders the plot as an SVG document.
    pub fn to_svg(&self) -> Result<String, String> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (900, 520)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
            for s in &self.series {
                for (&x, &y) in s.x.iter().zip(&s.y) {
                    x0 = x0.min(x);
                    x1 = x1.max(x);
                    y0 = y0.min(y);
                    y1 = y1.max(y);
                }
            }
            if x0 >= x1 {
                x1 = x0 + 1.0;
            }
            let pad = 0.08 * (y1 - y0).max(1e-12);
            let (y0, y1) = (y0 - pad, y1 + pad);
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 22))
                .margin(12)
                .x_label_area_size(48)
                .y_label_area_size(78)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .label_style(("sans-serif", 15))
                .axis_desc_style(("sans-serif", 17))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(|e| e.to_string())?;
            for s in &self.series {
                let color = PALETTE[s.color % PALETTE.len()];
                let points = thin(&s.x, &s.y);
                let style = color.stroke_width(2);
                let drawn = if s.dashed {
                    chart.draw_series(DashedLineSeries::new(points, 8, 5, style))
                } else {
                    chart.draw_series(LineSeries::new(points, style))
                };
                let dashed = s.dashed;
                drawn
                    .map_err(|e| e.to_string())?
                    .label(s.label.clone())
                    .legend(
                        move |(x, y)| -> DynElement<'static, SVGBackend, (i32, i32)> {
                            let ends = vec![(x, y), (x + 24, y)];
                            if dashed {
                                plotters::element::DashedPathElement::new(
                                    ends,
                                    6,
                                    4,
                                    color.stroke_width(3),
                                )
                                .into_dyn()
                            } else {
                                PathElement::new(ends, color.stroke_width(3)).into_dyn()
                            }
                        },
                    );
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.9))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| e.to_string())?;
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(svg)
    }
}
