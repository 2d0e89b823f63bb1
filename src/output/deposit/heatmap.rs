//! The field picture: a heat map of the dose over the ground (x along the track to the right,
//! y across it upwards), a diverging colour scale centred on the nominal dose (white), ticks
//! in L/m^2 with the nominal dose marked, and the treated zone's edges dashed. Written as a
//! PNG (own 5 x 7 font, no system font needed) and as an SVG (the same raster embedded,
//! vector axes and text); same data, same bytes.

use std::fmt::Write as _;

use super::font::{text_width, Raster};
use crate::deposit::Deposit;

const WIDTH: usize = 1000;
const HEIGHT: usize = 560;
const LEFT: usize = 90;
const TOP: usize = 50;
const PLOT_W: usize = 760;
const PLOT_H: usize = 420;
const BAR_X: usize = 880;
const BAR_W: usize = 24;
const BLACK: [u8; 3] = [0, 0, 0];

/// Colour-scale half-spans tried, as a fraction of the nominal dose.
const SPANS: [f64; 7] = [0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0];

/// Five-point diverging map (ColorBrewer RdBu reversed: blue under, red over nominal).
const MAP: [[f64; 3]; 5] = [
    [5.0, 48.0, 97.0],
    [67.0, 147.0, 195.0],
    [247.0, 247.0, 247.0],
    [214.0, 96.0, 77.0],
    [103.0, 0.0, 31.0],
];

fn colour(t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let w = t - i as f64;
    let mut c = [0u8; 3];
    for (k, v) in c.iter_mut().enumerate() {
        *v = (MAP[i][k] + w * (MAP[i + 1][k] - MAP[i][k])).round() as u8;
    }
    c
}

pub(super) fn nice_step(range: f64) -> f64 {
    let raw = range / 6.0;
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * p)
}

pub(super) fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let step = nice_step(hi - lo);
    let mut t = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while t <= hi + 1e-9 * step {
        out.push(if t.abs() < 1e-12 * step { 0.0 } else { t });
        t += step;
    }
    out
}

/// The picture's geometry and scale, shared by the PNG and the SVG.
struct Picture {
    plot: Raster,
    x_range: (f64, f64),
    y_range: (f64, f64),
    ratio_range: (f64, f64),
    nominal: f64,
    zone: (f64, f64),
    title: String,
}

impl Picture {
    fn new(d: &Deposit, title: &str) -> Self {
        let f = &d.field;
        let m = &d.metrics;
        let deviation = (m.dose_ratio.max - 1.0).max(1.0 - m.dose_ratio.min);
        let span = SPANS
            .iter()
            .copied()
            .find(|&s| s >= deviation)
            .unwrap_or(2.0);
        let ratio_range = ((1.0 - span).max(0.0), 1.0 + span);
        let mut plot = Raster::new(PLOT_W, PLOT_H);
        for py in 0..PLOT_H {
            // top pixel = largest y
            let j0 = (PLOT_H - 1 - py) * f.cols / PLOT_H;
            let j1 = ((PLOT_H - py) * f.cols / PLOT_H).max(j0 + 1);
            for px in 0..PLOT_W {
                let k0 = px * f.rows / PLOT_W;
                let k1 = ((px + 1) * f.rows / PLOT_W).max(k0 + 1);
                let mut sum = 0.0;
                for k in k0..k1 {
                    sum += f.row(k)[j0..j1].iter().sum::<f64>();
                }
                let ratio = sum / ((k1 - k0) * (j1 - j0)) as f64 / d.nominal_dose_l_per_m2;
                let t = (ratio - ratio_range.0) / (ratio_range.1 - ratio_range.0);
                plot.set(px, py, colour(t));
            }
        }
        Self {
            plot,
            x_range: (0.0, f.rows as f64 * f.dx_m),
            y_range: (f.y0_m, f.y0_m + f.cols as f64 * f.dy_m),
            ratio_range,
            nominal: d.nominal_dose_l_per_m2,
            zone: (d.treated.lateral_from_m, d.treated.lateral_to_m),
            title: title.to_string(),
        }
    }

    fn px_of_x(&self, x: f64) -> usize {
        LEFT + ((x - self.x_range.0) / (self.x_range.1 - self.x_range.0) * PLOT_W as f64)
            .round()
            .clamp(0.0, PLOT_W as f64) as usize
    }

    fn py_of_y(&self, y: f64) -> usize {
        TOP + ((self.y_range.1 - y) / (self.y_range.1 - self.y_range.0) * PLOT_H as f64)
            .round()
            .clamp(0.0, PLOT_H as f64) as usize
    }

    fn py_of_ratio(&self, r: f64) -> usize {
        let (lo, hi) = self.ratio_range;
        TOP + ((hi - r) / (hi - lo) * PLOT_H as f64)
            .round()
            .clamp(0.0, PLOT_H as f64) as usize
    }

    /// Colour-bar ticks: (ratio, label).
    fn bar_ticks(&self) -> Vec<(f64, String)> {
        let (lo, hi) = self.ratio_range;
        [lo, 0.5 * (lo + 1.0), 1.0, 0.5 * (1.0 + hi), hi]
            .iter()
            .map(|&r| (r, format!("{:.4}", r * self.nominal)))
            .collect()
    }

    fn png(&self) -> Vec<u8> {
        let mut img = Raster::new(WIDTH, HEIGHT);
        for y in 0..PLOT_H {
            let src = &self.plot.rgb[3 * y * PLOT_W..3 * (y + 1) * PLOT_W];
            let i = 3 * ((TOP + y) * WIDTH + LEFT);
            img.rgb[i..i + 3 * PLOT_W].copy_from_slice(src);
        }
        // frame
        img.fill(LEFT - 1, TOP - 1, PLOT_W + 2, 1, BLACK);
        img.fill(LEFT - 1, TOP + PLOT_H, PLOT_W + 2, 1, BLACK);
        img.fill(LEFT - 1, TOP - 1, 1, PLOT_H + 2, BLACK);
        img.fill(LEFT + PLOT_W, TOP - 1, 1, PLOT_H + 2, BLACK);
        // treated zone, dashed
        for y in [self.zone.0, self.zone.1] {
            let py = self.py_of_y(y);
            for px in (LEFT..LEFT + PLOT_W).step_by(12) {
                img.fill(px, py, 6, 1, BLACK);
            }
        }
        for x in ticks(self.x_range.0, self.x_range.1) {
            let px = self.px_of_x(x);
            img.fill(px, TOP + PLOT_H, 1, 6, BLACK);
            let label = format!("{x}");
            img.text(
                px.saturating_sub(text_width(&label, 2) / 2),
                TOP + PLOT_H + 10,
                &label,
                2,
                BLACK,
            );
        }
        for y in ticks(self.y_range.0, self.y_range.1) {
            let py = self.py_of_y(y);
            img.fill(LEFT - 6, py, 6, 1, BLACK);
            let label = format!("{y}");
            img.text(
                LEFT - 10 - text_width(&label, 2),
                py.saturating_sub(7),
                &label,
                2,
                BLACK,
            );
        }
        let xl = "DISTANCE ALONG THE TRACK X, M";
        img.text(
            LEFT + PLOT_W / 2 - text_width(xl, 2) / 2,
            TOP + PLOT_H + 34,
            xl,
            2,
            BLACK,
        );
        img.text(8, TOP - 22, "LATERAL Y, M", 2, BLACK);
        img.text(LEFT, 10, &self.title, 2, BLACK);
        // colour bar
        for py in 0..PLOT_H {
            let t = 1.0 - (py as f64 + 0.5) / PLOT_H as f64;
            img.fill(BAR_X, TOP + py, BAR_W, 1, colour(t));
        }
        for (r, label) in self.bar_ticks() {
            let py = self.py_of_ratio(r);
            let nominal = (r - 1.0).abs() < 1e-12;
            img.fill(
                BAR_X - if nominal { 6 } else { 0 },
                py,
                BAR_W + 6 + if nominal { 6 } else { 0 },
                if nominal { 2 } else { 1 },
                BLACK,
            );
            img.text(BAR_X + BAR_W + 8, py.saturating_sub(3), &label, 1, BLACK);
            if nominal {
                img.text(BAR_X + BAR_W + 8, py + 6, "NOMINAL", 1, BLACK);
            }
        }
        img.text(BAR_X - 30, TOP - 22, "DOSE, L/M^2", 1, BLACK);
        img.to_png()
    }

    fn svg(&self) -> String {
        let mut s = String::new();
        let _ = write!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{HEIGHT}\" \
             viewBox=\"0 0 {WIDTH} {HEIGHT}\" font-family=\"sans-serif\" font-size=\"13\">\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
             <text x=\"{LEFT}\" y=\"28\" font-size=\"16\">{}</text>\n\
             <image x=\"{LEFT}\" y=\"{TOP}\" width=\"{PLOT_W}\" height=\"{PLOT_H}\" \
             preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" \
             href=\"data:image/png;base64,{}\"/>\n\
             <rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{PLOT_W}\" height=\"{PLOT_H}\" fill=\"none\" \
             stroke=\"black\"/>\n",
            xml_escape(&self.title),
            base64(&self.plot.to_png())
        );
        for y in [self.zone.0, self.zone.1] {
            let py = self.py_of_y(y);
            let _ = writeln!(
                s,
                "<line x1=\"{LEFT}\" y1=\"{py}\" x2=\"{}\" y2=\"{py}\" stroke=\"black\" \
                 stroke-dasharray=\"6 6\"/>",
                LEFT + PLOT_W
            );
        }
        let b = TOP + PLOT_H;
        for x in ticks(self.x_range.0, self.x_range.1) {
            let px = self.px_of_x(x);
            let _ = writeln!(
                s,
                "<line x1=\"{px}\" y1=\"{b}\" x2=\"{px}\" y2=\"{}\" stroke=\"black\"/>\
                 <text x=\"{px}\" y=\"{}\" text-anchor=\"middle\">{x}</text>",
                b + 6,
                b + 22,
            );
        }
        for y in ticks(self.y_range.0, self.y_range.1) {
            let py = self.py_of_y(y);
            let _ = writeln!(
                s,
                "<line x1=\"{}\" y1=\"{py}\" x2=\"{LEFT}\" y2=\"{py}\" stroke=\"black\"/>\
                 <text x=\"{}\" y=\"{}\" text-anchor=\"end\">{y}</text>",
                LEFT - 6,
                LEFT - 10,
                py + 4
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">distance along the track x, m</text>\n\
             <text transform=\"translate(30 {}) rotate(-90)\" text-anchor=\"middle\">lateral \
             position y, m (dashed: treated zone)</text>",
            LEFT + PLOT_W / 2,
            TOP + PLOT_H + 42,
            TOP + PLOT_H / 2
        );
        let _ = writeln!(
            s,
            "<defs><linearGradient id=\"scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">{}</linearGradient></defs>\n\
             <rect x=\"{BAR_X}\" y=\"{TOP}\" width=\"{BAR_W}\" height=\"{PLOT_H}\" fill=\"url(#scale)\" stroke=\"black\"/>\n\
             <text x=\"{}\" y=\"{}\">dose, L/m²</text>",
            (0..MAP.len())
                .map(|i| {
                    let c = MAP[i];
                    format!(
                        "<stop offset=\"{}\" stop-color=\"rgb({},{},{})\"/>",
                        i as f64 / 4.0,
                        c[0],
                        c[1],
                        c[2]
                    )
                })
                .collect::<String>(),
            BAR_X - 20,
            TOP - 10
        );
        for (r, label) in self.bar_ticks() {
            let py = self.py_of_ratio(r);
            let nominal = (r - 1.0).abs() < 1e-12;
            let _ = writeln!(
                s,
                "<line x1=\"{}\" y1=\"{py}\" x2=\"{}\" y2=\"{py}\" stroke=\"black\" stroke-width=\"{}\"/>\
                 <text x=\"{}\" y=\"{}\">{label}</text>{}",
                BAR_X - if nominal { 6 } else { 0 },
                BAR_X + BAR_W + 6,
                if nominal { 2 } else { 1 },
                BAR_X + BAR_W + 9,
                py + 4,
                if nominal {
                    format!(
                        "<text x=\"{}\" y=\"{}\">nominal</text>",
                        BAR_X + BAR_W + 9,
                        py + 19
                    )
                } else {
                    String::new()
                }
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(A[((n >> (18 - 6 * i)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The heat map as (PNG bytes, SVG text).
pub fn field_pictures(deposit: &Deposit, title: &str) -> (Vec<u8>, String) {
    let p = Picture::new(deposit, title);
    (p.png(), p.svg())
}

#[cfg(test)]
mod tests {
    #[test]
    fn base64_known() {
        assert_eq!(super::base64(b"Man"), "TWFu");
        assert_eq!(super::base64(b"Ma"), "TWE=");
        assert_eq!(super::base64(b"M"), "TQ==");
    }
}
