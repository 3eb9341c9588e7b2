#!/usr/bin/env bash
# libheliograph.so exports only heliograph's API: the helio_* C functions and helio:: C++
# symbols (with their vtables, typeinfo and thunks); toml11 and everything else it is built
# from stay inside. Then a host defining toml11's own symbols links against it safely, while
# the same host linked statically is broken by them (which shows the check can fail).
# Usage: symbols_test.sh LIBRARY HOST_SHARED HOST_STATIC
set -euo pipefail
lib="$1" shared="$2" static="$3"

exported="$(nm -D --defined-only "$lib" | awk '{print $3}')"
demangled="$(c++filt <<< "$exported")"
count=$(wc -l <<< "$exported")
# (here-strings, not pipes into grep -q: under pipefail an early-exiting grep fails the pipe)
strays="$(grep -vE '^(helio::|helio_|typeinfo for helio::|typeinfo name for helio::|vtable for helio::|VTT for helio::|(non-)?virtual thunk to helio::|guard variable for helio::)' <<< "$demangled" || true)"
if [ -n "$strays" ]; then
  echo "libheliograph.so exports symbols outside heliograph's API:"
  echo "$strays" | head -20
  exit 1
fi
for s in helio_config_load_file helio_renderer_create helio_render helio_source_add_array; do
  grep -qx "$s" <<< "$exported" || { echo "the C API's $s is not exported"; exit 1; }
done
grep -q '^helio::Renderer::render(' <<< "$demangled" || { echo "helio::Renderer::render is not exported"; exit 1; }
grep -q '^helio::load_config_string(' <<< "$demangled" || { echo "helio::load_config_string is not exported"; exit 1; }
echo "exports: $count symbols, all helio_* or helio::"

all="$(nm "$lib")"
# The host redefines these; they must be in the library, hidden (lower-case t: local).
for s in _ZN4toml6detail13parse_integerB5cxx11ERNS0_8locationE _ZN4toml6detail13parse_booleanB5cxx11ERNS0_8locationE \
         _ZN4toml6detail12parse_stringB5cxx11ERNS0_8locationE; do
  grep -q " t $s\$" <<< "$all" ||
    { echo "libheliograph.so holds no local $s: toml11 changed, pick other symbols in tests/api/host_conflict.cpp"; exit 1; }
done

"$shared" || { echo "the host linked against libheliograph.so did not load its configuration (exit $?)"; exit 1; }
set +e
"$static" > /dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 3 ] || { echo "the statically linked host was expected to run its own toml11 (exit 3), got exit $rc"; exit 1; }
echo "host_conflict linked statically: its toml11 symbols replaced heliograph's (exit 3), as expected"
