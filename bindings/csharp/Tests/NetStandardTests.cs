// Seat.dll uses only types .NET Standard 2.0 has, so the same code builds as
// a netstandard2.0 assembly that Rhino 8 loads on .NET 7/8 and on .NET
// Framework 4.8 (docs/bindings.md). Checked against the netstandard 2.0
// reference facade of Debian's Mono with Mono.Cecil: every type Seat.dll
// refers to must be one netstandard.dll exports.
using System.Collections.Generic;
using System.Linq;
using Mono.Cecil;
using NUnit.Framework;

namespace Seat.Tests {

  [TestFixture]
  public class NetStandardTests {
    const string NetStandard20 = "/usr/lib/mono/4.7.2-api/Facades/netstandard.dll";

    [Test]
    public void SeatDllUsesOnlyNetStandard20Types() {
      var facade = AssemblyDefinition.ReadAssembly(NetStandard20);
      Assert.AreEqual("2.0.0.0", facade.Name.Version.ToString());
      var exported = new HashSet<string>(facade.MainModule.ExportedTypes.Select(t => t.FullName));
      var seat = AssemblyDefinition.ReadAssembly(typeof(SeatContext).Assembly.Location);
      var used = seat.MainModule.GetTypeReferences().Select(t => t.FullName).Distinct().ToList();
      var missing = used.Where(t => !exported.Contains(t)).ToList();
      CollectionAssert.IsEmpty(missing,
                               "types outside .NET Standard 2.0: " + string.Join(", ", missing));
      Assert.That(used.Count > 20, "the check saw the references (" + used.Count + ")");
      Assert.That(seat.MainModule.AssemblyReferences.All(
                      r => r.Name == "mscorlib" || r.Name == "System" || r.Name == "System.Core"),
                  string.Join(", ", seat.MainModule.AssemblyReferences.Select(r => r.Name)));
    }
  }

}  // namespace Seat.Tests
