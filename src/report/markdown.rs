//! Small helpers to write the report's Markdown tables with fixed number formats (the report
//! must be byte-for-byte reproducible).

/// A Markdown table.
#[derive(Debug, Clone, Default)]
pub struct MdTable {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl MdTable {
    /// A table with these column headers.
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row (as many cells as headers).
    pub fn row(&mut self, cells: Vec<String>) {
        assert_eq!(cells.len(), self.header.len(), "row width");
        self.rows.push(cells);
    }

    /// The table as Markdown.
    pub fn render(&self) -> String {
        let mut s = format!("| {} |\n", self.header.join(" | "));
        s += &format!("|{}\n", "---|".repeat(self.header.len()));
        for r in &self.rows {
            s += &format!("| {} |\n", r.join(" | "));
        }
        s
    }
}

/// A length or displacement in m with 4 decimals (0.1 mm).
pub fn m4(x: f64) -> String {
    format!("{x:.4}")
}

/// A time in s with 3 decimals.
pub fn s3(x: f64) -> String {
    format!("{x:.3}")
}

/// An optional time, `-` when absent.
pub fn opt_s3(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), s3)
}

/// A ratio in scientific notation with 2 significant digits.
pub fn sci(x: f64) -> String {
    format!("{x:.1e}")
}

/// Shown for a measure the series do not define (a constant response).
pub const UNDEFINED: &str = "undefined";

/// An optional measure formatted by `format`, [`UNDEFINED`] when absent.
pub fn opt_or_undefined(x: Option<f64>, format: impl Fn(f64) -> String) -> String {
    x.map_or_else(|| UNDEFINED.to_string(), format)
}
