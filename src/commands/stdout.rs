//! Standard output for the commands. A reader that has gone away (a closed pipe, as in
//! `boomdyn run | head -1`) ends the output quietly, as Unix tools do, where `println!` would
//! panic with exit code 101; any other failure to write is an error naming standard output
//! (exit 1). Every command prints last, after its files are in place, so nothing is lost.

use std::io::Write;

use boomdyn::Error;

/// Writes `text` to standard output.
pub fn emit(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::Write {
            path: "standard output".into(),
            source: e,
        }),
        _ => Ok(()),
    }
}

/// Writes `text` and a newline to standard output.
pub fn line(text: &str) -> Result<(), Error> {
    emit(&format!("{text}\n"))
}
