// Failed calls as exceptions: the status and the library's message.
using System;
using System.Runtime.InteropServices;
using System.Threading;
using Seat.Interop;

namespace Seat {

  /// <summary>A call the library refused: Status is the SEAT_ERR_* code,
  /// StatusName its name, LibraryMessage the library's message, which names the
  /// field and index ("positions[5] is not finite ..."). Message holds
  /// both.</summary>
  public class SeatException : Exception {
    public SeatException(int status, string libraryMessage)
        : base(Describe(status, libraryMessage)) {
      Status = status;
      LibraryMessage = libraryMessage ?? "";
    }

    public int Status { get; private set; }
    public string StatusName {
      get { return Statuses.Name(Status); }
    }
    public string LibraryMessage { get; private set; }

    internal static string Describe(int status, string message) {
      var name = Statuses.Name(status);
      return string.IsNullOrEmpty(message) ? name : name + ": " + message;
    }
  }

  /// <summary>SEAT_ERR_CANCELLED: the CancellationToken, another thread's
  /// request or a Progress handler cancelled the call. An
  /// OperationCanceledException, as a task-capable component expects.</summary>
  public class SeatCancelledException : OperationCanceledException {
    public SeatCancelledException(string libraryMessage, CancellationToken token)
        : base(SeatException.Describe(Abi.SEAT_ERR_CANCELLED, libraryMessage), token) {
      LibraryMessage = libraryMessage ?? "";
    }

    public int Status {
      get { return Abi.SEAT_ERR_CANCELLED; }
    }
    public string StatusName {
      get { return Statuses.Name(Status); }
    }
    public string LibraryMessage { get; private set; }
  }

  /// <summary>Status names and the checks that turn statuses into
  /// exceptions.</summary>
  public static class Statuses {
    /// <summary>"SEAT_ERR_NOT_FINITE"; "SEAT_ERR_UNKNOWN" for a code the
    /// library does not know.</summary>
    public static string Name(int status) {
      return Marshal.PtrToStringAnsi(Native.seat_status_string(status));
    }

    /// <summary>Throws for a status other than SEAT_OK, with the context's
    /// message when there is one (copy-outs take no context).</summary>
    internal static void Check(int status, seat_context_t ctx = null,
                               CancellationToken token = default(CancellationToken)) {
      if (status == Abi.SEAT_OK)
        return;
      var message = ctx == null ? "" : Marshal.PtrToStringAnsi(Native.seat_context_last_error(ctx));
      if (status == Abi.SEAT_ERR_CANCELLED)
        throw new SeatCancelledException(message, token);
      throw new SeatException(status, message);
    }
  }

}  // namespace Seat
