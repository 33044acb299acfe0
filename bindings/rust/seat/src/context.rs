//! The context: the error sink, progress and cancel state, and the calls that
//! make bodies, maps and seats.
use crate::array::Array;
use crate::copy;
use crate::error::{Error, Result};
use crate::handles::{Body, Importance, Seat};
use crate::params::{GenerateParams, ImportanceParams, ManikinParams};
use seat_sys as sys;
use std::any::Any;
use std::cell::Cell;
use std::ffi::CStr;
use std::marker::PhantomData;
use std::ops::ControlFlow;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::ptr::{null, null_mut, NonNull};
use std::sync::Arc;

/// The handle itself, shared with the cancellers: the context is destroyed
/// when the last of them goes.
struct Raw(NonNull<sys::seat_context_t>);
// SAFETY: through a shared Raw only seat_context_request_cancel is called,
// which the ABI allows from any thread while another uses the context.
unsafe impl Send for Raw {}
unsafe impl Sync for Raw {}
impl Drop for Raw {
    fn drop(&mut self) {
        unsafe { sys::seat_context_destroy(self.0.as_ptr()) }
    }
}

/// A library context. `Send`, not `Sync`: one thread at a time makes calls on
/// it (they take `&mut self`); [`Canceller`] is the part other threads may hold.
pub struct Context {
    raw: Arc<Raw>,
    _not_sync: PhantomData<Cell<()>>,
}

/// Cancels the call running on its context, from any thread (`Send + Sync`).
/// The call returns `SEAT_ERR_CANCELLED` within 50 ms; a request made while
/// no call runs is dropped when the next call starts (seat.h).
#[derive(Clone)]
pub struct Canceller(Arc<Raw>);

impl Canceller {
    pub fn cancel(&self) -> Result<()> {
        crate::error::check(unsafe { sys::seat_context_request_cancel(self.0 .0.as_ptr()) })
    }
}

/// A body from borrowed arrays (`seat_body_desc_t`); see seat.h for each array.
pub struct BodyDesc<'a> {
    pub positions: Array<'a>,
    pub normals: Option<Array<'a>>,
    pub triangles: Array<'a>,
    pub skin_weights: Array<'a>,
    pub skin_joints: Option<Array<'a>>,
    pub joint_parents: Array<'a>,
    pub joint_roles: Array<'a>,
    pub joint_heads: Array<'a>,
    pub joint_tails: Array<'a>,
    /// 0 = metres.
    pub units_per_metre: f64,
    /// SEAT_AXIS_*; 0 = +Z.
    pub up_axis: i32,
    /// SEAT_AXIS_*; 0 = -X (the direction the person faces).
    pub forward_axis: i32,
    /// 0 = the enclosed volume x 1010 kg/m^3.
    pub mass_kg: f64,
}

/// What a progress callback returns: `ControlFlow::Break(())` cancels the call.
type Progress<'f> = &'f mut dyn FnMut(i32, f64) -> ControlFlow<()>;

struct ProgressState<'f> {
    progress: Progress<'f>,
    panic: Option<Box<dyn Any + Send>>,
}

unsafe extern "C" fn trampoline(user: *mut sys::c_void, stage: i32, fraction: f64) -> i32 {
    let state = &mut *(user as *mut ProgressState);
    if state.panic.is_some() {
        return 1;
    }
    // A panic must not unwind into C: keep it, cancel, and resume it after the call.
    match catch_unwind(AssertUnwindSafe(|| (state.progress)(stage, fraction))) {
        Ok(ControlFlow::Continue(())) => 0,
        Ok(ControlFlow::Break(())) => 1,
        Err(panic) => {
            state.panic = Some(panic);
            1
        }
    }
}

impl Context {
    pub fn new() -> Result<Context> {
        let mut desc = std::mem::MaybeUninit::<sys::seat_context_desc_t>::zeroed();
        let mut out = null_mut();
        let status = unsafe {
            sys::seat_context_desc_init(desc.as_mut_ptr());
            sys::seat_context_create(desc.as_ptr(), &mut out)
        };
        crate::error::check(status)?;
        let raw = Raw(NonNull::new(out).expect("seat_context_create gave NULL with SEAT_OK"));
        Ok(Context { raw: Arc::new(raw), _not_sync: PhantomData })
    }

    fn ptr(&self) -> *mut sys::seat_context_t {
        self.raw.0.as_ptr()
    }

    /// The message of the last call ("" after a success).
    pub fn last_error(&self) -> String {
        let p = unsafe { sys::seat_context_last_error(self.ptr()) };
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }

    pub fn canceller(&self) -> Canceller {
        Canceller(self.raw.clone())
    }

    fn check(&self, status: i32) -> Result<()> {
        if status == sys::SEAT_OK {
            Ok(())
        } else {
            Err(Error::new(status, self.last_error()))
        }
    }

    /// The built-in manikin (its joint_rotations and bone_directions are not read).
    pub fn manikin(&mut self, params: &ManikinParams) -> Result<Body> {
        let raw = params.raw();
        let mut out = null_mut();
        self.check(unsafe { sys::seat_manikin_create(self.ptr(), &raw, &mut out) })?;
        Ok(Body::adopt(out))
    }

    pub fn body(&mut self, d: &BodyDesc<'_>) -> Result<Body> {
        let mut desc = std::mem::MaybeUninit::<sys::seat_body_desc_t>::zeroed();
        let mut desc = unsafe {
            sys::seat_body_desc_init(desc.as_mut_ptr());
            desc.assume_init()
        };
        desc.positions = Array::as_raw(Some(&d.positions));
        desc.normals = Array::as_raw(d.normals.as_ref());
        desc.triangles = Array::as_raw(Some(&d.triangles));
        desc.skin_weights = Array::as_raw(Some(&d.skin_weights));
        desc.skin_joints = Array::as_raw(d.skin_joints.as_ref());
        desc.joint_parents = Array::as_raw(Some(&d.joint_parents));
        desc.joint_roles = Array::as_raw(Some(&d.joint_roles));
        desc.joint_heads = Array::as_raw(Some(&d.joint_heads));
        desc.joint_tails = Array::as_raw(Some(&d.joint_tails));
        desc.units_per_metre = d.units_per_metre;
        desc.up_axis = d.up_axis;
        desc.forward_axis = d.forward_axis;
        desc.mass_kg = d.mass_kg;
        let mut out = null_mut();
        self.check(unsafe { sys::seat_body_create(self.ptr(), &desc, &mut out) })?;
        Ok(Body::adopt(out))
    }

    /// Poses a rest body by joint rotations (seat_body_pose): quaternions
    /// (rows of 4) or row-major matrices (rows of 9), SEAT_ROTATION_*.
    pub fn pose(
        &mut self,
        rest: &Body,
        rotations: Array<'_>,
        space: i32,
        root_translation: [f64; 3],
    ) -> Result<Body> {
        let mut pose = copy::sized::<sys::seat_pose_t>();
        unsafe { sys::seat_pose_init(&mut pose) };
        pose.rotations = Array::as_raw(Some(&rotations));
        pose.space = space;
        pose.root_translation = root_translation;
        let mut out = null_mut();
        self.check(unsafe { sys::seat_body_pose(self.ptr(), rest.as_ptr(), &pose, &mut out) })?;
        Ok(Body::adopt(out))
    }

    /// The importance map (its host importance array is not read).
    pub fn importance(&mut self, body: &Body, params: &ImportanceParams) -> Result<Importance> {
        let raw = params.raw();
        let mut out = null_mut();
        self.run(None, |ctx| unsafe {
            sys::seat_importance_compute(ctx, body.as_ptr(), &raw, &mut out)
        })?;
        Ok(Importance::adopt(out))
    }

    /// The template seat fitted to the body; `importance` None computes the default map.
    pub fn generate(
        &mut self,
        body: &Body,
        importance: Option<&Importance>,
        params: &GenerateParams,
    ) -> Result<Seat> {
        self.generate_inner(body, importance, params, None)
    }

    /// As [`generate`](Self::generate), calling `progress(stage, fraction)` on
    /// this thread (SEAT_STAGE_*); returning `ControlFlow::Break(())` cancels,
    /// and a panic in it cancels the call and is resumed after it returns.
    pub fn generate_with_progress(
        &mut self,
        body: &Body,
        importance: Option<&Importance>,
        params: &GenerateParams,
        mut progress: impl FnMut(i32, f64) -> ControlFlow<()>,
    ) -> Result<Seat> {
        self.generate_inner(body, importance, params, Some(&mut progress))
    }

    fn generate_inner(
        &mut self,
        body: &Body,
        importance: Option<&Importance>,
        params: &GenerateParams,
        progress: Option<Progress<'_>>,
    ) -> Result<Seat> {
        let map = importance.map_or(null(), |m| m.as_ptr());
        let mut out = null_mut();
        self.run(progress, |ctx| unsafe {
            sys::seat_generate(ctx, body.as_ptr(), map, &params.0, &mut out)
        })?;
        Ok(Seat::adopt(out))
    }

    /// Runs a call that reports progress, with the callback set only for its duration.
    fn run(
        &mut self,
        progress: Option<Progress<'_>>,
        call: impl FnOnce(*mut sys::seat_context_t) -> i32,
    ) -> Result<()> {
        let mut state = progress.map(|p| ProgressState { progress: p, panic: None });
        let user = state.as_mut().map_or(null_mut(), |s| s as *mut ProgressState as *mut _);
        let f: Option<sys::seat_progress_fn> = state.as_ref().map(|_| trampoline as _);
        self.check(unsafe { sys::seat_context_set_progress(self.ptr(), f, user) })?;
        let status = call(self.ptr());
        unsafe { sys::seat_context_set_progress(self.ptr(), None, null_mut()) };
        if let Some(panic) = state.and_then(|s| s.panic) {
            resume_unwind(panic);
        }
        self.check(status)
    }
}
