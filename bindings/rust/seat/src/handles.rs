//! The handles the library returns: a body, an importance map and a seat.
//! Each owns its handle and destroys it on drop; none refers to the context
//! that made it. They are `Send` (a handle may move to another thread) but
//! not `Sync` (the ABI lets one thread at a time use a handle).
use crate::copy;
use crate::error::{check, Result};
use seat_sys as sys;
use std::ptr::NonNull;

macro_rules! handle {
    ($(#[$meta:meta])* $name:ident, $raw:ty, $destroy:path) => {
        $(#[$meta])*
        pub struct $name(NonNull<$raw>);

        // SAFETY: the ABI lets a handle be used from any thread, one at a time.
        unsafe impl Send for $name {}

        impl $name {
            pub(crate) fn adopt(raw: *mut $raw) -> $name {
                $name(NonNull::new(raw).expect("the library returned NULL with SEAT_OK"))
            }
            /// The raw handle, for calls through `seat_sys`.
            pub fn as_ptr(&self) -> *const $raw {
                self.0.as_ptr()
            }
        }
        impl Drop for $name {
            fn drop(&mut self) {
                unsafe { $destroy(self.0.as_ptr()) }
            }
        }
    };
}

handle!(
    /// A validated posed body (`seat_body_t`).
    Body, sys::seat_body_t, sys::seat_body_destroy);
handle!(
    /// The importance map of a body (`seat_importance_t`).
    Importance, sys::seat_importance_t, sys::seat_importance_destroy);
handle!(
    /// A fitted seat (`seat_result_t`): the grid, which is the control mesh,
    /// the faces outside it, the planes and the metrics.
    Seat, sys::seat_result_t, sys::seat_result_destroy);

impl Body {
    /// Counts, extents, volume, mass, vertices per role (the body's units and axes).
    pub fn stats(&self) -> Result<sys::seat_body_stats_t> {
        copy::filled(sys::seat_body_stats, self.as_ptr())
    }
    pub fn positions(&self) -> Result<Vec<[f64; 3]>> {
        copy::rows(sys::seat_body_copy_positions, self.as_ptr())
    }
    pub fn normals(&self) -> Result<Vec<[f64; 3]>> {
        copy::rows(sys::seat_body_copy_normals, self.as_ptr())
    }
    pub fn triangles(&self) -> Result<Vec<[u32; 3]>> {
        copy::rows(sys::seat_body_copy_triangles, self.as_ptr())
    }
    pub fn joints(&self) -> Result<Vec<sys::seat_joint_t>> {
        copy::items(sys::seat_body_copy_joints, self.as_ptr())
    }
    /// (joints, weights), `influences` a vertex, largest first, padded with
    /// joint -1 and weight 0 (row-major, V x influences).
    pub fn influences(&self, influences: u32) -> Result<(Vec<i32>, Vec<f64>)> {
        let n = self.stats()?.vertex_count as usize;
        let k = influences as usize;
        let (mut joints, mut weights) = (vec![0i32; n * k], vec![0f64; n * k]);
        let mut written = 0u64;
        check(unsafe {
            sys::seat_body_copy_influences(
                self.as_ptr(),
                influences,
                joints.as_mut_ptr(),
                weights.as_mut_ptr(),
                n as u64,
                &mut written,
            )
        })?;
        Ok((joints, weights))
    }
}

impl Importance {
    pub fn summary(&self) -> Result<sys::seat_importance_summary_t> {
        copy::filled(sys::seat_importance_summary, self.as_ptr())
    }
    /// Pa per vertex.
    pub fn pressure(&self) -> Result<Vec<f64>> {
        Ok(copy::rows::<_, _, 1>(sys::seat_importance_copy_pressure, self.as_ptr())?
            .into_iter()
            .map(|[p]| p)
            .collect())
    }
    /// N per vertex, the caller's axes.
    pub fn forces(&self) -> Result<Vec<[f64; 3]>> {
        copy::rows(sys::seat_importance_copy_forces, self.as_ptr())
    }
    /// The importance the fitting uses per vertex (the pressure, or the host's own).
    pub fn importance(&self) -> Result<Vec<f64>> {
        Ok(copy::rows::<_, _, 1>(sys::seat_importance_copy_importance, self.as_ptr())?
            .into_iter()
            .map(|[w]| w)
            .collect())
    }
}

impl Seat {
    /// (rows, cols) of faces; the grid has (rows + 1) x (cols + 1) vertices.
    pub fn grid_dims(&self) -> Result<(u32, u32)> {
        let (mut rows, mut cols) = (0u32, 0u32);
        check(unsafe { sys::seat_result_grid_dims(self.as_ptr(), &mut rows, &mut cols) })?;
        Ok((rows, cols))
    }
    /// The grid's vertices, row-major (the control mesh).
    pub fn vertices(&self) -> Result<Vec<[f64; 3]>> {
        copy::rows(sys::seat_result_copy_vertices, self.as_ptr())
    }
    /// Into the caller's slice (reused across slider moves); Ok(vertices written).
    pub fn vertices_into(&self, dst: &mut [[f64; 3]]) -> Result<usize> {
        copy::into(sys::seat_result_copy_vertices, self.as_ptr(), dst)
    }
    pub fn quads(&self) -> Result<Vec<[u32; 4]>> {
        copy::rows(sys::seat_result_copy_quads, self.as_ptr())
    }
    pub fn quads_into(&self, dst: &mut [[u32; 4]]) -> Result<usize> {
        copy::into(sys::seat_result_copy_quads, self.as_ptr(), dst)
    }
    pub fn faces(&self) -> Result<Vec<sys::seat_face_t>> {
        copy::items(sys::seat_result_copy_faces, self.as_ptr())
    }
    pub fn planes(&self) -> Result<Vec<sys::seat_plane_t>> {
        copy::items(sys::seat_result_copy_planes, self.as_ptr())
    }
    /// Vertices of the faces outside the grid; their indices count on from the grid's.
    pub fn extra_vertices(&self) -> Result<Vec<[f64; 3]>> {
        copy::rows(sys::seat_result_copy_extra_vertices, self.as_ptr())
    }
    pub fn extra_quads(&self) -> Result<Vec<[u32; 4]>> {
        copy::rows(sys::seat_result_copy_extra_quads, self.as_ptr())
    }
    pub fn extra_faces(&self) -> Result<Vec<sys::seat_face_t>> {
        copy::items(sys::seat_result_copy_extra_faces, self.as_ptr())
    }
    pub fn metrics(&self) -> Result<sys::seat_metrics_t> {
        copy::filled(sys::seat_result_metrics, self.as_ptr())
    }
}
