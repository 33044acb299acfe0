// Every error path: each kind of bad input gives its SeatException with the
// status and the library's message; cancellation gives SeatCancelledException;
// wrapper misuse gives the .NET exception for it.
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Seat;
using Seat.Interop;

namespace Seat.Tests {

  [TestFixture]
  public class ErrorTests {
    SeatContext ctx;
    Body manikin;

    [TestFixtureSetUp]
    public void SetUp() {
      ctx = new SeatContext();
      manikin = ctx.CreateManikin();
    }

    [TestFixtureTearDown]
    public void TearDown() {
      manikin.Dispose();
      ctx.Dispose();
    }

    static T[] Changed<T>(Array a, int index, T value) {
      var copy = (T[])a.Clone();
      copy[index] = value;
      return copy;
    }

    // (label, change to the manikin's arrays, status, a piece of the message)
    public static readonly object[][] BodyErrors = {
      new object[] { "not finite",
                     (Action<BodyData>)(d => d.Positions =
                                            Changed(d.Positions, 5 * 3 + 1, double.NaN)),
                     Abi.SEAT_ERR_NOT_FINITE, "positions[5] is not finite" },
      new object[] { "zero normal", (Action<BodyData>)(d => {
                       var n = Enumerable.Repeat(1.0, d.Positions.Length).ToArray();
                       for (int c = 0; c < 3; c++) n[7 * 3 + c] = 0;
                       d.Normals = n;
                     }),
                     Abi.SEAT_ERR_ZERO_NORMAL, "normals[7] has zero length" },
      new object[] { "index",
                     (Action<BodyData>)(d => d.Triangles = Changed(d.Triangles, 3 * 3 + 2,
                                                                   d.Positions.Length / 3)),
                     Abi.SEAT_ERR_INDEX_OUT_OF_RANGE, "triangles[3][2]" },
      new object[] { "negative weight",
                     (Action<BodyData>)(d => d.SkinWeights = Changed(d.SkinWeights, 4 * 4, -0.5f)),
                     Abi.SEAT_ERR_NEGATIVE_WEIGHT, "skin_weights[4][0] = -0.5 is negative" },
      new object[] { "zero weight sum", (Action<BodyData>)(d => {
                       var w = (float[])d.SkinWeights.Clone();
                       for (int c = 0; c < 4; c++) w[4 * 4 + c] = 0;
                       d.SkinWeights = w;
                     }),
                     Abi.SEAT_ERR_ZERO_WEIGHT_SUM, "skin_weights[4] sums to zero" },
      new object[] { "bad parent",
                     (Action<BodyData>)(d => d.JointParents = Changed(d.JointParents, 3, 99)),
                     Abi.SEAT_ERR_BAD_PARENT, "joint_parents[3] = 99" },
      new object[] { "cycle",
                     (Action<BodyData>)(d => d.JointParents = Changed(d.JointParents, 0, 2)),
                     Abi.SEAT_ERR_SKELETON_CYCLE, "is on a cycle" },
      new object[] { "bad role",
                     (Action<BodyData>)(d => d.JointRoles = Changed(d.JointRoles, 2, 77)),
                     Abi.SEAT_ERR_BAD_ROLE, "joint_roles[2] = 77" },
      new object[] { "missing role",
                     (Action<BodyData>)(d => d.JointRoles =
                                            Changed(d.JointRoles, 0, Abi.SEAT_ROLE_OTHER)),
                     Abi.SEAT_ERR_MISSING_ROLE, "required role pelvis" },
      new object[] { "scale", (Action<BodyData>)(d => d.UnitsPerMetre = 0.001),
                     Abi.SEAT_ERR_BODY_SCALE, "set units_per_metre = 1" },
      new object[] { "rotated", (Action<BodyData>)(d => d.ForwardAxis = Abi.SEAT_AXIS_POS_X),
                     Abi.SEAT_ERR_ROTATED, "the body looks rotated" },
      new object[] { "inverted", (Action<BodyData>)(d => {
                       var t = (int[])d.Triangles.Clone();
                       for (int i = 0; i < t.Length; i += 3) {
                         var a = t[i];
                         t[i] = t[i + 2];
                         t[i + 2] = a;
                       }
                       d.Triangles = t;
                     }),
                     Abi.SEAT_ERR_INVERTED_MESH, "wound clockwise" },
      new object[] { "count", (Action<BodyData>)(d => {
                       d.SkinWeights =
                           ((float[])d.SkinWeights).Take(d.SkinWeights.Length - 4).ToArray();
                       d.SkinJoints = ((int[])d.SkinJoints).Take(d.SkinJoints.Length - 4).ToArray();
                     }),
                     Abi.SEAT_ERR_BAD_COUNT, "must equal positions.count" },
      new object[] { "argument", (Action<BodyData>)(d => d.UpAxis = 9),
                     Abi.SEAT_ERR_INVALID_ARGUMENT, "up_axis 9 is not a SEAT_AXIS_* value" },
    };

    [Test, TestCaseSource("BodyErrors")]
    public void BodyError(string label, Action<BodyData> change, int status, string message) {
      var data = Support.ArraysOf(manikin);
      change(data);
      var e = Assert.Throws<SeatException>(() => ctx.CreateBody(data).Dispose(), label);
      Assert.AreEqual(status, e.Status, e.Message);
      Assert.AreEqual(Statuses.Name(status), e.StatusName);
      StringAssert.Contains(message, e.LibraryMessage);
      StringAssert.StartsWith(e.StatusName + ": ", e.Message);
      Assert.AreEqual(e.LibraryMessage, ctx.LastError);
    }

    static void Expect(int status, string message, TestDelegate call) {
      var e = Assert.Throws<SeatException>(call);
      Assert.AreEqual(status, e.Status, e.Message);
      StringAssert.Contains(message, e.LibraryMessage);
    }

    [Test]
    public void CallErrors() {
      var tall = Defaults.Manikin();
      tall.stature_m = 3;
      Expect(Abi.SEAT_ERR_OUT_OF_RANGE, "stature_m 3 is outside", () => ctx.CreateManikin(tall));
      var standing = Defaults.Manikin();
      standing.pose = Abi.SEAT_POSE_STANDING;
      using (var body = ctx.CreateManikin(standing))
          Expect(Abi.SEAT_ERR_UNSUPPORTED_POSE, "no seat contact", () => ctx.Generate(body));
      var flags = Defaults.Generate();
      flags.flags = 1u << 20;
      Expect(Abi.SEAT_ERR_INVALID_ARGUMENT, "flags 0x100000",
             () => ctx.Generate(manikin, null, flags));
      var none = Defaults.Importance();
      none.supported_roles = Abi.SEAT_ROLES_NONE;
      Expect(Abi.SEAT_ERR_UNSUPPORTABLE, "no vertex may be supported",
             () => ctx.ComputeImportance(manikin, none));
      var short_ = Defaults.Importance();
      short_.max_iterations = 1;
      Expect(Abi.SEAT_ERR_NO_CONVERGENCE, "reached max_iterations (1)",
             () => ctx.ComputeImportance(manikin, short_));
      Expect(Abi.SEAT_ERR_BAD_COUNT, "rotations",
             () => ctx.Pose(manikin, new double[12], Abi.SEAT_ROTATION_LOCAL));
      var unsigned = Support.ArraysOf(manikin);  // roles must be int32
      unsigned.JointRoles = Array.ConvertAll((int[]) unsigned.JointRoles, r => (uint)r);
      Expect(Abi.SEAT_ERR_BAD_ARRAY_TYPE, "joint_roles", () => ctx.CreateBody(unsigned));
    }

    [Test]
    public void CancelledByTheProgressHandler() {
      using (var c = new SeatContext()) {
        c.Progress += (s, e) => e.Cancel = true;
        var e2 = Assert.Throws<SeatCancelledException>(() => c.Generate(manikin));
        Assert.AreEqual(Abi.SEAT_ERR_CANCELLED, e2.Status);
        StringAssert.Contains("cancelled by the progress callback", e2.LibraryMessage);
        Assert.IsInstanceOf<OperationCanceledException>(e2);
      }
    }

    [Test]
    public void EveryStatusHasItsName() {
      var codes = typeof(Abi).GetFields().Where(f => f.Name.StartsWith("SEAT_ERR_")).ToList();
      Assert.AreEqual(27, codes.Count);
      foreach (var f in codes) {
        var e = new SeatException((int)f.GetRawConstantValue(), "m");
        Assert.AreEqual(f.Name, e.StatusName);
        Assert.AreEqual(f.Name + ": m", e.Message);
      }
      Assert.AreEqual("SEAT_ERR_UNKNOWN", new SeatException(999, "").Message);
    }

    [Test]
    public void WrapperErrors() {
      var data = Support.ArraysOf(manikin);
      data.Positions = ((double[])data.Positions).Take(data.Positions.Length - 1).ToArray();
      var e = Assert.Throws<ArgumentException>(() => ctx.CreateBody(data));
      StringAssert.Contains("Positions: ", e.Message);
      var longs = Support.ArraysOf(manikin);
      longs.JointParents = new long[longs.JointParents.Length];
      StringAssert.Contains("double[], float[], int[] or uint[]",
                            Assert.Throws<ArgumentException>(() => ctx.CreateBody(longs)).Message);
      Assert.Throws<ArgumentNullException>(() => ctx.CreateBody(null));
      var seat = ctx.Generate(manikin);
      seat.Dispose();
      Assert.Throws<ObjectDisposedException>(() => seat.Vertices());
    }

    [Test]
    public void HandlerExceptionIsThrownAfterTheCall() {
      using (var c = new SeatContext()) {
        EventHandler<ProgressEventArgs> fail =
            (s, e) => { throw new KeyNotFoundException("from the handler"); };
        c.Progress += fail;
        var e2 = Assert.Throws<KeyNotFoundException>(() => c.Generate(manikin));
        Assert.AreEqual("from the handler", e2.Message);
        c.Progress -= fail;
        using (var seat = c.Generate(manikin))
            Assert.AreEqual(7u, seat.Metrics().rows);  // still works
      }
    }
  }

}  // namespace Seat.Tests
