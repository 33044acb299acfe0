// One source of truth: the raw layer (Seat.Interop), read back by reflection,
// must be exactly the ABI of seat.h as bindings/abi_manifest.py reads it
// (names from the header; sizes, offsets and values from the C compiler;
// functions checked against docs/symbols.txt). A function, struct field or
// constant the wrapper does not know, or knows differently, fails.
// $SEAT_ABI_HEADER and $SEAT_ABI_SYMBOLS point it at other copies.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Seat.Interop;

namespace Seat.Tests {

  [TestFixture]
  public class AbiManifestTests {
    static readonly Dictionary<Type, string> Scalars = new Dictionary<Type, string> {
      { typeof(int), "int32_t" },  { typeof(uint), "uint32_t" }, { typeof(ulong), "uint64_t" },
      { typeof(byte), "uint8_t" }, { typeof(float), "float" },   { typeof(double), "double" },
      { typeof(IntPtr), "void*" }, { typeof(void), "void" },
    };

    static readonly Type[] Declared =
        typeof(Native)
            .Assembly.GetTypes()
            .Where(t => t.Namespace == "Seat.Interop" && t.Name.StartsWith("seat_"))
            .ToArray();

    /// <summary>A parameter's, return value's or field's C type in the
    /// manifest's spelling.</summary>
  static string CType(Type t, ICustomAttributeProvider where) {
    var given =
        where == null ? null :
                        where.GetCustomAttributes(typeof(CTypeAttribute),
                               false).Cast<CTypeAttribute>().FirstOrDefault();
    if (given != null)
      return given.Type;
    if (t.IsByRef || t.IsArray)
      return CType(t.GetElementType(), null) + "*";
    if (Scalars.ContainsKey(t))
      return Scalars[t];
    if (typeof(SafeHandle).IsAssignableFrom(t))
      return t.Name + "*";  // a handle is a pointer
    return t.Name;          // a struct by value, the progress delegate
  }

  static string Signature(MethodInfo m) {
    var args = m.GetParameters().Select(p => CType(p.ParameterType, p));
    return CType(m.ReturnType, m.ReturnParameter) + " (" + string.Join(", ", args) + ")";
  }

  static IEnumerable<string> Fields(Type s) {
    yield return "struct " + s.Name + ": size " + Marshal.SizeOf(s);
    foreach (var f in s.GetFields(BindingFlags.Public | BindingFlags.Instance)) {
      var type = CType(f.FieldType, null);
      var byValue = f.GetCustomAttributes(typeof(MarshalAsAttribute), false)
                        .Cast<MarshalAsAttribute>()
                        .FirstOrDefault();
      if (f.FieldType.IsArray)
        type = CType(f.FieldType.GetElementType(), null) + "[" + byValue.SizeConst + "]";
      yield return "field " + s.Name + "." + f.Name + " @" + Marshal.OffsetOf(s, f.Name) + ": " +
          type;
    }
  }

  /// <summary>A constant as the manifest writes it: a double by its bits.</summary>
  static string Value(object v) {
    if (!(v is double || v is float))
      return Convert.ToInt64(v).ToString();
    return "double:" + BitConverter.DoubleToInt64Bits(Convert.ToDouble(v)).ToString("x16");
  }

  public static List<string> WrapperManifest() {
    var lines = new List<string>();
    foreach (var f in typeof(Abi).GetFields().Where(f => f.IsLiteral))
      lines.Add("const " + f.Name + " = " + Value(f.GetRawConstantValue()));
    foreach (var m in typeof(Abi).GetMethods(BindingFlags.Public | BindingFlags.Static))
      lines.Add("macro " + m.Name + "(" + m.GetParameters().Length + ")");
    foreach (var t in Declared) {
      if (typeof(SafeHandle).IsAssignableFrom(t))
        lines.Add("opaque " + t.Name);
      else if (typeof(Delegate).IsAssignableFrom(t))
        lines.Add("callback " + t.Name + ": " + Signature(t.GetMethod("Invoke")));
      else if (t.IsValueType)
        lines.AddRange(Fields(t));
      else
        Assert.Fail("Seat.Interop." + t.Name + " is not a struct, handle or delegate");
    }
    foreach (var m in typeof(Native).GetMethods(BindingFlags.Public | BindingFlags.Static))
      if ((m.Attributes & MethodAttributes.PinvokeImpl) != 0)
        lines.Add("function " + m.Name + ": " + Signature(m));
    lines.Sort(string.CompareOrdinal);
    return lines;
  }

  [Test]
  public void InteropMatchesSeatH() {
    var ours = Path.GetTempFileName();
    File.WriteAllLines(ours, WrapperManifest());
    var args =
        string.Format("\"{0}\" --compare \"{1}\" --wrapper \"bindings/csharp (Seat.Interop)\"",
                      Path.Combine(Support.Repo, "bindings", "abi_manifest.py"), ours);
    var info = new System.Diagnostics.ProcessStartInfo("python3", args) {
      UseShellExecute = false, RedirectStandardOutput = true, RedirectStandardError = true
    };
    using (var p = System.Diagnostics.Process.Start(info)) {
      var report = p.StandardOutput.ReadToEnd() + p.StandardError.ReadToEnd();
      p.WaitForExit();
      File.Delete(ours);
      Console.WriteLine(report);
      Assert.AreEqual(0, p.ExitCode, "\n" + report);
    }
  }

  [Test]
  public void TheLibraryIsTheVersionDeclaredOrNewer() {
    Library.CheckVersion();
    Assert.That(Native.seat_version_number() >= Abi.SEAT_VERSION_NUMBER);
  }
  }

}  // namespace Seat.Tests
