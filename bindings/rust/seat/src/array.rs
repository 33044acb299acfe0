//! Borrowed host arrays as `seat_array_t` views: rows of `N` scalars
//! (`&[[f64; 3]]` for positions, `&[[u32; 3]]` for triangles, `&[i32]` for
//! one a row). The library copies them during the call.
use seat_sys as sys;
use std::marker::PhantomData;

/// A scalar type the ABI takes in arrays.
pub trait Scalar: Copy {
    const TYPE: i32;
}
impl Scalar for f32 {
    const TYPE: i32 = sys::SEAT_SCALAR_F32;
}
impl Scalar for f64 {
    const TYPE: i32 = sys::SEAT_SCALAR_F64;
}
impl Scalar for i32 {
    const TYPE: i32 = sys::SEAT_SCALAR_I32;
}
impl Scalar for u32 {
    const TYPE: i32 = sys::SEAT_SCALAR_U32;
}

/// A view of borrowed rows; it cannot outlive the data.
#[derive(Clone, Copy)]
pub struct Array<'a> {
    raw: sys::seat_array_t,
    _data: PhantomData<&'a [u8]>,
}

impl<'a> Array<'a> {
    /// Rows of N scalars, packed.
    pub fn rows<T: Scalar, const N: usize>(rows: &'a [[T; N]]) -> Array<'a> {
        Array::raw(rows.as_ptr() as *const _, rows.len(), 0, T::TYPE, N)
    }
    /// One scalar a row.
    pub fn column<T: Scalar>(values: &'a [T]) -> Array<'a> {
        Array::raw(values.as_ptr() as *const _, values.len(), 0, T::TYPE, 1)
    }
    /// `count` rows of `components` scalars, row i starting at element
    /// `i * stride` of `data` (a column range of a wider table). None when the
    /// last row does not fit in `data` or a row is wider than the stride.
    pub fn strided<T: Scalar>(
        data: &'a [T],
        count: usize,
        components: usize,
        stride: usize,
    ) -> Option<Array<'a>> {
        let fits = count == 0 || (count - 1) * stride + components <= data.len();
        (fits && components <= stride).then(|| {
            let bytes = stride * std::mem::size_of::<T>();
            Array::raw(data.as_ptr() as *const _, count, bytes, T::TYPE, components)
        })
    }
    fn raw(data: *const sys::c_void, count: usize, stride: usize, ty: i32, n: usize) -> Array<'a> {
        Array {
            raw: sys::seat_array_t {
                data: if count == 0 { std::ptr::null() } else { data },
                count: count as u64,
                stride_bytes: stride as u64,
                scalar_type: ty,
                components: n as i32,
            },
            _data: PhantomData,
        }
    }
    pub(crate) fn as_raw(array: Option<&Array<'_>>) -> sys::seat_array_t {
        array.map(|a| a.raw).unwrap_or(sys::seat_array_t {
            data: std::ptr::null(),
            count: 0,
            stride_bytes: 0,
            scalar_type: 0,
            components: 0,
        })
    }
}
