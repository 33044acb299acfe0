// Reads a body in the fixture format (data README section 7): NAME.obj (v, vn
// and f a//a lines, 1-based) and NAME.skel.json (joints; up to four weighted
// influences a vertex), into a BodyData.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Json;
using Seat;
using Seat.Interop;

namespace Seat.Tests {

  /// <summary>Decimal numbers parsed to the nearest double. Mono's
  /// double.Parse is off by one unit in the last place for about 1 in 2000 of
  /// the fixtures' 6-decimal numbers, which is enough to change the seat; a
  /// number of at most 15 digits is exactly M / 10^k, and IEEE division rounds
  /// that correctly.</summary>
  static class Numbers {
    static readonly double[] Powers = { 1,   1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15 };

    public static double Parse(string s) {
      int start = s.StartsWith("-") ? 1 : 0, dot = s.IndexOf('.');
      int decimals = dot < 0 ? 0 : s.Length - dot - 1;
      var digits =
          dot < 0 ? s.Substring(start) : s.Substring(start, dot - start) + s.Substring(dot + 1);
      long m;
      if (digits.Length > 15 ||
          !long.TryParse(digits, NumberStyles.None, CultureInfo.InvariantCulture, out m))
        return double.Parse(s, CultureInfo.InvariantCulture);
      var x = m / Powers[decimals];
      return start == 1 ? -x : x;
    }

    public static double Of(JsonValue v) {
      return Parse(v.ToString());
    }
  }

  sealed class Fixture {
    public BodyData Data;
    public long VertexCount, TriangleCount;
    public double VolumeM3;

    static void Floats(string[] parts, List<double> into) {
      for (int i = 1; i <= 3; i++) into.Add(Numbers.Parse(parts[i]));
    }

    public static Fixture Read(string stem) {
      var positions = new List<double>();
      var normals = new List<double>();
      var triangles = new List<int>();
      foreach (var line in File.ReadLines(stem + ".obj")) {
        var parts = line.Split(' ');
        if (parts[0] == "v")
          Floats(parts, positions);
        else if (parts[0] == "vn")
          Floats(parts, normals);
        else if (parts[0] == "f")
          for (int i = 1; i <= 3; i++) triangles.Add(int.Parse(parts[i].Split('/')[0]) - 1);
      }
      var skel = JsonValue.Parse(File.ReadAllText(stem + ".skel.json"));
      var roles = new Dictionary<string, int>();
      for (int r = 0; r < Abi.SEAT_ROLE_COUNT; r++) roles[Library.RoleName(r)] = r;
      var joints = (JsonArray)skel["joints"];
      int n = positions.Count / 3, k = 4;
      // float, as the command-line tool reads them, so both give the same seat
      var weights = new float[n * k];
      var weightJoints = new int[n * k];
      for (int i = 0; i < weightJoints.Length; i++) weightJoints[i] = -1;
      var rows = skel["weights"];
      for (int v = 0; v < n; v++) {
        var js = (JsonArray)rows["joint_indices"][v];
        var ws = (JsonArray)rows["joint_weights"][v];
        for (int i = 0; i < js.Count; i++) {
          weightJoints[v * k + i] = (int)js[i];
          weights[v * k + i] = (float)Numbers.Of(ws[i]);
        }
      }
      var data = new BodyData { Positions = positions.ToArray(),
                                Normals = normals.ToArray(),
                                Triangles = triangles.ToArray(),
                                SkinWeights = weights,
                                SkinJoints = weightJoints,
                                JointParents = new int[joints.Count],
                                JointRoles = new int[joints.Count],
                                JointHeads = new double[joints.Count * 3],
                                JointTails = new double[joints.Count * 3] };
      for (int j = 0; j < joints.Count; j++) {
        ((int[])data.JointParents)[j] = (int)joints[j]["parent"];
        ((int[])data.JointRoles)[j] = roles[(string)joints[j]["role"]];
        for (int c = 0; c < 3; c++) {
          ((double[])data.JointHeads)[3 * j + c] = Numbers.Of(joints[j]["head"][c]);
          ((double[])data.JointTails)[3 * j + c] = Numbers.Of(joints[j]["tail"][c]);
        }
      }
      return new Fixture { Data = data, VertexCount = (long)skel["vertex_count"],
                           TriangleCount = (long)skel["triangle_count"],
                           VolumeM3 = Numbers.Of(skel["volume_m3"]) };
    }
  }

}  // namespace Seat.Tests
