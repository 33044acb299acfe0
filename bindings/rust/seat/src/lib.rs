//! A safe Rust API over libseat, which designs a personalised seating
//! surface for one human body in one sitting pose (`include/seat.h`).
//!
//! Units and axes are the ABI's: positions in the body's units
//! (`units_per_metre`) and axes (`up_axis`, `forward_axis`), physical
//! quantities in SI. Handles are destroyed on drop, in any order; failures
//! are [`Error`]s with the status and the library's message.
//!
//! ```no_run
//! let mut ctx = seat::Context::new()?;
//! let body = ctx.manikin(&seat::ManikinParams::default())?;
//! let seat = ctx.generate(&body, None, &seat::GenerateParams::default())?;
//! println!("{:.3}", seat.metrics()?.supported_weight_share);
//! # Ok::<(), seat::Error>(())
//! ```
//!
//! A context is `Send` but not `Sync` (seat.h: one thread at a time uses a
//! handle); its [`Canceller`] may be shared with other threads:
//!
//! ```compile_fail,E0277
//! fn shared<T: Sync>() {}
//! shared::<seat::Context>();
//! ```
//! ```compile_fail,E0277
//! fn shared<T: Sync>() {}
//! shared::<seat::Body>();
//! ```
//! ```
//! fn sent<T: Send>() {}
//! fn shared<T: Send + Sync>() {}
//! sent::<seat::Context>();
//! sent::<seat::Body>();
//! sent::<seat::Seat>();
//! shared::<seat::Canceller>();
//! ```
mod array;
mod context;
mod copy;
mod error;
mod handles;
mod params;

pub use array::{Array, Scalar};
pub use context::{BodyDesc, Canceller, Context};
pub use error::{status_name, Error, Result};
pub use handles::{Body, Importance, Seat};
pub use params::{GenerateParams, ImportanceParams, ManikinParams};
/// The raw declarations, for every constant (`sys::SEAT_POSE_UPRIGHT`) and struct.
pub use seat_sys as sys;

/// The loaded library's version ("0.8.0").
pub fn version() -> &'static str {
    error::static_str(unsafe { sys::seat_version_string() }).unwrap_or("?")
}

/// "reclined_110" for SEAT_POSE_RECLINED_110; None for a value that is not a pose.
pub fn pose_name(pose: i32) -> Option<&'static str> {
    error::static_str(unsafe { sys::seat_pose_name(pose) })
}

/// "thigh_l" for SEAT_ROLE_THIGH_L, as in the fixture format.
pub fn role_name(role: i32) -> Option<&'static str> {
    error::static_str(unsafe { sys::seat_role_name(role) })
}

/// "importance", "fit", "optimize", "metrics".
pub fn stage_name(stage: i32) -> &'static str {
    error::static_str(unsafe { sys::seat_stage_name(stage) }).unwrap_or("unknown")
}
