// Test helpers: where the repository, the fixtures and the tools are, and the
// manikin's arrays as a BodyData to corrupt.
using System;
using System.Diagnostics;
using System.IO;
using NUnit.Framework;
using Seat;
using Seat.Interop;

namespace Seat.Tests {

  static class Support {
    /// <summary>$SEAT_REPO, else the first folder above the test assembly that
    /// holds include/seat.h.</summary>
    public static string Repo {
      get {
        var env = Environment.GetEnvironmentVariable("SEAT_REPO");
        if (!string.IsNullOrEmpty(env))
          return env;
        var dir = Path.GetDirectoryName(typeof(Support).Assembly.Location);
        while (dir != null && !File.Exists(Path.Combine(dir, "include", "seat.h")))
          dir = Path.GetDirectoryName(dir);
        if (dir == null)
          throw new InvalidOperationException("set SEAT_REPO to the repository");
        return dir;
      }
    }

    /// <summary>../shared/data/fixtures beside the repository, or
    /// $SEAT_FIXTURES; the test is ignored when absent (the unit tests pass on
    /// the manikin alone).</summary>
    public static string FixtureStem(string name) {
      var dir = Environment.GetEnvironmentVariable("SEAT_FIXTURES");
      if (string.IsNullOrEmpty(dir))
        dir = Path.Combine(Path.GetDirectoryName(Repo), "shared", "data", "fixtures");
      if (!Directory.Exists(dir))
        Assert.Ignore("no fixture bodies (" + dir + " or $SEAT_FIXTURES)");
      return Path.Combine(dir, name);
    }

    /// <summary>Runs a program; its standard output, or a failed assertion
    /// with its error output.</summary>
    public static string Run(string file, string arguments) {
      var info = new ProcessStartInfo(file, arguments) {
        UseShellExecute = false, RedirectStandardOutput = true, RedirectStandardError = true
      };
      using (var p = Process.Start(info)) {
        var output = p.StandardOutput.ReadToEnd();
        var error = p.StandardError.ReadToEnd();
        p.WaitForExit();
        Assert.AreEqual(0, p.ExitCode, file + " " + arguments + ":\n" + output + error);
        return output;
      }
    }

    /// <summary>A body's arrays, four influences a vertex, weights as float.</summary>
    public static BodyData ArraysOf(Body body) {
      int[] joints;
      double[] weights;
      body.Influences(4, out joints, out weights);
      var skeleton = body.Joints();
      var data = new BodyData { Positions = body.Positions(),
                                Triangles = body.Triangles(),
                                SkinWeights = Array.ConvertAll(weights, w => (float)w),
                                SkinJoints = joints,
                                JointParents = Array.ConvertAll(skeleton, j => j.parent),
                                JointRoles = Array.ConvertAll(skeleton, j => j.role),
                                JointHeads = new double[skeleton.Length * 3],
                                JointTails = new double[skeleton.Length * 3] };
      for (int j = 0; j < skeleton.Length; j++) {
        Array.Copy(skeleton[j].head, 0, data.JointHeads, 3 * j, 3);
        Array.Copy(skeleton[j].tail, 0, data.JointTails, 3 * j, 3);
      }
      return data;
    }

    /// <summary>What holds for every seat: sizes agree with the grid, indices
    /// stay in range, faces outside the grid count on from its
    /// vertices.</summary>
    public static seat_metrics_t CheckSeat(SeatResult seat) {
      int rows = seat.Rows, cols = seat.Cols;
      var vertices = seat.Vertices();
      var quads = seat.Quads();
      Assert.AreEqual((rows + 1) * (cols + 1) * 3, vertices.Length);
      Assert.AreEqual(rows * cols * 4, quads.Length);
      Assert.AreEqual(rows * cols, seat.Faces().Length);
      foreach (var i in quads) Assert.That(i >= 0 && i < vertices.Length / 3);
      foreach (var x in vertices) Assert.That(!double.IsNaN(x) && !double.IsInfinity(x));
      int total = vertices.Length / 3 + seat.ExtraVertices().Length / 3;
      foreach (var i in seat.ExtraQuads()) Assert.That(i >= 0 && i < total);
      Assert.AreEqual(seat.ExtraQuads().Length / 4, seat.ExtraFaces().Length);
      foreach (var f in seat.ExtraFaces()) Assert.AreEqual(-1, f.column);
      return seat.Metrics();
    }
  }

}  // namespace Seat.Tests
