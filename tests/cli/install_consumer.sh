#!/usr/bin/env bash
# The installed library is usable (issue 2: install rules, pkg-config file, CMake package):
# install into a temporary prefix, then build a small program against it with pkg-config and
# with find_package(spall), and run both: BPFO of the 6002 at 12000 rpm (717.606 Hz,
# Harris & Kotzalas 2006 ch. 8 with D = 4.7625 mm). Runs from the build folder.
set -u
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { if [ "$2" = "1" ]; then echo "PASS $1"; pass=$((pass+1)); else echo "FAIL $1 ${3:-}"; fail=$((fail+1)); fi; }
cmake --install . --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1
ok "cmake --install" $([ $? -eq 0 ] && echo 1 || echo 0) "$(tail -3 "$tmp/install.log")"
ok "headers installed" $([ -f "$tmp/prefix/include/spall/bearing.h" ] && [ -f "$tmp/prefix/include/spall/version.h" ] && echo 1 || echo 0)
ok "internal headers not installed" $([ -z "$(find "$tmp/prefix/include" -name '*_impl.h')" ] && echo 1 || echo 0)
cat > "$tmp/use.c" <<'C'
#include <stdio.h>
#include <spall/bearing.h>
#include <spall/kinematics.h>
int main(void)
{
    spall_bearing b;
    spall_freqs f;
    if (spall_catalogue_find("6002", &b) || spall_kinematics(&b, 200.0, 0.0, b.alpha, &f)) return 1;
    printf("%.3f\n", f.bpfo);
    return 0;
}
C
LIBDIR=$(ls -d "$tmp/prefix"/lib* | head -1)
export PKG_CONFIG_PATH="$LIBDIR/pkgconfig"
cc "$tmp/use.c" -o "$tmp/use_pc" $(pkg-config --cflags --libs spall) > "$tmp/pc.log" 2>&1
ok "build with pkg-config" $([ $? -eq 0 ] && echo 1 || echo 0) "$(cat "$tmp/pc.log")"
got=$(LD_LIBRARY_PATH="$LIBDIR" "$tmp/use_pc" 2>&1)
ok "pkg-config program: BPFO expected 717.606, got $got" $([ "$got" = "717.606" ] && echo 1 || echo 0)
mkdir -p "$tmp/cm"
cat > "$tmp/cm/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.18)
project(use_spall C)
find_package(spall REQUIRED)
add_executable(use_cm ../use.c)
target_link_libraries(use_cm PRIVATE spall::spall)
if(NOT TARGET spall::cli OR NOT TARGET spall::spall_static)
  message(FATAL_ERROR "the package lacks spall::cli or spall::spall_static")
endif()
get_target_property(kind spall::spall TYPE)
if(NOT kind STREQUAL "SHARED_LIBRARY")
  message(FATAL_ERROR "spall::spall is ${kind}, not the shared library")
endif()
CM
cmake -S "$tmp/cm" -B "$tmp/cm/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/cm.log" 2>&1 && cmake --build "$tmp/cm/build" >> "$tmp/cm.log" 2>&1
ok "build with find_package(spall), linking spall::spall (the library; the tool is spall::cli)" $([ $? -eq 0 ] && echo 1 || echo 0) "$(tail -5 "$tmp/cm.log")"
got=$(LD_LIBRARY_PATH="$LIBDIR" "$tmp/cm/build/use_cm" 2>&1)
ok "find_package program: BPFO expected 717.606, got $got" $([ "$got" = "717.606" ] && echo 1 || echo 0)
man=$(find "$tmp/prefix" -name spall.1 | head -1)
ok "man page installed (share/man/man1/spall.1, a section per command)" $([ -n "$man" ] && [ "$(grep -c '^\.SS ' "$man")" -ge 11 ] && echo 1 || echo 0) "$man"
comp="$tmp/prefix/share/bash-completion/completions/spall"
ok "bash completion installed and parses" $([ -f "$comp" ] && bash -n "$comp" && echo 1 || echo 0)
ok "LICENSE installed" $([ -n "$(find "$tmp/prefix" -name LICENSE)" ] && echo 1 || echo 0)
# the shared library exports only spall_ symbols (hidden visibility, SPALL_API)
bad=$(nm -D --defined-only "$LIBDIR"/libspall.so | awk '$2 ~ /[TDRB]/ {print $3}' | grep -v '^spall_' | grep -v '^_' | grep -v '^\.gomp_critical_user_spall' | head -5)
ok "libspall.so exports only spall_* symbols (and OpenMP named critical sections .gomp_critical_user_spall_*)" $([ -z "$bad" ] && echo 1 || echo 0) "$bad"
# no exit() or abort() inside the library (errors go through the status funnel)
calls=$(nm -u "$LIBDIR"/libspall.a 2>/dev/null | grep -wE 'exit|abort|_exit' | sort -u)
ok "libspall.a calls neither exit() nor abort()" $([ -z "$calls" ] && echo 1 || echo 0) "$calls"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
