//! Error types shared by the library.
//!
//! [`InputError`] is what a user can fix (a model file, a CSV record, a command-line value): it
//! names the source, the field or line, the value and the rule. [`NumericalError`] is a
//! computation that failed (an unstable step, a matrix that is not positive definite). The
//! binary maps the first to exit code 2 and the second to exit code 1.

use std::path::PathBuf;

/// Bad input: names where it is, what it is and which rule it breaks.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// A file could not be read.
    #[error("{file}: cannot read: {source}")]
    Read {
        /// The file.
        file: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// A file is not well-formed (syntax, unknown or missing key, wrong type).
    #[error("{file}: {message}")]
    Parse {
        /// The file (or `<embedded default>`).
        file: String,
        /// The parser's message, which names the key and line.
        message: String,
    },
    /// A value breaks a rule.
    #[error("{source_name}: field `{field}` = {value}: {rule}")]
    Invalid {
        /// The file, or [`REQUEST`] for a parameter of a library request.
        source_name: String,
        /// The file's field (dotted path) or the request's parameter (`dt`, `hht_alpha`).
        field: String,
        /// The value as given.
        value: String,
        /// The rule it breaks.
        rule: String,
    },
    /// A file is larger than the limit for its kind (or an unbounded stream).
    #[error(
        "{file}: larger than the {limit_bytes} bytes ({mib:.0} MiB) allowed for a {what} \
         (an unbounded stream such as /dev/zero is refused too)",
        mib = *limit_bytes as f64 / 1048576.0
    )]
    TooLarge {
        /// The file.
        file: PathBuf,
        /// What kind of file (`model file`, `record`).
        what: String,
        /// The limit, bytes.
        limit_bytes: u64,
    },
    /// A line of a record file (CSV) is wrong.
    #[error("{file}, line {line}: {message}")]
    Record {
        /// The file.
        file: PathBuf,
        /// 1-based line number (the header is line 1).
        line: usize,
        /// What is wrong.
        message: String,
    },
}

/// The `source_name` of an [`InputError::Invalid`] whose `field` is a parameter of a library
/// request (`speed`, `dt`, `hht_alpha`, ...) rather than a field of a file; the binary maps it
/// to its command-line flag.
pub const REQUEST: &str = "request";

impl InputError {
    /// Shorthand for [`InputError::Invalid`].
    pub fn invalid(
        source_name: impl Into<String>,
        field: impl Into<String>,
        value: impl std::fmt::Display,
        rule: impl Into<String>,
    ) -> Self {
        InputError::Invalid {
            source_name: source_name.into(),
            field: field.into(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }
}

/// A computation that failed.
#[derive(Debug, thiserror::Error)]
pub enum NumericalError {
    /// The solution became non-finite or grew without bound.
    #[error("solution diverged at t = {time} s (step {step}): {detail}")]
    Diverged {
        /// Simulated time, s.
        time: f64,
        /// Step index.
        step: usize,
        /// What was seen.
        detail: String,
    },
    /// A matrix that must be symmetric positive definite is not.
    #[error("{matrix} is not positive definite (pivot {index})")]
    NotPositiveDefinite {
        /// Which matrix.
        matrix: String,
        /// Failing pivot index.
        index: usize,
    },
    /// A computation would need more memory than the stated budget, so it is refused before
    /// it starts.
    #[error(
        "{what} would need about {needed_mib:.0} MiB, above the {limit_mib:.0} MiB budget: {hint}",
        needed_mib = *needed_bytes as f64 / 1048576.0,
        limit_mib = *limit_bytes as f64 / 1048576.0
    )]
    OverBudget {
        /// What was to be computed.
        what: String,
        /// Memory it would need, bytes.
        needed_bytes: u64,
        /// The budget, bytes.
        limit_bytes: u64,
        /// What to do instead.
        hint: String,
    },
    /// A run that spent its work budget (it would have run far longer than the budget allows)
    /// was stopped, with what it did and what it would need.
    #[error("{what} was stopped at its work budget: {detail}")]
    OverWorkBudget {
        /// What was run.
        what: String,
        /// Work done, time reached and the estimate for the whole run.
        detail: String,
    },
    /// A root or fit did not converge.
    #[error("{what} did not converge: {detail}")]
    NoConvergence {
        /// What was solved.
        what: String,
        /// Details.
        detail: String,
    },
}

/// Any boomdyn error.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input.
    #[error(transparent)]
    Input(#[from] InputError),
    /// Failed computation.
    #[error(transparent)]
    Numerical(#[from] NumericalError),
    /// Writing output failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The path.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
}

/// Result with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
