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
//! Data flow: [`settings`] (validated options) and [`pattern`] / [`measured_pattern`] (the
//! law `f`) -> [`motion`] (positions, times, displacement histories; from [`from_dir`]'s
//! `nozzles.csv`, [`drive_source`]'s in-process drive or [`one_d`]'s closed form; one part
//! of it by [`components`]) -> [`field`] (the deposit grid) -> [`treated`]
//! (the area the figures are taken over) -> [`metrics`] (CV, dose ratio, shares) and
//! [`ground`] (nozzles touching the ground) -> [`compute`] (the entry point) -> [`summary`].
//!
//! Optional: the tilt of each fan with the boom's slope ([`tilt`], `--fan-tilt`; a
//! second-order refinement that PHYSICS.md leaves optional). Not modelled: drift, droplet
//! flight time, the speed's variation.

pub mod components;
pub mod compute;
pub mod drive_source;
pub mod field;
pub mod from_dir;
pub mod ground;
pub mod layout;
pub mod measured_pattern;
pub mod metrics;
pub mod motion;
pub mod one_d;
pub mod pattern;
pub mod request;
pub mod settings;
pub mod summary;
pub mod tilt;
pub mod treated;

pub use components::{MotionComponent, MotionParts};
pub use compute::{compute_deposit, Deposit};
pub use drive_source::{drive_parts, run_drive_source, DriveSolverChoice, DriveSource};
pub use field::DepositField;
pub use ground::GroundContact;
pub use layout::nozzle_lattice;
pub use measured_pattern::MeasuredPattern;
pub use metrics::{DepositMetrics, Spread};
pub use motion::NozzleMotion;
pub use pattern::FanPattern;
pub use request::{
    deposit_of_parts, load_motion_parts, run_deposit, DepositOutcome, DepositRequest, MotionSource,
};
pub use settings::{DepositSettings, PatternChoice};
pub use summary::DepositSummary;
pub use treated::TreatedArea;
