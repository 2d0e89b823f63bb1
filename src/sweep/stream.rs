//! Runs a shard's cases on a pool of worker threads and streams their rows, in case order, to
//! a writer, with memory flat in the number of cases.
//!
//! Workers take chunks of consecutive positions of the shard ([`CHUNK_CASES`] for the closed
//! form, [`CHUNK_CASES_COSTLY`] for the FE methods and the drive, whose cases take
//! milliseconds: one chunk per case keeps every thread busy on a short sweep) from an atomic
//! counter, decode each case from its index ([`super::SweepSpec::fill_case`]), solve it and
//! format its row; the calling thread writes finished chunks in order from a reorder buffer.
//! A worker does not start chunk `c` before chunk `c - window` is written (window
//! [`WINDOW_CHUNKS_PER_THREAD`] x threads), so at most `window x chunk` rows are held,
//! whatever the case count and however uneven the cases' costs. The bytes written do not depend
//! on the thread count: each row is a function of its case alone.

use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{mpsc, Condvar, Mutex};

use indicatif::{ProgressBar, ProgressStyle};

use super::method::{Scratch, SweepMethod};
use super::shard::Shard;
use super::spec::SweepSpec;
use crate::error::{Error, NumericalError};

/// Cases per work unit of the closed form (amortises the hand-off; small against any useful
/// sweep).
pub const CHUNK_CASES: u64 = 64;

/// Cases per work unit of the FE methods and the drive (a case costs milliseconds, the
/// hand-off microseconds).
pub const CHUNK_CASES_COSTLY: u64 = 1;

/// Chunks each thread may run ahead of the writer.
pub const WINDOW_CHUNKS_PER_THREAD: u64 = 4;

/// How each case is solved, and which of them.
#[derive(Debug, Clone, Copy)]
pub struct SweepSettings {
    /// The per-case runner.
    pub method: SweepMethod,
    /// Cantilever modes.
    pub modes: usize,
    /// Output step, s.
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Show a progress bar (only drawn on a terminal).
    pub progress: bool,
    /// Which cases to run.
    pub shard: Shard,
}

impl SweepSettings {
    /// Method, modes and grid as `key = value` lines (with [`SweepSpec::describe`], a sweep's
    /// identity; the shard and the thread count are not part of it).
    pub fn describe(&self) -> String {
        let mut dt = String::new();
        crate::output::write_number(self.dt, &mut dt);
        format!(
            "{}modes = {}\ndt_s = {dt}\nsteps = {}\n",
            self.method.describe(),
            self.modes,
            self.steps
        )
    }
}

/// What a (part of a) sweep ran.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepStats {
    /// Cases run by this call.
    pub cases: u64,
    /// Largest absolute tip displacement among them (either tip for the drive), m (`-inf`
    /// when none).
    pub tip_abs_max: f64,
    /// Smallest absolute tip displacement among them, m (`+inf` when none).
    pub tip_abs_min: f64,
}

struct Chunk {
    index: u64,
    rows: Vec<u8>,
    cases: u64,
    max: f64,
    min: f64,
    error: Option<Error>,
}

/// Runs the shard's cases from position `first` (rows already written before it) to its end,
/// writing each row to `out` in case order. On a failing case the rows before it are written
/// and its error returned (a rerun resumes there).
pub fn run_streaming(
    spec: &SweepSpec,
    s: &SweepSettings,
    first: u64,
    out: &mut dyn Write,
) -> Result<SweepStats, Error> {
    let total = s.shard.cases_of(spec.len());
    let todo = total.saturating_sub(first);
    let chunk_cases = match s.method {
        super::method::SweepMethod::ClosedForm => CHUNK_CASES,
        _ => CHUNK_CASES_COSTLY,
    };
    let chunks = todo.div_ceil(chunk_cases);
    let threads = if s.threads > 0 {
        s.threads
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    };
    let threads = threads.min(chunks.max(1) as usize);
    let window = WINDOW_CHUNKS_PER_THREAD * threads as u64;
    let bar = if s.progress && std::io::stderr().is_terminal() {
        let b = ProgressBar::new(todo);
        b.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, eta {eta}")
                .expect("valid template"),
        );
        b
    } else {
        ProgressBar::hidden()
    };
    let next_chunk = AtomicU64::new(0);
    let stop = AtomicBool::new(false);
    let written = (Mutex::new(0u64), Condvar::new());
    let (tx, rx) = mpsc::sync_channel::<Chunk>(window as usize);
    let mut stats = SweepStats {
        cases: 0,
        tip_abs_max: f64::NEG_INFINITY,
        tip_abs_min: f64::INFINITY,
    };
    let result = std::thread::scope(|scope| -> Result<(), Error> {
        for _ in 0..threads {
            let tx = tx.clone();
            let (next_chunk, stop, written) = (&next_chunk, &stop, &written);
            scope.spawn(move || {
                let mut scratch = Scratch::default();
                let mut case = spec.case(0);
                let mut cell = String::new();
                loop {
                    let c = next_chunk.fetch_add(1, Ordering::Relaxed);
                    if c >= chunks || stop.load(Ordering::Relaxed) {
                        break;
                    }
                    {
                        let (lock, cv) = written;
                        let mut w = lock.lock().expect("no panics hold the lock");
                        while c >= *w + window && !stop.load(Ordering::Relaxed) {
                            w = cv.wait(w).expect("no panics hold the lock");
                        }
                    }
                    let from = first + c * chunk_cases;
                    let to = (from + chunk_cases).min(total);
                    let mut chunk = Chunk {
                        index: c,
                        rows: Vec::new(),
                        cases: 0,
                        max: f64::NEG_INFINITY,
                        min: f64::INFINITY,
                        error: None,
                    };
                    let mut w = crate::output::csv_writer(&mut chunk.rows);
                    for position in from..to {
                        spec.fill_case(s.shard.case_index(position), &mut case);
                        match s
                            .method
                            .solve_case(&case, s.modes, s.dt, s.steps, &mut scratch)
                        {
                            Ok(m) => {
                                super::row::write_outcome(&mut w, &case, &m, &mut cell)
                                    .expect("writing to memory");
                                chunk.cases += 1;
                                let (max, min) = m.tip_range();
                                chunk.max = chunk.max.max(max);
                                chunk.min = chunk.min.min(min);
                            }
                            Err(e) => {
                                chunk.error = Some(e);
                                break;
                            }
                        }
                    }
                    w.flush().expect("writing to memory");
                    drop(w);
                    let failed = chunk.error.is_some();
                    if tx.send(chunk).is_err() || failed {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let rx = rx; // dropped on an early return, which releases workers blocked on send
        let mut pending: BTreeMap<u64, Chunk> = BTreeMap::new();
        let mut next = 0u64;
        let finish = |stop: &AtomicBool| {
            stop.store(true, Ordering::Relaxed);
            written.1.notify_all();
        };
        for chunk in rx.iter() {
            pending.insert(chunk.index, chunk);
            while let Some(chunk) = pending.remove(&next) {
                let io = out.write_all(&chunk.rows);
                stats.cases += chunk.cases;
                stats.tip_abs_max = stats.tip_abs_max.max(chunk.max);
                stats.tip_abs_min = stats.tip_abs_min.min(chunk.min);
                bar.inc(chunk.cases);
                if let Err(e) = io {
                    finish(&stop);
                    return Err(Error::Write {
                        path: "sweep output".into(),
                        source: e,
                    });
                }
                if let Some(e) = chunk.error {
                    finish(&stop);
                    return Err(e);
                }
                next += 1;
                *written.0.lock().expect("no panics hold the lock") = next;
                written.1.notify_all();
            }
        }
        if next < chunks {
            return Err(NumericalError::NoConvergence {
                what: "sweep workers".into(),
                detail: format!("stopped after {next} of {chunks} chunks"),
            }
            .into());
        }
        Ok(())
    });
    bar.finish_and_clear();
    out.flush().map_err(|e| Error::Write {
        path: "sweep output".into(),
        source: e,
    })?;
    result.map(|()| stats)
}
