// A console program shaped like a Grasshopper component (no RhinoCommon):
// inputs are read through an IGH_DataAccess-like interface, SolveInstance
// seats the body and sets the outputs, and the solve runs as a task that a
// newer solve cancels, as GH_TaskCapableComponent does on every slider move.
// docs/bindings.md ("Wrapping it for Rhino") turns the outputs into a
// RhinoCommon Mesh and SubD.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Threading;
using System.Threading.Tasks;
using Seat;
using Seat.Interop;

/// <summary>The part of Grasshopper's IGH_DataAccess a component uses.</summary>
interface IDataAccess {
  T GetData<T>(string name);
  void SetData(string name, object value);
}

sealed class DataAccess : IDataAccess {
  public readonly Dictionary<string, object> Inputs = new Dictionary<string, object>();
  public readonly Dictionary<string, object> Outputs = new Dictionary<string, object>();
  public T GetData<T>(string name) {
    return (T)Inputs[name];
  }
  public void SetData(string name, object value) {
    Outputs[name] = value;
  }
}

/// <summary>What a solve hands to the outputs.</summary>
sealed class SolveResult {
  public double[] ControlVertices;  // the grid: (rows + 1) x (cols + 1) x 3, model units
  public int[] ControlQuads;        // 4 indices a face: the SubD's control mesh
  public double[] ExtraVertices;    // faces outside the grid (initial model's armrests)
  public int[] ExtraQuads;          // indices count on from the grid's vertices
  public seat_metrics_t Metrics;
}

sealed class SeatComponent {
  // One context per component instance, reused by every solve. Solves run
  // one at a time on it; a newer solve first cancels and waits for the older.
  readonly SeatContext context = new SeatContext();
  CancellationTokenSource running;
  Task<SolveResult> task;

  // RegisterInputParams: Stature (m), Mass (kg), Female (0..1), Pose (name), Initial (model).
  // RegisterOutputParams: Vertices, Quads, Extra vertices, Extra quads, Supported share,
  //                       Peak pressure (kPa), Message.
  public void SolveInstance(IDataAccess da) {
    var p = Defaults.Manikin();
    p.stature_m = da.GetData<double>("Stature");
    p.mass_kg = da.GetData<double>("Mass");
    p.female = da.GetData<double>("Female");
    p.pose = PoseNumber(da.GetData<string>("Pose"));
    var g = Defaults.Generate();
    g.model = da.GetData<bool>("Initial") ? Abi.SEAT_MODEL_INITIAL : Abi.SEAT_MODEL_ADVANCED;
    try {
      var result = Solve(p, g).Result;
      da.SetData("Vertices", result.ControlVertices);
      da.SetData("Quads", result.ControlQuads);
      da.SetData("Extra vertices", result.ExtraVertices);
      da.SetData("Extra quads", result.ExtraQuads);
      da.SetData("Supported share", result.Metrics.supported_weight_share);
      da.SetData("Peak pressure", result.Metrics.contact_peak_pressure_pa / 1000);
      da.SetData("Message", "ok");
    } catch (AggregateException e) {
      // SeatException: the status and the library's message ("stature_m 3 is
      // outside 1.4-2.1"), shown as the component's error balloon.
      da.SetData("Message", e.InnerException.Message);
    }
  }

  /// <summary>Starts a solve, cancelling the one still running.</summary>
  public Task<SolveResult> Solve(seat_manikin_params_t p, seat_generate_params_t g) {
    if (running != null)
      running.Cancel();
    var previous = task;
    var cts = new CancellationTokenSource();
    running = cts;
    task = Task.Run(() => {
      if (previous != null)
        ((IAsyncResult)previous).AsyncWaitHandle.WaitOne();
      using (var body = context.CreateManikin(p)) using (
          var seat = context.Generate(body, null, g, cts.Token)) return new SolveResult {
        ControlVertices = seat.Vertices(), ControlQuads = seat.Quads(),
        ExtraVertices = seat.ExtraVertices(), ExtraQuads = seat.ExtraQuads(),
        Metrics = seat.Metrics()
      };
    }, cts.Token);
    return task;
  }

  public SeatContext Context {
    get { return context; }
  }

  static int PoseNumber(string name) {
    for (int i = 0; i < Abi.SEAT_POSE_COUNT; i++)
      if (Library.PoseName(i) == name)
        return i;
    throw new ArgumentException("unknown pose " + name);
  }
}

static class Program {
  static string Show(object o) {
    var a = o as Array;
    if (a != null)
      return a.GetType().GetElementType().Name + "[" + a.Length + "]";
    return Convert.ToString(o, CultureInfo.InvariantCulture);
  }

  static void Print(string title, DataAccess da) {
    Console.WriteLine(title);
    foreach (var kv in da.Outputs) Console.WriteLine("  " + kv.Key + ": " + Show(kv.Value));
  }

  static int Main() {
    var component = new SeatComponent();
    var da = new DataAccess();
    da.Inputs["Stature"] = 1.75;
    da.Inputs["Mass"] = 75.0;
    da.Inputs["Female"] = 0.0;
    da.Inputs["Pose"] = "upright";
    da.Inputs["Initial"] = false;
    component.SolveInstance(da);
    Print("solve 1 (upright, advanced model):", da);

    // A slider moves while a solve runs: the newer solve cancels the older.
    var slow = Defaults.Manikin();
    var started = new ManualResetEventSlim();
    component.Context.Progress += (s, e) => started.Set();
    var first = component.Solve(slow, Defaults.Generate());
    started.Wait();
    da.Inputs["Pose"] = "forearms_on_armrests";
    da.Inputs["Initial"] = true;
    da.Outputs.Clear();
    component.SolveInstance(da);
    try {
      first.Wait();
      Console.WriteLine("solve 2: finished before the slider moved");
    } catch (AggregateException e) when (e.InnerException is OperationCanceledException) {
      Console.WriteLine("solve 2: cancelled while running (" + e.InnerException.GetType().Name +
                        ")");
    }
    Print("solve 3 (forearms_on_armrests, initial model):", da);

    da.Inputs["Stature"] = 3.0;
    da.Outputs.Clear();
    component.SolveInstance(da);
    Print("solve 4 (stature 3 m):", da);
    return 0;
  }
}
