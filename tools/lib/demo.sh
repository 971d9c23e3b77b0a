# `pecman demo`: the main job. Writes everything to out/demo/.

pecman_demo() {
  pecman_setup
  pecman_build host
  local out="$ROOT/out/demo"
  mkdir -p "$out"
  local sim="$ROOT/build/host/bin/pecman-sim"
  log "planning across the Building test map (tests/data/building41.walls)"
  "$sim" plan --walls "$ROOT/tests/data/building41.walls" --start 2,2 --goal 30,30 \
    --nodes 15000 --seed 1 --json > "$out/plan.json"
  log "running the single-robot SMART benchmark (15 moving discs)"
  "$sim" smart-bench --obstacle-speed 2 --trials 20 --seed 1 --json > "$out/smart-bench.json"
  log "done: outputs in $out/"
  ls -1 "$out"
}
