//! The copy-out protocol: ask for the size (dst NULL), then copy into a
//! buffer of exactly that size, or into the caller's slice.
use crate::error::{check, Error, Result};
use seat_sys as sys;

pub(crate) type CopyFn<H, S> = unsafe extern "C" fn(*const H, *mut S, u64, *mut u64) -> i32;

/// How many scalars (or structs) the copy-out would write.
pub(crate) fn size<H, S>(f: CopyFn<H, S>, handle: *const H) -> Result<usize> {
    let mut written = 0u64;
    check(unsafe { f(handle, std::ptr::null_mut(), 0, &mut written) })?;
    Ok(written as usize)
}

/// Copies rows of N scalars into `dst`; Ok(rows written). A slice that is too
/// small is SEAT_ERR_BUFFER_TOO_SMALL and is left untouched.
pub(crate) fn into<H, S: Copy, const N: usize>(
    f: CopyFn<H, S>,
    handle: *const H,
    dst: &mut [[S; N]],
) -> Result<usize> {
    let mut written = 0u64;
    let capacity = (dst.len() * N) as u64;
    check(unsafe { f(handle, dst.as_mut_ptr() as *mut S, capacity, &mut written) })?;
    Ok(written as usize / N)
}

/// All rows of N scalars, in a new Vec.
pub(crate) fn rows<H, S: Copy + Default, const N: usize>(
    f: CopyFn<H, S>,
    handle: *const H,
) -> Result<Vec<[S; N]>> {
    let scalars = size(f, handle)?;
    if scalars % N != 0 {
        return Err(Error::new(sys::SEAT_ERR_INTERNAL, "copy-out size is not whole rows"));
    }
    let mut out = vec![[S::default(); N]; scalars / N];
    let n = into(f, handle, &mut out)?;
    out.truncate(n);
    Ok(out)
}

/// All structs (faces, planes, joints), in a new Vec.
pub(crate) fn items<H, S: Copy>(f: CopyFn<H, S>, handle: *const H) -> Result<Vec<S>> {
    let n = size(f, handle)?;
    let mut out: Vec<S> = Vec::with_capacity(n);
    let mut written = 0u64;
    check(unsafe { f(handle, out.as_mut_ptr(), n as u64, &mut written) })?;
    // SAFETY: the library wrote `written` (<= n) structs; it never writes past capacity.
    unsafe { out.set_len((written as usize).min(n)) };
    Ok(out)
}

/// An output struct (stats, summary, metrics) the library fills.
pub(crate) fn filled<H, T: Copy>(
    f: unsafe extern "C" fn(*const H, *mut T) -> i32,
    handle: *const H,
) -> Result<T> {
    let mut out = sized::<T>();
    check(unsafe { f(handle, &mut out) })?;
    Ok(out)
}

/// A struct that starts with `struct_size`, zeroed with the size set.
pub(crate) fn sized<T: Copy>() -> T {
    let mut value = std::mem::MaybeUninit::<T>::zeroed();
    // SAFETY: every output struct of the ABI is plain data, valid when zeroed,
    // and begins with `uint32_t struct_size`.
    unsafe {
        *(value.as_mut_ptr() as *mut u32) = std::mem::size_of::<T>() as u32;
        value.assume_init()
    }
}
