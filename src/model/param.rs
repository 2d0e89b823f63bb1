//! A model-file number that may carry the reason it is an assumption.
//!
//! The seed paper leaves several quantities unreported (the boom's fixed-end mass, the wheel
//! geometry, ...). A model file must say so where the value stands:
//!
//! ```toml
//! fixed_end_mass_kg = { value = 100.0, assumed = "not reported by the paper; ..." }
//! ```
//!
//! A bare number is a value taken from a source (the paper's tables, a measurement).
//!
//! The table form takes exactly the keys `value` (a number) and `assumed` (a string): a
//! misspelt, missing or extra key is refused with a message naming the key and the allowed
//! ones, as for every other table of the model file.

use std::fmt;

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

/// The keys of the table form, in the order they are documented.
pub const ASSUMED_PARAM_KEYS: &[&str] = &["value", "assumed"];

/// A number from a model file, plain or flagged as an assumption.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Param {
    /// A value taken from a source.
    Given(f64),
    /// A value assumed by the model author, with the reason.
    Assumed {
        /// The assumed value, in the unit the key names.
        value: f64,
        /// Why this value was chosen and why it had to be assumed.
        assumed: String,
    },
}

impl Param {
    /// The number, whether given or assumed.
    pub fn value(&self) -> f64 {
        match self {
            Param::Given(v) => *v,
            Param::Assumed { value, .. } => *value,
        }
    }

    /// The reason, when the value is an assumption.
    pub fn assumption(&self) -> Option<&str> {
        match self {
            Param::Given(_) => None,
            Param::Assumed { assumed, .. } => Some(assumed),
        }
    }
}

impl<'de> Deserialize<'de> for Param {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(ParamVisitor)
    }
}

struct ParamVisitor;

impl<'de> Visitor<'de> for ParamVisitor {
    type Value = Param;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number, or a table `{ value = <number>, assumed = \"<reason>\" }`")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Param, E> {
        Ok(Param::Given(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Param, E> {
        Ok(Param::Given(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Param, E> {
        Ok(Param::Given(v as f64))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Param, A::Error> {
        let mut value: Option<f64> = None;
        let mut assumed: Option<String> = None;
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "value" if value.is_some() => return Err(de::Error::duplicate_field("value")),
                "assumed" if assumed.is_some() => {
                    return Err(de::Error::duplicate_field("assumed"))
                }
                "value" => value = Some(map.next_value()?),
                "assumed" => assumed = Some(map.next_value()?),
                other => return Err(de::Error::unknown_field(other, ASSUMED_PARAM_KEYS)),
            }
        }
        match (value, assumed) {
            (Some(value), Some(assumed)) => Ok(Param::Assumed { value, assumed }),
            (None, _) => Err(de::Error::missing_field("value")),
            (_, None) => Err(de::Error::missing_field("assumed")),
        }
    }
}

impl From<f64> for Param {
    fn from(v: f64) -> Self {
        Param::Given(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Holder {
        x: Param,
    }

    fn parse(text: &str) -> Result<Param, String> {
        toml::from_str::<Holder>(text)
            .map(|h| h.x)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn both_forms_parse() {
        assert_eq!(parse("x = 2.5").unwrap(), Param::Given(2.5));
        assert_eq!(parse("x = 3").unwrap(), Param::Given(3.0));
        assert_eq!(
            parse("x = { value = 1, assumed = \"why\" }").unwrap(),
            Param::Assumed {
                value: 1.0,
                assumed: "why".into()
            }
        );
    }

    #[test]
    fn wrong_keys_name_the_allowed_ones() {
        let typo = parse("x = { valeu = 1.0, assumed = \"why\" }").unwrap_err();
        assert!(typo.contains("unknown field `valeu`"), "{typo}");
        assert!(
            typo.contains("`value`") && typo.contains("`assumed`"),
            "{typo}"
        );
        let extra = parse("x = { value = 1.0, assumed = \"why\", unit = \"kg\" }").unwrap_err();
        assert!(extra.contains("unknown field `unit`"), "{extra}");
        let missing = parse("x = { value = 1.0 }").unwrap_err();
        assert!(missing.contains("missing field `assumed`"), "{missing}");
        let text = parse("x = \"heavy\"").unwrap_err();
        assert!(text.contains("a number, or a table"), "{text}");
    }
}
