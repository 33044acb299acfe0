#!/bin/sh
# Builds the C# wrapper with Debian's Mono (mcs) into OUT and runs its NUnit
# tests against the library in LIBDIR: bindings/csharp/build_and_test.sh
# [OUT [LIBDIR]] (defaults: build/csharp and build). The assembly uses only
# the API .NET Standard 2.0 has (docs/bindings.md).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
out=${1:-$repo/build/csharp}
lib=$(cd "${2:-$repo/build}" && pwd)
nunit=/usr/lib/cli/nunit.framework-2.6.3/nunit.framework.dll
cecil=/usr/lib/mono/gac/Mono.Cecil/0.11.0.0__0738eb9f132ed756/Mono.Cecil.dll
mkdir -p "$out"
mcs="mcs -langversion:7.2 -warnaserror+ -debug"
# the raw fields are documented in seat.h, not repeated here (CS1591)
$mcs -target:library -out:"$out/Seat.dll" -doc:"$out/Seat.xml" -nowarn:1591 "$here"/Seat/*.cs "$here"/Seat/Interop/*.cs
$mcs -target:exe -out:"$out/Readme.exe" -r:"$out/Seat.dll" "$here/Example/Readme.cs"
$mcs -target:exe -out:"$out/SeatComponent.exe" -r:"$out/Seat.dll" "$here/Example/SeatComponent.cs"
$mcs -target:library -out:"$out/Seat.Tests.dll" -r:"$out/Seat.dll" -r:"$nunit" -r:System.Json.dll \
  -r:System.Core.dll -r:"$cecil" "$here"/Tests/*.cs
cp "$nunit" "$cecil" "$out/"
cd "$out"
LD_LIBRARY_PATH="$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" SEAT_REPO="$repo" \
  nunit-console -nologo -labels -result="$out/TestResult.xml" Seat.Tests.dll
