//! Metrics of response time histories and of their agreement with measurements: extrema,
//! peaks and valleys, dominant period, settling time, the paper's comparison measures
//! (correlation, maximum relative error) and damping identification from a free decay
//! (logarithmic decrement, paper eq. 50, and a damped-sinusoid fit).

mod abs_difference;
mod agreement;
mod comparison;
mod correlation;
mod damped_fit;
mod damping;
mod error;
mod extrema;
mod extreme_error;
mod log_decrement;
mod noise;
mod peaks;
mod period;
mod resample;
mod series;
mod settling;
mod welch;

pub use abs_difference::max_abs_diff_over_peak;
pub use agreement::{agreement, response_agreement, Agreement, ResponseAgreement};
pub use comparison::{compare_aligned, compare_with_record, Comparison};
pub use correlation::pearson_correlation;
pub use damped_fit::{fit_damped_sinusoid, DampedSinusoidFit};
pub use damping::{identify_damping, DampingEstimate, DampingMethod};
pub use error::MetricsError;
pub use extrema::{extrema, Extrema};
pub use extreme_error::{extreme_value_error, max_relative_error, ExtremeValueError};
pub use log_decrement::{
    damping_ratio_exact, damping_ratio_small_damping, identify_by_log_decrement,
    logarithmic_decrement, LogDecrement, MIN_EXTREMA, PROMINENCE_FRACTION_OF_RANGE,
    PROMINENCE_NOISE_FACTOR,
};
pub use noise::noise_std;
pub use peaks::{
    find_extrema, find_peaks, find_valleys, refine_extremum, Extremum, ExtremumKind,
    RefinedExtremum,
};
pub use period::{dominant_period, downward_zero_crossings, upward_zero_crossings};
pub use resample::{align_onto_grid, AlignedSeries};
pub use series::{check_paired, check_series, mean_interval};
pub use settling::{settling_time, SETTLING_FRACTION};
pub use welch::{welch_psd, WelchPsd};
