// The examples run: the README's (the same text as Example/Readme.cs, which
// scripts/check_readme_examples.py checks) and the Grasshopper-shaped
// component.
using System.IO;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Seat;

namespace Seat.Tests {

  [TestFixture]
  public class ExampleTests {
    static string Exe(string name) {
      return Path.Combine(Path.GetDirectoryName(typeof(ExampleTests).Assembly.Location), name);
    }

    [Test]
    public void ReadmeExampleRuns() {
      var output = Support.Run("mono", Exe("Readme.exe"));
      var m = Regex.Match(output, @"^supported share of body weight: (\d+\.\d) %\n$");
      Assert.That(m.Success, output);
      using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) using (
          var seat = ctx.Generate(body)) {
        var share = 100 * seat.Metrics().supported_weight_share;
        Assert.AreEqual(share.ToString("F1", System.Globalization.CultureInfo.InvariantCulture),
                        m.Groups[1].Value);
      }
    }

    [Test]
    public void ComponentExampleSolvesCancelsAndReports() {
      var output = Support.Run("mono", Exe("SeatComponent.exe"));
      StringAssert.Contains(
          // the weighted fitting's control mesh: the 11 x 7 grid refined once
          "solve 1 (upright, advanced model):\n  Vertices: Double[1035]\n  Quads: Int32[1232]",
          output);
      StringAssert.Contains("  Extra quads: Int32[16]", output);  // the initial model's armrests
      StringAssert.Contains(
          "solve 4 (stature 3 m):\n  Message: SEAT_ERR_OUT_OF_RANGE: stature_m 3 is outside",
          output);
      // the newer solve cancels the older one unless it finished first (the
      // cancel path itself is tested without timing in CancelTests)
      Assert.That(Regex.IsMatch(output, @"solve 2: (cancelled while running|finished before)"),
                  output);
    }
  }

}  // namespace Seat.Tests
