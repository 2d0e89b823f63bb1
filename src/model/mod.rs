//! Model files: serde types ([`ModelFile`]), validated SI model ([`Model`]), loading.

mod assumption;
mod file;
mod load;
mod multibody;
mod param;
mod speed;
mod validated;

pub use file::*;
pub use load::{
    load_model, parse_model, DEFAULT_MODEL_TOML, DEFAULT_MODEL_TYPE_B_TOML, MODEL_FILE_LIMIT_BYTES,
};
pub use multibody::Multibody;
pub use param::Param;
pub use speed::{ForwardSpeed, SPEED_RULE};
pub use validated::*;
