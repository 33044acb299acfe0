using System;
using System.Globalization;
using Seat;

static class Readme {
  static void Main() {
    using (var ctx = new SeatContext()) {
      var p = Defaults.Manikin();
      p.stature_m = 1.75;
      p.mass_kg = 75;
      p.pose = Seat.Interop.Abi.SEAT_POSE_UPRIGHT;
      using (var body = ctx.CreateManikin(p)) using (var seat = ctx.Generate(body)) {
        var share = 100 * seat.Metrics().supported_weight_share;
        Console.WriteLine("supported share of body weight: " +
                          share.ToString("F1", CultureInfo.InvariantCulture) + " %");
      }
    }
  }
}
