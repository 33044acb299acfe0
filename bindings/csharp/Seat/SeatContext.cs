// The library context and the calls that make bodies, maps and seats, with
// progress as an event and cancellation through a CancellationToken.
using System;
using System.Runtime.ExceptionServices;
using System.Runtime.InteropServices;
using System.Threading;
using Seat.Interop;

namespace Seat {

  /// <summary>Progress of a long call: Stage (Abi.SEAT_STAGE_*) and Fraction
  /// (0 at the stage's start, 1 at its end). Set Cancel to stop the
  /// call.</summary>
  public sealed class ProgressEventArgs : EventArgs {
    internal ProgressEventArgs(int stage, double fraction) {
      Stage = stage;
      Fraction = fraction;
    }
    public int Stage { get; private set; }
    public string StageName {
      get { return Marshal.PtrToStringAnsi(Native.seat_stage_name(Stage)); }
    }
    public double Fraction { get; private set; }
    public bool Cancel { get; set; }
  }

  /// <summary>A library context (seat_context_t): the message of the last
  /// call, progress and cancel state. One thread at a time makes calls on it;
  /// a CancellationToken may be cancelled, and RequestCancel called, from any
  /// other thread. Progress is raised on the calling thread.</summary>
  public sealed class SeatContext : Owned<seat_context_t> {
    readonly seat_progress_fn trampoline;  // kept alive while the library holds it
    CancellationToken callToken;
    Exception handlerException;

    public SeatContext() : base(Create()) {
      trampoline = OnProgress;
    }

    static seat_context_t Create() {
      seat_context_desc_t desc;
      Native.seat_context_desc_init(out desc);
      seat_context_t ctx;
      Statuses.Check(Native.seat_context_create(ref desc, out ctx));
      return ctx;
    }

    /// <summary>Raised during Generate and ComputeImportance.</summary>
    public event EventHandler<ProgressEventArgs> Progress;

    /// <summary>The message of the last call ("" after a success).</summary>
    public string LastError {
      get { return Marshal.PtrToStringAnsi(Native.seat_context_last_error(Handle)); }
    }

    /// <summary>Stops the call running on this context (safe from any
    /// thread): it throws SeatCancelledException within 50 ms. A request
    /// made while no call runs is dropped when the next one starts.</summary>
    public void RequestCancel() {
      Statuses.Check(Native.seat_context_request_cancel(Handle));
    }

    /// <summary>The built-in manikin; Defaults.Manikin() gives the defaults.</summary>
    public Body CreateManikin(seat_manikin_params_t parameters) {
      seat_body_t body;
      Statuses.Check(Native.seat_manikin_create(Handle, ref parameters, out body), Handle);
      return new Body(body);
    }

    public Body CreateManikin() {
      return CreateManikin(Defaults.Manikin());
    }

    /// <summary>A body from managed arrays (validated; the arrays are copied).</summary>
    public Body CreateBody(BodyData data) {
      if (data == null)
        throw new ArgumentNullException("data");
      using (var pins = new Pins()) {
        var desc = data.Describe(pins);
        seat_body_t body;
        Statuses.Check(Native.seat_body_create(Handle, ref desc, out body), Handle);
        return new Body(body);
      }
    }

    /// <summary>Poses a rest body (seat_body_pose): rotations are quaternions
    /// (x, y, z, w a joint) or row-major 3x3 matrices (9 a joint).</summary>
    public Body Pose(Body rest, double[] rotations, int space, double[] rootTranslation = null) {
      if (rest == null)
        throw new ArgumentNullException("rest");
      int joints = rest.Joints().Length;
      int components = joints > 0 && rotations.Length == joints * 9 ? 9 : 4;
      using (var pins = new Pins()) {
        seat_pose_t pose;
        Native.seat_pose_init(out pose);
        pose.rotations = pins.View(rotations, components, "rotations");
        pose.space = space;
        if (rootTranslation != null)
          pose.root_translation = rootTranslation;
        seat_body_t body;
        Statuses.Check(Native.seat_body_pose(Handle, rest.Handle, ref pose, out body), Handle);
        return new Body(body);
      }
    }

    public Importance ComputeImportance(Body body, seat_importance_params_t? parameters = null,
                                        CancellationToken token = default(CancellationToken)) {
      var p = parameters ?? Defaults.Importance();
      seat_importance_t map = null;
      Run(token, () => Native.seat_importance_compute(Handle, body.Handle, ref p, out map));
      return new Importance(map);
    }

    /// <summary>The template seat fitted to the body; importance null computes
    /// the default map. Throws SeatException (the status and the library's
    /// message) or SeatCancelledException.</summary>
    public SeatResult Generate(Body body, Importance importance = null,
                               seat_generate_params_t? parameters = null,
                               CancellationToken token = default(CancellationToken)) {
      if (body == null)
        throw new ArgumentNullException("body");
      var p = parameters ?? Defaults.Generate();
      var map = importance != null ? importance.Handle : seat_importance_t.Null();
      seat_result_t result = null;
      Run(token, () => Native.seat_generate(Handle, body.Handle, map, ref p, out result));
      return new SeatResult(result);
    }

    /// <summary>Runs a call that reports progress: the trampoline is set for
    /// its length, the token cancels it from any thread, and an exception in a
    /// Progress handler cancels it and is thrown again after it returns (it
    /// must not unwind through the library).</summary>
    void Run(CancellationToken token, Func<int> call) {
      token.ThrowIfCancellationRequested();
      bool report = Progress != null || token.CanBeCanceled;
      callToken = token;
      handlerException = null;
      Statuses.Check(
          Native.seat_context_set_progress(Handle, report ? trampoline : null, IntPtr.Zero),
          Handle);
      int status;
      try {
        using (token.Register(() => Native.seat_context_request_cancel(Handle))) status = call();
      } finally {
        Native.seat_context_set_progress(Handle, null, IntPtr.Zero);
        callToken = default(CancellationToken);
      }
      if (handlerException != null)
        ExceptionDispatchInfo.Capture(handlerException).Throw();
      Statuses.Check(status, Handle, token);
    }

    int OnProgress(IntPtr user, int stage, double fraction) {
      try {
        // The token is checked here too: a cancel that lands just before the
        // call starts is dropped by the library (seat.h), never by us.
        if (callToken.IsCancellationRequested)
          return 1;
        var handler = Progress;
        if (handler == null)
          return 0;
        var e = new ProgressEventArgs(stage, fraction);
        handler(this, e);
        return e.Cancel ? 1 : 0;
      } catch (Exception ex) {
        handlerException = ex;
        return 1;
      }
    }
  }

  /// <summary>The library's defaults for each parameter struct (the *_init
  /// functions); change fields before passing one on.</summary>
  public static class Defaults {
    public static seat_manikin_params_t Manikin() {
      seat_manikin_params_t p;
      Native.seat_manikin_params_init(out p);
      return p;
    }
    public static seat_importance_params_t Importance() {
      seat_importance_params_t p;
      Native.seat_importance_params_init(out p);
      return p;
    }
    public static seat_generate_params_t Generate() {
      seat_generate_params_t p;
      Native.seat_generate_params_init(out p);
      return p;
    }
  }

  /// <summary>Library-wide names and the version.</summary>
  public static class Library {
    public static string Version {
      get { return Marshal.PtrToStringAnsi(Native.seat_version_string()); }
    }
    public static string PoseName(int pose) {
      return Marshal.PtrToStringAnsi(Native.seat_pose_name(pose));
    }
    public static string RoleName(int role) {
      return Marshal.PtrToStringAnsi(Native.seat_role_name(role));
    }
    /// <summary>Throws when the loaded library is of another major version or
    /// older than the header these declarations were written for.</summary>
    public static void CheckVersion() {
      uint v = Native.seat_version_number();
      if (v / 10000 != Abi.SEAT_VERSION_MAJOR || v < Abi.SEAT_VERSION_NUMBER)
        throw new InvalidOperationException(
            "libseat " + Version + " is not compatible with these bindings (" +
            Abi.SEAT_VERSION_MAJOR + "." + Abi.SEAT_VERSION_MINOR + ")");
    }
  }

}  // namespace Seat
