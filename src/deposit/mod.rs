//! Spray deposit on the ground from the nozzles' height histories (PHYSICS.md, "Spray deposit
//! from boom motion"; beyond the seed paper, which stops at the boom tip).
//!
//! A row of flat-fan nozzles at lateral positions `y_n`, nominal height `h0` above flat ground,
//! crosses the field at speed `v`. Nozzle `n` at height `h` lays the lateral pattern
//! `p(u; h) = f(u / h) / h` (1/m, unit area), so the ground receives
//!
//! `D(x, y) = sum_n (q / v) p(y - y_n, h_n(t_n(x)))`  (L/m^2),
//!
//! with `q` the flow of one nozzle (L/s), `t_n(x) = x / v` the time the (straight) nozzle line
//! passes row `x` and `h_n = h0 + d_n` its height then (`d_n`: displacement from static
//! equilibrium, up positive). The seed paper (Yan et al. 2021) gives the boom motion that
//! feeds `d_n`: its eq. (9)-(48) shape `y2 + sum_i X_i q_i` for the 1-D source.
//!
//! Data flow: `settings` (validated options) and `pattern` / `measured_pattern` (the
//! law `f`) -> `motion` (positions, times, displacement histories; from `from_dir`'s
//! `nozzles.csv`, `drive_source`'s in-process drive or `one_d`'s closed form; one part
//! of it by `components`) -> `field` (the deposit grid) -> `treated`
//! (the area the figures are taken over) -> `metrics` (CV, dose ratio, shares) and
//! `ground` (nozzles touching the ground) -> `compute` (the entry point) -> `summary`.
//!
//! Optional: the tilt of each fan with the boom's slope (`tilt`, `--fan-tilt`; a
//! second-order refinement that PHYSICS.md leaves optional). Not modelled: drift, droplet
//! flight time, the speed's variation.

pub(crate) mod components;
pub(crate) mod compute;
pub(crate) mod drive_source;
pub(crate) mod field;
pub(crate) mod from_dir;
pub(crate) mod ground;
pub(crate) mod layout;
pub(crate) mod measured_pattern;
pub(crate) mod metrics;
pub(crate) mod motion;
pub(crate) mod one_d;
pub(crate) mod pattern;
pub(crate) mod request;
pub(crate) mod settings;
pub(crate) mod summary;
pub(crate) mod tilt;
pub(crate) mod treated;

pub use components::*;
pub use compute::*;
pub use drive_source::*;
pub use field::*;
pub use from_dir::*;
pub use ground::*;
pub use layout::*;
pub use measured_pattern::*;
pub use metrics::*;
pub use motion::*;
pub use one_d::*;
pub use pattern::*;
pub use request::*;
pub use settings::*;
pub use summary::*;
pub use tilt::*;
pub use treated::*;
