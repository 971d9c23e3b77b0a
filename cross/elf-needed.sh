#!/usr/bin/env bash
# elf-needed.sh: the shared-library closure of ELF files, without running them
# (there is no cross `ldd`). For every file, the NEEDED entries of its dynamic
# section are resolved in the library directories, recursively.
#
# usage: elf-needed.sh [-L DIR]... [--direct] FILE...
# Output: one line per library, "NAME<TAB>PATH" (PATH is "not-found" when no
#         directory has it), each name once, in discovery order.
# Exit:   0 = all found, 1 = some library not found, 2 = usage / unreadable file.
#
# Directories: every -L DIR first, then the multiarch and cross-toolchain
# directories of the target triple (PECMAN_CROSS_TRIPLE, default
# aarch64-linux-gnu), under PECMAN_SYSROOT if that is set. readelf:
# $READELF, else <triple>-readelf, else readelf (all read any ELF).
# --direct: only the files' own NEEDED entries, unresolved (PATH "-").
set -euo pipefail

triple=${PECMAN_CROSS_TRIPLE:-aarch64-linux-gnu}
sysroot=${PECMAN_SYSROOT:-}
dirs=()
direct=0
while [ $# -gt 0 ]; do
  case "$1" in
    -L) [ $# -ge 2 ] || { echo "elf-needed: -L needs a directory" >&2; exit 2; }
        dirs+=("$2"); shift 2 ;;
    --direct) direct=1; shift ;;
    --) shift; break ;;
    -*) echo "elf-needed: unknown option '$1'" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "usage: elf-needed.sh [-L DIR]... [--direct] FILE..." >&2; exit 2; }
dirs+=("$sysroot/lib/$triple" "$sysroot/usr/lib/$triple" "$sysroot/usr/$triple/lib"
       "$sysroot/lib" "$sysroot/usr/lib")

readelf=${READELF:-}
if [ -z "$readelf" ]; then
  if command -v "$triple-readelf" >/dev/null; then readelf=$triple-readelf; else readelf=readelf; fi
fi

# needed FILE: the NEEDED names of one ELF file, one per line.
needed() {
  local out
  if ! out=$(LC_ALL=C "$readelf" -d -- "$1" 2>&1); then
    echo "elf-needed: cannot read '$1': $out" >&2
    return 2
  fi
  printf '%s\n' "$out" | sed -n 's/.*(NEEDED).*Shared library: \[\(.*\)\]$/\1/p'
}

resolve() {
  local d
  for d in "${dirs[@]}"; do
    if [ -e "$d/$1" ]; then printf '%s\n' "$d/$1"; return 0; fi
  done
  return 1
}

declare -A seen=()
queue=()
for f in "$@"; do
  [ -r "$f" ] || { echo "elf-needed: cannot read '$f'" >&2; exit 2; }
  names=$(needed "$f") || exit 2
  for n in $names; do queue+=("$n"); done
done

rc=0
i=0
while [ $i -lt ${#queue[@]} ]; do
  n=${queue[$i]}; i=$((i + 1))
  [ -n "${seen[$n]:-}" ] && continue
  seen[$n]=1
  if [ $direct -eq 1 ]; then printf '%s\t-\n' "$n"; continue; fi
  if p=$(resolve "$n"); then
    printf '%s\t%s\n' "$n" "$p"
    sub=$(needed "$p") || exit 2
    for s in $sub; do queue+=("$s"); done
  else
    printf '%s\tnot-found\n' "$n"
    rc=1
  fi
done
exit $rc
