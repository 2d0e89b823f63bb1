//! Which wheel track a height is read on, and which tracks a feature lies under.

use std::fmt;
use std::str::FromStr;

use crate::error::InputError;

/// One wheel track: left at y = +track/2, right at y = -track/2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Track {
    /// y = +track/2.
    Left,
    /// y = -track/2.
    Right,
}

/// The tracks a road feature lies under.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Under the left track only.
    Left,
    /// Under the right track only.
    Right,
    /// Under both tracks (the paper's case).
    Both,
}

impl Side {
    /// Whether a feature on this side lies under `track`.
    pub fn covers(self, track: Track) -> bool {
        matches!(
            (self, track),
            (Side::Both, _) | (Side::Left, Track::Left) | (Side::Right, Track::Right)
        )
    }
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
            Side::Both => "both",
        })
    }
}

impl FromStr for Side {
    type Err = InputError;

    /// `left`, `right` or `both`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "left" => Ok(Side::Left),
            "right" => Ok(Side::Right),
            "both" => Ok(Side::Both),
            _ => Err(InputError::invalid(
                crate::error::REQUEST,
                "block_side",
                s,
                "must be left, right or both",
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_parses_and_covers() {
        assert_eq!("left".parse::<Side>().unwrap(), Side::Left);
        assert!("up".parse::<Side>().is_err());
        assert!(Side::Both.covers(Track::Right));
        assert!(!Side::Left.covers(Track::Right));
        assert!(Side::Right.covers(Track::Right));
    }
}
