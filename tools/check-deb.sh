#!/usr/bin/env bash
# Inspects the linsd and linsd-dbgsym packages that tools/build-deb.sh wrote to DIR, without
# installing anything (dpkg-deb only, into a scratch folder):
#   bash tools/check-deb.sh DIR amd64|arm64
# Checks: the Architecture and Package fields; linsd-dbgsym depends on this exact linsd; the
# programs, the systemd unit and the configuration (marked conffiles) are present; every ELF
# program is for the right machine and stripped (`file` says stripped, no .debug_info section);
# for each, linsd-dbgsym has /usr/lib/debug/.build-id/NN/REST.debug carrying the same build-id
# and the debug sections. Prints the sizes. Exit status 1 names the first check that failed.
set -euo pipefail
if [ $# -ne 2 ]; then echo "usage: $0 DIR amd64|arm64" >&2; exit 2; fi
dir=$1 arch=$2
case "$arch" in
  amd64) machine="Advanced Micro Devices X86-64" ;;
  arm64) machine="AArch64" ;;
  *) echo "check-deb: unknown architecture $arch" >&2; exit 2 ;;
esac
fail() { echo "check-deb: FAIL: $*" >&2; exit 1; }
one_file() {  # one_file GLOB: the single file matching it
  local matches
  mapfile -t matches < <(compgen -G "$dir/$1")
  [ ${#matches[@]} -eq 1 ] || fail "expected one $1 in $dir, found ${#matches[@]}"
  echo "${matches[0]}"
}
field() { dpkg-deb -f "$1" "$2"; }
build_id() { LC_ALL=C readelf -n "$1" 2>/dev/null | sed -n 's/^ *Build ID: *\([0-9a-f]*\)$/\1/p'; }
has_debug_info() { [[ $(LC_ALL=C readelf -S -W "$1" 2>/dev/null) == *" .debug_info "* ]]; }

main_deb=$(one_file "linsd_*_$arch.deb")
dbg_deb=$(one_file "linsd-dbgsym_*_$arch.deb")
version=$(field "$main_deb" Version)
[ "$(field "$main_deb" Package)" = linsd ] || fail "$main_deb: Package is not linsd"
[ "$(field "$dbg_deb" Package)" = linsd-dbgsym ] || fail "$dbg_deb: Package is not linsd-dbgsym"
for deb in "$main_deb" "$dbg_deb"; do
  [ "$(field "$deb" Architecture)" = "$arch" ] || fail "$deb: Architecture $(field "$deb" Architecture), expected $arch"
done
field "$dbg_deb" Depends | grep -qF "linsd (= $version)" || fail "$dbg_deb does not depend on linsd (= $version)"
field "$main_deb" Depends | grep -q 'libc6' || fail "$main_deb: Depends has no shared-library dependencies (dpkg-shlibdeps)"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$main_deb" "$scratch/main"
dpkg-deb -x "$dbg_deb" "$scratch/dbg"
dpkg-deb -e "$main_deb" "$scratch/control"
for f in usr/bin/linsd usr/bin/lins-listen usr/bin/lins-sim usr/bin/lins-eval usr/bin/lins-decode \
         usr/bin/lins-record usr/lib/systemd/system/linsd.service etc/linsd/vlp16_mti.yaml; do
  [ -f "$scratch/main/$f" ] || fail "$main_deb has no /$f"
done
for conf in "$scratch"/main/etc/linsd/*.yaml; do
  grep -qx "/etc/linsd/$(basename "$conf")" "$scratch/control/conffiles" || fail "/etc/linsd/$(basename "$conf") is not a conffile"
done
grep -q "ExecStart=/usr/bin/linsd" "$scratch/main/usr/lib/systemd/system/linsd.service" \
  || fail "linsd.service does not start /usr/bin/linsd"

programs=0
for exe in "$scratch"/main/usr/bin/*; do
  LC_ALL=C file -b "$exe" | grep -q '^ELF' || continue
  name=${exe#"$scratch/main"}
  programs=$((programs + 1))
  LC_ALL=C readelf -h "$exe" | grep -q "Machine: *$machine" || fail "$name is not a $machine program"
  LC_ALL=C file -b "$exe" | grep -q ', stripped' || fail "$name is not stripped ($(file -b "$exe"))"
  ! has_debug_info "$exe" || fail "$name still has a .debug_info section"
  id=$(build_id "$exe")
  [ -n "$id" ] || fail "$name has no GNU build-id"
  debug="$scratch/dbg/usr/lib/debug/.build-id/${id:0:2}/${id:2}.debug"
  [ -f "$debug" ] || fail "linsd-dbgsym has no /usr/lib/debug/.build-id/${id:0:2}/${id:2}.debug for $name"
  [ "$(build_id "$debug")" = "$id" ] || fail "the debug file of $name has another build-id"
  has_debug_info "$debug" || fail "the debug file of $name has no .debug_info"
  printf '  %-22s %9d bytes stripped, debug file %10d bytes\n' "$name" "$(stat -c %s "$exe")" "$(stat -c %s "$debug")"
done
[ "$programs" -ge 6 ] || fail "only $programs ELF programs in /usr/bin"
printf '  %-22s %9d bytes\n' "$(basename "$main_deb")" "$(stat -c %s "$main_deb")" \
  "$(basename "$dbg_deb")" "$(stat -c %s "$dbg_deb")"
echo "check-deb: $arch packages OK ($programs stripped programs, each with its debug file)"
