// The raw P/Invoke layer over include/seat.h, one to one, with the header's
// names and in its order: the handle types and the functions (here), the
// constants (Abi.cs), the structs and the progress delegate (Structs.cs). The
// safe API (SeatContext, Body, ...) is built on it. Tests/AbiManifestTests.cs
// reads all of it back by reflection and compares it with the header
// (bindings/abi_manifest.py); after an ABI change add the new constant, field
// (at the end of its struct) or function here (docs/bindings.md, "After an ABI
// change").
//
// Types are the ABI's fixed-width ones: no bool, no long, no size_t, pointers
// as IntPtr, handles as SafeHandle subclasses, arrays as managed arrays
// (pinned by the marshaller for the call). Fixed-size arrays in structs are
// ByValArray, so callers need no unsafe code.
using System;
using System.Runtime.InteropServices;

namespace Seat.Interop {

  /// <summary>The C type of an IntPtr parameter or return value that is not
  /// `void*` (a library string, a handle passed to its destroy function).</summary>
  [AttributeUsage(AttributeTargets.Parameter | AttributeTargets.ReturnValue)]
  public sealed class CTypeAttribute : Attribute {
    public CTypeAttribute(string type) {
      Type = type;
    }
    public string Type { get; private set; }
  }

  /// <summary>An owned library handle, destroyed once by the SafeHandle
  /// machinery (Dispose or the finalizer). The marshaller makes one for every
  /// `out` handle; an invalid (zero) one passes NULL.</summary>
  public abstract class SeatHandle : SafeHandle {
    protected SeatHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid {
      get { return handle == IntPtr.Zero; }
    }
  }

  public sealed class seat_context_t : SeatHandle {
    protected override bool ReleaseHandle() {
      Native.seat_context_destroy(handle);
      return true;
    }
  }

  public sealed class seat_body_t : SeatHandle {
    protected override bool ReleaseHandle() {
      Native.seat_body_destroy(handle);
      return true;
    }
  }

  public sealed class seat_importance_t : SeatHandle {
    /// <summary>NULL, for seat_generate without a map.</summary>
    public static seat_importance_t Null() {
      return new seat_importance_t();
    }
    protected override bool ReleaseHandle() {
      Native.seat_importance_destroy(handle);
      return true;
    }
  }

  public sealed class seat_result_t : SeatHandle {
    protected override bool ReleaseHandle() {
      Native.seat_result_destroy(handle);
      return true;
    }
  }

  public sealed class seat_solid_t : SeatHandle {
    protected override bool ReleaseHandle() {
      Native.seat_solid_destroy(handle);
      return true;
    }
  }

  /// <summary>Every function of seat.h.</summary>
  public static class Native {
    /// <summary>The library's name for DllImport: libseat.so on Linux,
    /// libseat.dylib on macOS, seat.dll on Windows (docs/bindings.md says how
    /// a plugin makes the runtime find it beside its assembly).</summary>
    public const string Library = "seat";
    const CallingConvention C = CallingConvention.Cdecl;

    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_status_string(int status);
    [DllImport(Library, CallingConvention = C)]
    public static extern uint seat_version_number();
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_version_string();
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_context_desc_init(out seat_context_desc_t desc);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_context_create(ref seat_context_desc_t desc,
                                                 out seat_context_t ctx);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_context_destroy([CType("seat_context_t*")] IntPtr ctx);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_context_last_error(seat_context_t ctx);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_stage_name(int stage);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_context_set_progress(seat_context_t ctx, seat_progress_fn fn,
                                                       IntPtr user);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_context_request_cancel(seat_context_t ctx);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_role_name(int role);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_body_desc_init(out seat_body_desc_t desc);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_create(seat_context_t ctx, ref seat_body_desc_t desc,
                                              out seat_body_t body);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_body_destroy([CType("seat_body_t*")] IntPtr body);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_stats(seat_body_t body, ref seat_body_stats_t stats);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_copy_positions(seat_body_t body, [Out] double[] dst,
                                                      ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_copy_normals(seat_body_t body, [Out] double[] dst,
                                                    ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_copy_triangles(seat_body_t body, [Out] uint[] dst,
                                                      ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_copy_joints(seat_body_t body, [Out] seat_joint_t[] dst,
                                                   ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_copy_influences(seat_body_t body, uint influences,
                                                       [Out] int[] joints, [Out] double[] weights,
                                                       ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_pose_init(out seat_pose_t pose);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_body_pose(seat_context_t ctx, seat_body_t rest,
                                            ref seat_pose_t pose, out seat_body_t body);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_pose_name(int pose);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_manikin_params_init(out seat_manikin_params_t p);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_manikin_create(seat_context_t ctx, ref seat_manikin_params_t p,
                                                 out seat_body_t body);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_importance_params_init(out seat_importance_params_t p);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_importance_compute(seat_context_t ctx, seat_body_t body,
                                                     ref seat_importance_params_t p,
                                                     out seat_importance_t map);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_importance_destroy([CType("seat_importance_t*")] IntPtr map);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_importance_summary(seat_importance_t map,
                                                     ref seat_importance_summary_t summary);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_importance_copy_pressure(seat_importance_t map,
                                                           [Out] double[] dst, ulong capacity,
                                                           out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_importance_copy_forces(seat_importance_t map, [Out] double[] dst,
                                                         ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_importance_copy_importance(seat_importance_t map,
                                                             [Out] double[] dst, ulong capacity,
                                                             out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_generate_params_init(out seat_generate_params_t p);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_generate(seat_context_t ctx, seat_body_t body,
                                           seat_importance_t importance,
                                           ref seat_generate_params_t p, out seat_result_t result);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_result_destroy([CType("seat_result_t*")] IntPtr result);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_grid_dims(seat_result_t result, out uint rows,
                                                   out uint cols);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_vertices(seat_result_t result, [Out] double[] dst,
                                                       ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_quads(seat_result_t result, [Out] uint[] dst,
                                                    ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_faces(seat_result_t result, [Out] seat_face_t[] dst,
                                                    ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_planes(seat_result_t result, [Out] seat_plane_t[] dst,
                                                     ulong capacity, out ulong written);
    // 0.6.0
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_extra_vertices(seat_result_t result,
                                                             [Out] double[] dst, ulong capacity,
                                                             out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_extra_quads(seat_result_t result, [Out] uint[] dst,
                                                          ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_extra_faces(seat_result_t result,
                                                          [Out] seat_face_t[] dst, ulong capacity,
                                                          out ulong written);
    // 0.7.0
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_surface_dims(seat_result_t result, out uint rows,
                                                      out uint cols);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_vertices(seat_result_t result,
                                                               [Out] double[] dst, ulong capacity,
                                                               out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_normals(seat_result_t result,
                                                              [Out] double[] dst, ulong capacity,
                                                              out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_quads(seat_result_t result, [Out] uint[] dst,
                                                            ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_control_faces(seat_result_t result,
                                                                    [Out] uint[] dst,
                                                                    ulong capacity,
                                                                    out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_locked(seat_result_t result, [Out] byte[] dst,
                                                             ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_locked(seat_result_t result, [Out] byte[] dst,
                                                     ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_surface_pressure(seat_result_t result,
                                                               [Out] double[] dst, ulong capacity,
                                                               out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_metrics(seat_result_t result, ref seat_metrics_t metrics);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_fit_step_name(int step);
    [DllImport(Library, CallingConvention = C)]
    [return:CType("char*")]
    public static extern IntPtr seat_armrest_reason_name(int reason);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_body_contact_pressure(seat_result_t result,
                                                                    [Out] double[] dst,
                                                                    ulong capacity,
                                                                    out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_result_copy_seat_contact_pressure(seat_result_t result,
                                                                    [Out] double[] dst,
                                                                    ulong capacity,
                                                                    out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_solid_params_init(out seat_solid_params_t p);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_solid_create(seat_context_t ctx, seat_result_t result,
                                               ref seat_solid_params_t p, out seat_solid_t solid);
    [DllImport(Library, CallingConvention = C)]
    public static extern void seat_solid_destroy([CType("seat_solid_t*")] IntPtr solid);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_solid_max_thickness(seat_context_t ctx, seat_result_t result,
                                                      out double thickness);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_solid_stats(seat_solid_t solid, ref seat_solid_stats_t stats);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_solid_copy_vertices(seat_solid_t solid, [Out] double[] dst,
                                                      ulong capacity, out ulong written);
    [DllImport(Library, CallingConvention = C)]
    public static extern int seat_solid_copy_triangles(seat_solid_t solid, [Out] uint[] dst,
                                                       ulong capacity, out ulong written);
  }

}  // namespace Seat.Interop
