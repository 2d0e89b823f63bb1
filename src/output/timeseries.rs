//! Tables as CSV: one row per sample or case, named columns, SI units. A missing value is an
//! empty cell (never `NaN`).
//!
//! Numbers are written with the fewest digits that read back to the same `f64` (shortest
//! round trip), in positional notation (`0.0123`, `4800`) for magnitudes in
//! [`POSITIONAL_MIN`, `POSITIONAL_MAX`) and zero, and in exponent notation (`1e-170`,
//! `6.02214076e23`) outside it. Rust's `{}` alone never uses an exponent, so a decayed
//! `1e-170` took 172 characters; `ryu` (serde_json's choice) would write every integer as
//! `4800.0` and change every existing table. This rule keeps the positional text of all
//! ordinary values unchanged and bounds a cell at [`MAX_NUMBER_CHARS`] characters.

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
        match self {
            Column::Number(v) => write_number(v[row], out),
            Column::Optional(v) => {
                if let Some(x) = v[row] {
                    write_number(x, out);
                }
            }
            Column::Text(v) => out.push_str(&v[row]),
        }
    }
}

/// Smallest magnitude written in positional notation: `0.00001234567890123456` (22
/// characters) is still short.
pub const POSITIONAL_MIN: f64 = 1e-5;

/// Magnitude from which the exponent form is used: below it the 17 significant digits of an
/// `f64` cover the integer part, so no padding zeros appear.
pub const POSITIONAL_MAX: f64 = 1e16;

/// Longest cell [`write_number`] writes for a finite number: sign, `0.0000`, 17 digits
/// (positional), or sign, 17 digits, point, `e-324` (exponent).
pub const MAX_NUMBER_CHARS: usize = 24;

/// Appends `x` in the shortest round-trip form described in the module doc.
pub fn write_number(x: f64, out: &mut String) {
    use std::fmt::Write as _;
    let magnitude = x.abs();
    let _ = if x == 0.0 || (POSITIONAL_MIN..POSITIONAL_MAX).contains(&magnitude) {
        write!(out, "{x}")
    } else {
        write!(out, "{x:e}")
    };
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

/// Equally long named numeric columns borrowed from a result: written as CSV row by row
/// without copying the columns or building the text in memory.
#[derive(Debug, Clone, Default)]
pub struct TableView<'a> {
    names: Vec<String>,
    columns: Vec<&'a [f64]>,
}

impl<'a> TableView<'a> {
    /// An empty view.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a column.
    pub fn push(&mut self, name: impl Into<String>, values: &'a [f64]) {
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

    /// An owned copy (a [`Table`]).
    pub fn to_table(&self) -> Table {
        let mut t = Table::new();
        for (n, c) in self.names.iter().zip(&self.columns) {
            t.push(n.clone(), c.to_vec());
        }
        t
    }

    /// Writes the columns as CSV, the same text as [`Table::write_csv`] of [`Self::to_table`].
    pub fn write_csv(&self, mut w: impl Write) -> std::io::Result<()> {
        writeln!(w, "{}", self.names.join(","))?;
        let rows = self.columns.first().map_or(0, |c| c.len());
        let mut line = String::new();
        for r in 0..rows {
            line.clear();
            for (i, c) in self.columns.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                write_number(c[r], &mut line);
            }
            line.push('\n');
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
}
