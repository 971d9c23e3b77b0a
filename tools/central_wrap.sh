#!/usr/bin/env bash
# tools/central_wrap.sh DIR heaptrack|tunables=VALUE [BIN_DIR]
#
# Makes DIR a pecman-* bin folder for `pecman-demo --bin-dir DIR` (or
# `tools/soak.sh ... -- --bin-dir DIR`): every executable of BIN_DIR
# (default build/host/bin) linked, except pecman-central, which becomes a
# wrapper that execs the real one (same pid, so the demo's SIGTERM reaches
# it) either
#   heaptrack        under heaptrack's preload library; DIR/central.PID.gz
#                    (heaptrack_print -f it; -M massif.out for the heap over time)
#   tunables=VALUE   with GLIBC_TUNABLES=VALUE (e.g. glibc.malloc.arena_max=1)
# Used for docs/RELIABILITY.md "What grew in pecman-central" (8 robots).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ $# -ge 2 ] || { sed -n 2,13p "$0"; exit 2; }
dir=$(mkdir -p "$1" && cd "$1" && pwd) mode=$2 bin=$(cd "${3:-$ROOT/build/host/bin}" && pwd)
[ -x "$bin/pecman-central" ] || { echo "central_wrap.sh: $bin/pecman-central not found" >&2; exit 2; }
for f in "$bin"/pecman-*; do ln -sf "$f" "$dir/"; done
rm -f "$dir/pecman-central"
case "$mode" in
  heaptrack)
    lib=/usr/lib/heaptrack/libheaptrack_preload.so interp=/usr/lib/heaptrack/libexec/heaptrack_interpret
    [ -f "$lib" ] && [ -x "$interp" ] || { echo "central_wrap.sh: heaptrack is not installed (apt install heaptrack)" >&2; exit 2; }
    cat > "$dir/pecman-central" <<WRAP
#!/usr/bin/env bash
pipe=$dir/pipe.\$\$
mkfifo "\$pipe"
$interp < "\$pipe" | gzip -1 > "$dir/central.\$\$.gz" &
export LD_PRELOAD=$lib DUMP_HEAPTRACK_OUTPUT="\$pipe"
exec "$bin/pecman-central" "\$@"
WRAP
    ;;
  tunables=*)
    cat > "$dir/pecman-central" <<WRAP
#!/usr/bin/env bash
export GLIBC_TUNABLES=${mode#tunables=}
exec "$bin/pecman-central" "\$@"
WRAP
    ;;
  *) echo "central_wrap.sh: mode heaptrack or tunables=VALUE, not '$mode'" >&2; exit 2 ;;
esac
chmod +x "$dir/pecman-central"
echo "$dir: pecman-demo --bin-dir $dir"
