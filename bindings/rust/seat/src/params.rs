//! Parameter structs: the ABI's own structs with their defaults, fields read
//! and set directly (`params.stature_m = 1.62`). Array fields of the raw
//! structs are not read: the safe API takes arrays as `Array` arguments.
use seat_sys as sys;
use std::ops::{Deref, DerefMut};

macro_rules! params {
    ($(#[$meta:meta])* $name:ident, $raw:ty, $init:path) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug)]
        pub struct $name(pub(crate) $raw);

        impl Default for $name {
            /// The library's defaults (its `*_init` function).
            fn default() -> Self {
                let mut raw = std::mem::MaybeUninit::<$raw>::zeroed();
                // SAFETY: the init function sets every field of the struct.
                unsafe {
                    $init(raw.as_mut_ptr());
                    $name(raw.assume_init())
                }
            }
        }
        impl Deref for $name {
            type Target = $raw;
            fn deref(&self) -> &$raw {
                &self.0
            }
        }
        impl DerefMut for $name {
            fn deref_mut(&mut self) -> &mut $raw {
                &mut self.0
            }
        }
    };
}

params!(
    /// `seat_manikin_params_t`: sex, stature, mass, pose, resolution, frame.
    ManikinParams, sys::seat_manikin_params_t, sys::seat_manikin_params_init);
params!(
    /// `seat_importance_params_t`: the pressure model (docs/importance.md).
    ImportanceParams, sys::seat_importance_params_t, sys::seat_importance_params_init);
params!(
    /// `seat_generate_params_t`: the template fit and the mesh optimisation.
    GenerateParams, sys::seat_generate_params_t, sys::seat_generate_params_init);

impl ManikinParams {
    pub(crate) fn raw(&self) -> sys::seat_manikin_params_t {
        let mut raw = self.0;
        raw.joint_rotations = crate::Array::as_raw(None);
        raw.bone_directions = crate::Array::as_raw(None);
        raw
    }
}

impl ImportanceParams {
    pub(crate) fn raw(&self) -> sys::seat_importance_params_t {
        let mut raw = self.0;
        raw.importance = crate::Array::as_raw(None);
        raw
    }
}
