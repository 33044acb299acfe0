#!/bin/sh
# The shared library links no logging or flags library (docs/dependencies.md):
# neither glog nor gflags among its dynamic dependencies (readelf -d), and no
# symbol of theirs left for the dynamic linker to find in a host's copy.
# Usage: check_dependencies.sh LIBRARY
set -eu
lib=$1
needed=$(readelf -d "$lib" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
if [ -z "$needed" ]; then
  echo "readelf -d $lib lists no dependencies: is it a shared library?" >&2
  exit 1
fi
status=0
for dep in $needed; do
  case "$dep" in
    *glog* | *gflags*) echo "$lib depends on $dep" >&2; status=1 ;;
  esac
done
undefined=$(nm -D --undefined-only "$lib" | grep -E 'google|gflags|fLI|fLS|fLB' || true)
if [ -n "$undefined" ]; then
  echo "$lib leaves glog or gflags symbols to the host:" >&2
  printf '%s\n' "$undefined" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "dependencies: $(printf '%s\n' "$needed" | wc -l) libraries, no glog or gflags"
exit "$status"
