//! Which cases a shard runs: shard `K` of `N` (K from 0) owns the case indices `i` with
//! `i mod N == K` (round robin, so that shards stay balanced when the cost of a case grows
//! along a list, e.g. with the boom length), and writes them to `sweep.K-of-N.csv`.

use crate::error::InputError;

/// Shard `index` of `count` (`0 <= index < count`); `0/1` is the whole sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, from 0.
    pub index: u64,
    /// N, >= 1.
    pub count: u64,
}

impl Default for Shard {
    fn default() -> Self {
        Self::WHOLE
    }
}

impl Shard {
    /// The whole sweep in one process.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N`; `field` names the option in errors.
    pub fn parse(source: &str, field: &str, text: &str) -> Result<Self, InputError> {
        let bad = || {
            InputError::invalid(
                source,
                field,
                text,
                "must be K/N with integers 0 <= K < N (K from 0)",
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let canonical = |s: &str| s.parse::<u64>().ok().filter(|v| v.to_string() == s);
        let (index, count) = (canonical(k).ok_or_else(bad)?, canonical(n).ok_or_else(bad)?);
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Number of the `total` cases this shard owns.
    pub fn cases_of(&self, total: u64) -> u64 {
        if self.index >= total {
            0
        } else {
            (total - self.index - 1) / self.count + 1
        }
    }

    /// Case index of this shard's `position`-th case (from 0).
    pub fn case_index(&self, position: u64) -> u64 {
        self.index + position * self.count
    }

    /// The CSV file name: `sweep.csv` for the whole sweep, `sweep.K-of-N.csv` for a shard.
    pub fn csv_name(&self, sharded: bool) -> String {
        if sharded {
            format!("sweep.{}-of-{}.csv", self.index, self.count)
        } else {
            "sweep.csv".into()
        }
    }

    /// The spec file beside the CSV: `sweep.spec` or `sweep.K-of-N.spec`.
    pub fn spec_name(&self, sharded: bool) -> String {
        let csv = self.csv_name(sharded);
        format!("{}.spec", csv.trim_end_matches(".csv"))
    }

    /// Reads `K` and `N` back from a shard's file name (`sweep.K-of-N.csv`, canonical
    /// integers only); `None` for any other name.
    pub fn from_csv_name(name: &str) -> Option<Self> {
        let mid = name.strip_prefix("sweep.")?.strip_suffix(".csv")?;
        let (k, n) = mid.split_once("-of-")?;
        let canonical = |s: &str| s.parse::<u64>().ok().filter(|v| v.to_string() == s);
        let s = Shard {
            index: canonical(k)?,
            count: canonical(n)?,
        };
        (s.count > 0 && s.index < s.count).then_some(s)
    }
}
