//! Tables as CSV: one row per sample or case, named columns, SI units. Numbers are written in
//! Rust's shortest round-trip form; a missing value is an empty cell (never `NaN`).

use std::io::Write;

#[derive(Debug, Clone)]
enum Column {
    Number(Vec<f64>),
    Optional(Vec<Option<f64>>),
    Text(Vec<String>),
}

impl Column {
    fn len(&self) -> usize {
        match self {
            Column::Number(v) => v.len(),
            Column::Optional(v) => v.len(),
            Column::Text(v) => v.len(),
        }
    }

    fn write_cell(&self, row: usize, out: &mut String) {
        use std::fmt::Write as _;
        match self {
            Column::Number(v) => {
                let _ = write!(out, "{}", v[row]);
            }
            Column::Optional(v) => {
                if let Some(x) = v[row] {
                    let _ = write!(out, "{x}");
                }
            }
            Column::Text(v) => out.push_str(&v[row]),
        }
    }
}

/// A set of equally long named columns.
#[derive(Debug, Clone, Default)]
pub struct Table {
    names: Vec<String>,
    columns: Vec<Column>,
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    fn add(&mut self, name: String, c: Column) {
        if let Some(first) = self.columns.first() {
            assert_eq!(first.len(), c.len(), "columns must be equally long");
        }
        self.names.push(name);
        self.columns.push(c);
    }

    /// Adds a numeric column.
    pub fn push(&mut self, name: impl Into<String>, values: Vec<f64>) {
        self.add(name.into(), Column::Number(values));
    }

    /// Adds a numeric column with missing values (written as empty cells).
    pub fn push_optional(&mut self, name: impl Into<String>, values: Vec<Option<f64>>) {
        self.add(name.into(), Column::Optional(values));
    }

    /// Adds a text column (values must not contain commas or quotes).
    pub fn push_text(&mut self, name: impl Into<String>, values: Vec<String>) {
        self.add(name.into(), Column::Text(values));
    }

    /// Column names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Writes the table as CSV.
    pub fn write_csv(&self, mut w: impl Write) -> std::io::Result<()> {
        writeln!(w, "{}", self.names.join(","))?;
        let rows = self.columns.first().map_or(0, Column::len);
        let mut line = String::new();
        for r in 0..rows {
            line.clear();
            for (i, c) in self.columns.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                c.write_cell(r, &mut line);
            }
            line.push('\n');
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
}
