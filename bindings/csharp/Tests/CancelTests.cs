// Cancellation from another thread: through a CancellationToken, as a
// task-capable Grasshopper component does, and through RequestCancel.
using System;
using System.Threading;
using NUnit.Framework;
using Seat;
using Seat.Interop;

namespace Seat.Tests {

  [TestFixture]
  public class CancelTests {
    /// <summary>Runs Generate with a Progress handler that, when the
    /// optimisation starts, lets another thread cancel and waits until it has,
    /// so the test does not depend on timing.</summary>
    static Exception GenerateCancelledFromAnotherThread(Action<SeatContext> cancel,
                                                        CancellationToken token) {
      using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) {
        var started = new ManualResetEventSlim();
        var sent = new ManualResetEventSlim();
        int canceller = 0;
      var thread = new Thread(() => {
        if (!started.Wait(10000)) return;
      canceller = Thread.CurrentThread.ManagedThreadId;
      cancel(ctx);
      sent.Set();
      });
      thread.Start();
      ctx.Progress += (s, e) => {
        if (e.Stage == Abi.SEAT_STAGE_OPTIMIZE && !started.IsSet) {
          started.Set();
          Assert.That(sent.Wait(10000), "the other thread cancelled");
        }
      };
      Exception caught = null;
      try {
        ctx.Generate(body, null, null, token).Dispose();
      } catch (Exception e) {
        caught = e;
      }
      thread.Join();
      Assert.AreNotEqual(Thread.CurrentThread.ManagedThreadId, canceller);
      using (var seat = ctx.Generate(body))
          Assert.AreEqual(7u, seat.Metrics().rows);  // dropped after its call
      return caught;
    }
  }

  [Test]
  public void TokenCancelledFromAnotherThread() {
    using (var cts = new CancellationTokenSource()) {
      var e = GenerateCancelledFromAnotherThread(ctx => cts.Cancel(), cts.Token);
      Assert.IsInstanceOf<SeatCancelledException>(e);
      var c = (SeatCancelledException)e;
      Assert.AreEqual(cts.Token, c.CancellationToken);
      Assert.AreEqual(Abi.SEAT_ERR_CANCELLED, c.Status);
      StringAssert.Contains("cancel", c.LibraryMessage);
    }
  }

  [Test]
  public void RequestCancelFromAnotherThread() {
    var e = GenerateCancelledFromAnotherThread(ctx => ctx.RequestCancel(), CancellationToken.None);
    Assert.IsInstanceOf<SeatCancelledException>(e);
    StringAssert.Contains("cancel", ((SeatCancelledException)e).LibraryMessage);
  }

  [Test]
  public void AnAlreadyCancelledTokenStartsNothing() {
    using (var ctx = new SeatContext()) using (var body = ctx.CreateManikin()) {
      var token = new CancellationToken(true);
      Assert.Throws<OperationCanceledException>(() => ctx.Generate(body, null, null, token));
    }
  }
}

}  // namespace Seat.Tests
