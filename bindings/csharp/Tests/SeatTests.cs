// The C# wrapper on the built-in manikin and a fixture body: the seat, its
// arrays, the importance map, progress. The same cases as bindings/python and
// bindings/rust (docs/bindings.md, "What each wrapper's tests cover").
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Seat;
using Seat.Interop;

namespace Seat.Tests {

  [TestFixture]
  public class SeatTests {
    [Test]
    public void ManikinSeat() {
      using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) using (
          var seat = ctx.Generate(body)) {
        var m = Support.CheckSeat(seat);
        // the 3 x 7 template with border and ground rings, refined once as the
        // weighted fitting's control mesh
        Assert.AreEqual(Abi.SEAT_SURFACE_FITTED, m.surface_status);
        Assert.AreEqual(22, seat.Rows);
        Assert.AreEqual(14, seat.Cols);
        Assert.AreEqual(7u, m.rows);
        Assert.AreEqual(0u, m.validity);
        Assert.AreEqual(0ul, m.penetrating_vertices);
        Assert.AreEqual(Abi.SEAT_OPTIMIZE_APPLIED, m.optimize_status);
        Assert.That(m.supported_weight_share > 0.5 && m.supported_weight_share < 0.95);
        Assert.That(m.contact_peak_pressure_pa > 1000 && m.contact_peak_pressure_pa < 50000);
        var kinds = seat.Faces().Select(f => f.kind).ToList();
        foreach (var kind in new[] { Abi.SEAT_FACE_SUPPORT, Abi.SEAT_FACE_BORDER,
                                     Abi.SEAT_FACE_GROUND })
          Assert.Contains(kind, kinds);
        Assert.That(seat.Planes().Length > 0);
        Assert.AreEqual(0, seat.ExtraQuads().Length);  // the advanced model has none
        using (var again = ctx.Generate(body))
            CollectionAssert.AreEqual(seat.Vertices(), again.Vertices());
      }
    }

    [Test]
    public void InitialModelHasArmrestsOutsideTheGrid() {
      using (var ctx = new SeatContext()) {
        var p = Defaults.Manikin();
        p.pose = Abi.SEAT_POSE_FOREARMS_ON_ARMRESTS;
        var g = Defaults.Generate();
        g.model = Abi.SEAT_MODEL_INITIAL;
        using (var body = ctx.CreateManikin(p)) using (var seat = ctx.Generate(body, null, g)) {
          Support.CheckSeat(seat);
          var kinds = seat.ExtraFaces().Select(f => f.kind).ToList();
          Assert.AreEqual(2, kinds.Count(k => k == Abi.SEAT_FACE_ARMREST));
          Assert.AreEqual(2, kinds.Count(k => k == Abi.SEAT_FACE_CONNECTOR));
        }
      }
    }

    [Test]
    public void BodyFromFloatArraysRoundTrips() {
      using (var ctx = new SeatContext()) using (var manikin = ctx.CreateManikin()) {
        var data = Support.ArraysOf(manikin);
        var positions = (double[])data.Positions;
        data.Positions = Array.ConvertAll(positions, x => (float)x);  // as Rhino's Point3f arrays
        data.MassKg = 75;
        using (var body = ctx.CreateBody(data)) {
          var back = body.Positions();
          Assert.AreEqual(positions.Length, back.Length);
          for (int i = 0; i < back.Length; i++)
            Assert.AreEqual((double)(float)positions[i], back[i]);
          CollectionAssert.AreEqual(manikin.Triangles(), body.Triangles());
          Assert.AreEqual(manikin.Stats().vertex_count, body.Stats().vertex_count);
        }
      }
    }

    [Test]
    public void PoseMovesTheRestBody() {
      // identity rotations and a root translation move every vertex by it
      using (var ctx = new SeatContext()) using (var rest = ctx.CreateManikin()) {
        var rotations = new double[rest.Joints().Length * 4];
        for (int j = 3; j < rotations.Length; j += 4) rotations[j] = 1;
        using (var posed =
                   ctx.Pose(rest, rotations, Abi.SEAT_ROTATION_LOCAL, new[] { 0.1, 0.0, 0.0 })) {
          var a = rest.Positions();
          var b = posed.Positions();
          double worst = 0;
          for (int i = 0; i < a.Length; i++)
            worst = Math.Max(worst, Math.Abs(a[i] + (i % 3 == 0 ? 0.1 : 0.0) - b[i]));
          Assert.Less(worst, 1e-12);
        }
      }
    }

    [Test]
    public void ImportanceMap() {
      using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) using (
          var map = ctx.ComputeImportance(body)) {
        var s = map.Summary();
        var pressure = map.Pressure();
        Assert.AreEqual(body.Stats().vertex_count, (ulong)pressure.Length);
        Assert.AreEqual(pressure.Max(), s.peak_pressure_pa);
        Assert.AreEqual(s.body_weight_n, s.vertical_load_per_role_n.Sum(), 1e-6 * s.body_weight_n);
        using (var with = ctx.Generate(body, map)) using (var without = ctx.Generate(body))
            Assert.AreEqual(without.Metrics().supported_weight_share,
                            with.Metrics().supported_weight_share);
      }
    }

    [Test]
    public void ProgressReportsEveryStageInOrder() {
      using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) {
        var seen = new List<Tuple<int, double>>();
        ctx.Progress += (sender, e) => seen.Add(Tuple.Create(e.Stage, e.Fraction));
        ctx.Generate(body).Dispose();
        // the order they run in: the weighted fitting (4) before the metrics (3)
        int[] order = {0, 1, 2, 4, 3};
        var stages = seen.Select(s => order[s.Item1]).ToList();
        CollectionAssert.IsOrdered(stages);
        for (int stage = Abi.SEAT_STAGE_IMPORTANCE; stage <= Abi.SEAT_STAGE_WEIGHTED_FIT; stage++) {
          var f = seen.Where(s => s.Item1 == stage).Select(s => s.Item2).ToList();
          CollectionAssert.IsOrdered(f);
          Assert.AreEqual(0.0, f.First());
          Assert.AreEqual(1.0, f.Last());
        }
      }
    }

    const string FixtureName = "male_75_17_f0";

    [Test]
    public void FixtureBody() {
      var fixture = Fixture.Read(Support.FixtureStem(FixtureName));
      using (var ctx = new SeatContext()) using (var body = ctx.CreateBody(fixture.Data)) using (
          var seat = ctx.Generate(body)) {
        var s = body.Stats();
        Assert.AreEqual(13380ul, s.vertex_count);
        Assert.AreEqual((ulong)fixture.VertexCount, s.vertex_count);
        Assert.AreEqual((ulong)fixture.TriangleCount, s.triangle_count);
        Assert.AreEqual(fixture.VolumeM3, s.volume, 1e-6);  // 6 decimals in the JSON
        var m = Support.CheckSeat(seat);
        Assert.AreEqual(0u, m.validity);
        Assert.That(m.supported_weight_share > 0.3 && m.supported_weight_share < 0.95);
      }
    }

    // The number the tool printed (shortest round-trip digits), parsed
    // correctly rounded by double.Parse: Mono's System.Json (double) cast can
    // land on the neighbouring double (1928634.0280583822 -> ...824).
    static double Exact(System.Json.JsonValue v) {
      return double.Parse(v.ToString(), System.Globalization.CultureInfo.InvariantCulture);
    }

    [Test]
    public void FixtureSeatEqualsTheCommandLineTools() {
      var stem = Support.FixtureStem(FixtureName);
      var cli = Environment.GetEnvironmentVariable("SEAT_CLI");
      if (string.IsNullOrEmpty(cli))
        cli = System.IO.Path.Combine(Support.Repo, "build/apps/seat/seat");
      if (!System.IO.File.Exists(cli))
        Assert.Ignore("no command-line tool (build/apps/seat/seat or $SEAT_CLI)");
      var theirs = System.Json.JsonValue.Parse(
          Support.Run(cli, "generate " + stem + " -o \"\" --json"))["metrics"];
      using (var ctx = new SeatContext()) using (
          var body = ctx.CreateBody(Fixture.Read(stem).Data)) using (var seat =
                                                                         ctx.Generate(body)) {
        var m = seat.Metrics();
        Assert.AreEqual(Exact(theirs["supported_weight_share"]), m.supported_weight_share);
        Assert.AreEqual(Exact(theirs["total_support"]), m.total_support);
        Assert.AreEqual((long)theirs["supported_vertices"], (long)m.supported_vertices);
        Assert.AreEqual(Exact(theirs["contact_load_n"]), m.contact_load_n);
      }
    }
  }

}  // namespace Seat.Tests
