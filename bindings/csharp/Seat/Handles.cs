// The objects the library makes: a body, an importance map and a seat. Each
// owns its SafeHandle and is IDisposable; none refers to the context that
// made it, so they may be disposed in any order.
using System;
using System.Runtime.InteropServices;
using Seat.Interop;

namespace Seat {

  /// <summary>The copy-out protocol: ask for the size (dst null), then copy
  /// into an array of exactly that size.</summary>
  internal static class CopyOut {
    public delegate int Fn<H, T>(H handle, T[] dst, ulong capacity, out ulong written);

    public static T[] All<H, T>(H handle, Fn<H, T> fn) {
      ulong n;
      Statuses.Check(fn(handle, null, 0, out n));
      var dst = new T[n];
      if (n > 0)
        Statuses.Check(fn(handle, dst, n, out n));
      return dst;
    }

    /// <summary>Indices as int[], as .NET meshes take them.</summary>
    public static int[] Indices<H>(H handle, Fn<H, uint> fn) {
      var raw = All(handle, fn);
      var dst = new int[raw.Length];
      Buffer.BlockCopy(raw, 0, dst, 0, raw.Length * sizeof(uint));
      return dst;
    }
  }

  /// <summary>Output structs for the library to fill: struct_size set and
  /// every fixed-size array allocated, so marshalling never meets a null
  /// array.</summary>
  internal static class Structs {
    public static T Sized<T>()
        where T : struct {
      object s = new T();
      foreach (var f in typeof(T).GetFields()) {
        var size = f.GetCustomAttributes(typeof(MarshalAsAttribute), false);
        if (f.FieldType.IsArray && size.Length > 0)
          f.SetValue(s, Array.CreateInstance(f.FieldType.GetElementType(),
                                             ((MarshalAsAttribute)size[0]).SizeConst));
      }
      typeof(T).GetField("struct_size").SetValue(s, (uint)Marshal.SizeOf(typeof(T)));
      return (T)s;
    }

    public delegate int FillFn<H, T>(H handle, ref T output);

    /// <summary>Stats, a summary or metrics, filled by the library.</summary>
    public static T Filled<H, T>(H handle, FillFn<H, T> fill)
        where T : struct {
      var output = Sized<T>();
      Statuses.Check(fill(handle, ref output));
      return output;
    }
  }

  public abstract class Owned<H> : IDisposable
      where H : SeatHandle {
    readonly H handle;
    protected Owned(H handle) {
      this.handle = handle;
    }

    /// <summary>The raw handle, for calls through Seat.Interop.Native.</summary>
    public H Handle {
      get {
        if (handle.IsClosed)
          throw new ObjectDisposedException(GetType().Name);
        return handle;
      }
    }

    public void Dispose() {
      handle.Dispose();
    }
  }

  /// <summary>A validated posed body (seat_body_t), in the caller's units and
  /// axes.</summary>
  public sealed class Body : Owned<seat_body_t> {
    internal Body(seat_body_t h) : base(h) {}

    public seat_body_stats_t Stats() {
      return Structs.Filled<seat_body_t, seat_body_stats_t>(Handle, Native.seat_body_stats);
    }

    public double[] Positions() {
      return CopyOut.All<seat_body_t, double>(Handle, Native.seat_body_copy_positions);
    }
    public double[] Normals() {
      return CopyOut.All<seat_body_t, double>(Handle, Native.seat_body_copy_normals);
    }
    public int[] Triangles() {
      return CopyOut.Indices(Handle, Native.seat_body_copy_triangles);
    }
    public seat_joint_t[] Joints() {
      return CopyOut.All<seat_body_t, seat_joint_t>(Handle, Native.seat_body_copy_joints);
    }

    /// <summary>`influences` (joint, weight) pairs a vertex, largest first,
    /// padded with joint -1 and weight 0.</summary>
    public void Influences(int influences, out int[] joints, out double[] weights) {
      var n = (ulong)Stats().vertex_count;
      joints = new int[n * (ulong)influences];
      weights = new double[n * (ulong)influences];
      ulong written;
      Statuses.Check(Native.seat_body_copy_influences(Handle, (uint)influences, joints, weights, n,
                                                      out written));
    }
  }

  /// <summary>The importance map of a body (seat_importance_t).</summary>
  public sealed class Importance : Owned<seat_importance_t> {
    internal Importance(seat_importance_t h) : base(h) {}

    public seat_importance_summary_t Summary() {
      return Structs.Filled<seat_importance_t, seat_importance_summary_t>(
          Handle, Native.seat_importance_summary);
    }

    /// <summary>Pa per vertex.</summary>
    public double[] Pressure() {
      return CopyOut.All<seat_importance_t, double>(Handle, Native.seat_importance_copy_pressure);
    }
    /// <summary>N per vertex, x, y, z in the caller's axes.</summary>
    public double[] Forces() {
      return CopyOut.All<seat_importance_t, double>(Handle, Native.seat_importance_copy_forces);
    }
    public double[] Values() {
      return CopyOut.All<seat_importance_t, double>(Handle, Native.seat_importance_copy_importance);
    }
  }

  /// <summary>A fitted seat (seat_result_t): the grid, which is the control
  /// mesh (a Rhino SubD's cage), the faces outside it, the planes and the
  /// metrics. docs/bindings.md shows how to build RhinoCommon meshes from
  /// it.</summary>
  public sealed class SeatResult : Owned<seat_result_t> {
    internal SeatResult(seat_result_t h) : base(h) {}

    /// <summary>Faces in the grid's rows and columns; it has (Rows + 1) x
    /// (Cols + 1) vertices, row-major.</summary>
    public int Rows {
      get {
        uint r, c;
        Statuses.Check(Native.seat_result_grid_dims(Handle, out r, out c));
        return (int)r;
      }
    }
    public int Cols {
      get {
        uint r, c;
        Statuses.Check(Native.seat_result_grid_dims(Handle, out r, out c));
        return (int)c;
      }
    }

    /// <summary>The grid's vertices, x, y, z, in the body's units and axes.</summary>
    public double[] Vertices() {
      return CopyOut.All<seat_result_t, double>(Handle, Native.seat_result_copy_vertices);
    }
    /// <summary>Four vertex indices a face, its normal towards the body.</summary>
    public int[] Quads() {
      return CopyOut.Indices(Handle, Native.seat_result_copy_quads);
    }
    public seat_face_t[] Faces() {
      return CopyOut.All<seat_result_t, seat_face_t>(Handle, Native.seat_result_copy_faces);
    }
    public seat_plane_t[] Planes() {
      return CopyOut.All<seat_result_t, seat_plane_t>(Handle, Native.seat_result_copy_planes);
    }
    /// <summary>Vertices of the faces outside the grid (the initial model's
    /// armrests); their indices count on from the grid's.</summary>
    public double[] ExtraVertices() {
      return CopyOut.All<seat_result_t, double>(Handle, Native.seat_result_copy_extra_vertices);
    }
    public int[] ExtraQuads() {
      return CopyOut.Indices(Handle, Native.seat_result_copy_extra_quads);
    }
    public seat_face_t[] ExtraFaces() {
      return CopyOut.All<seat_result_t, seat_face_t>(Handle, Native.seat_result_copy_extra_faces);
    }

    public seat_metrics_t Metrics() {
      return Structs.Filled<seat_result_t, seat_metrics_t>(Handle, Native.seat_result_metrics);
    }
  }

}  // namespace Seat
