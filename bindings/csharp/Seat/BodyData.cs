// A body as managed arrays, handed to the library as seat_array_t views of
// the pinned arrays (the library copies them during the call).
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using Seat.Interop;

namespace Seat {

  /// <summary>A posed body for SeatContext.CreateBody (seat_body_desc_t; seat.h
  /// says what each array holds). Real arrays are double[] or float[] (Rhino's
  /// float vertex arrays go in as they are), index arrays int[] or uint[], all
  /// flat: Positions x, y, z, x, y, z, ... Units and axes are the caller's:
  /// UnitsPerMetre (0 = metres), UpAxis and ForwardAxis (Abi.SEAT_AXIS_*, 0 =
  /// +Z up, facing -X).</summary>
  public sealed class BodyData {
    public Array Positions;     // V x 3, required
    public Array Normals;       // V x 3, optional (computed when null)
    public Array Triangles;     // T x 3, required, counter-clockwise from outside
    public Array SkinWeights;   // V x k, required: dense (k = joints) or with SkinJoints
    public Array SkinJoints;    // V x k, optional: the joint of each weight
    public Array JointParents;  // J, int[]: -1 for a root
    public Array JointRoles;    // J, int[]: Abi.SEAT_ROLE_*
    public Array JointHeads;    // J x 3
    public Array JointTails;    // J x 3
    public double UnitsPerMetre;
    public int UpAxis;
    public int ForwardAxis;
    public double MassKg;  // 0 = the enclosed volume x 1010 kg/m^3

    /// <summary>The desc, with every array pinned until the pins are
    /// disposed.</summary>
    internal seat_body_desc_t Describe(Pins pins) {
      if (Positions == null)
        throw new ArgumentNullException("Positions");
      if (SkinWeights == null)
        throw new ArgumentNullException("SkinWeights");
      int vertices = Rows(Positions, 3, "Positions");
      int k = SkinWeights.Length / Math.Max(vertices, 1);
      seat_body_desc_t d;
      Native.seat_body_desc_init(out d);
      d.positions = pins.View(Positions, 3, "Positions");
      d.normals = pins.View(Normals, 3, "Normals");
      d.triangles = pins.View(Triangles, 3, "Triangles");
      d.skin_weights = pins.View(SkinWeights, Math.Max(k, 1), "SkinWeights");
      d.skin_joints = pins.View(SkinJoints, Math.Max(k, 1), "SkinJoints");
      d.joint_parents = pins.View(JointParents, 1, "JointParents");
      d.joint_roles = pins.View(JointRoles, 1, "JointRoles");
      d.joint_heads = pins.View(JointHeads, 3, "JointHeads");
      d.joint_tails = pins.View(JointTails, 3, "JointTails");
      d.units_per_metre = UnitsPerMetre;
      d.up_axis = UpAxis;
      d.forward_axis = ForwardAxis;
      d.mass_kg = MassKg;
      return d;
    }

    internal static int Rows(Array a, int components, string name) {
      if (a.Length % components != 0)
        throw new ArgumentException(
            string.Format("{0}: {1} numbers are not rows of {2}", name, a.Length, components),
            name);
      return a.Length / components;
    }
  }

  /// <summary>Pinned arrays for the length of one call.</summary>
  internal sealed class Pins : IDisposable {
    readonly List<GCHandle> handles = new List<GCHandle>();

    // By the exact type: the runtime lets a uint[] pass for an int[] (`is`).
    static int ScalarType(Array a, string name) {
      var t = a.GetType();
      if (t == typeof(double[]))
        return Abi.SEAT_SCALAR_F64;
      if (t == typeof(float[]))
        return Abi.SEAT_SCALAR_F32;
      if (t == typeof(int[]))
        return Abi.SEAT_SCALAR_I32;
      if (t == typeof(uint[]))
        return Abi.SEAT_SCALAR_U32;
      throw new ArgumentException(name + ": a double[], float[], int[] or uint[] is needed", name);
    }

    /// <summary>A packed view of `a` as rows of `components`; a null array is
    /// "not given".</summary>
    public seat_array_t View(Array a, int components, string name) {
      var view = new seat_array_t();
      if (a == null)
        return view;
      view.scalar_type = ScalarType(a, name);
      view.count = (ulong)BodyData.Rows(a, components, name);
      view.components = components;
      if (a.Length > 0) {
        var pin = GCHandle.Alloc(a, GCHandleType.Pinned);
        handles.Add(pin);
        view.data = pin.AddrOfPinnedObject();
      }
      return view;
    }

    public void Dispose() {
      foreach (var h in handles) h.Free();
      handles.Clear();
    }
  }

}  // namespace Seat
