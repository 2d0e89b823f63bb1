//! Time series as CSV: one row per sample, named columns, SI units.

use std::io::Write;

/// A set of equally long named columns.
#[derive(Debug, Clone, Default)]
pub struct Table {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a column (all columns must have the same length).
    pub fn push(&mut self, name: impl Into<String>, values: Vec<f64>) {
        if let Some(first) = self.columns.first() {
            assert_eq!(first.len(), values.len(), "columns must be equally long");
        }
        self.names.push(name.into());
        self.columns.push(values);
    }

    /// Column names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Writes the table as CSV (`%.9e`-style shortest round-trip numbers).
    pub fn write_csv(&self, mut w: impl Write) -> std::io::Result<()> {
        writeln!(w, "{}", self.names.join(","))?;
        let rows = self.columns.first().map_or(0, Vec::len);
        let mut line = String::new();
        for r in 0..rows {
            line.clear();
            for (i, c) in self.columns.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                line.push_str(&format!("{}", c[r]));
            }
            line.push('\n');
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
}
