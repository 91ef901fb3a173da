#!/usr/bin/env bash
# tools/lgc-mc on a Dask LocalCluster of two workers gives the local pool's montecarlo.json byte
# for byte, and the same run directories (summary.json, run.lcmlog, scenario.resolved.yaml):
#  1. gathered to the client (the default);
#  2. written by the workers into a shared directory (--shared-dir), with run 1's first attempt
#     failing (a wrapper in front of lgc-bench): it is retried, and the result is still identical;
#  3. run 2 failing on every attempt: retried once, then reported (exit 1, montecarlo.json
#     `failed` 1, run_list[2].ok false, lgc-mc-error.txt with both attempts), never dropped.
# The campaign: six runs of Fig. 7.22's P20 midcourse scenario cut to 600 s (one correction each,
# so montecarlo.json's lem_rendezvous_midcourse is compared too). Exit 77 (skipped): no Dask in
# the venv (tools/setup.sh installs it). Case 2 runs on a `dask scheduler` and `dask worker`
# processes started here (the real-cluster path, --scheduler tcp://...); 1 and 3 on LocalClusters.
# Usage: mc_dask_check.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"; src="$2"
"$src/.venv/bin/python" -c 'import distributed' 2>/dev/null || { echo "SKIP: no dask.distributed in $src/.venv"; exit 77; }
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
bench="$build/bin/lgc-bench"
scen="$src/scenarios/r446/p20_fig7_22.yaml"
runs=6
sets=(--set duration_s=600 --set log.periodic_every_n_frames=500)
# Every campaign is given the same --out (relative, from a directory of its own): run_list's
# `dir` is written as given.
mkdir -p "$work/local" "$work/gather" "$work/shared" "$work/failing"

t0=$(date +%s.%N)
(cd "$work/local" && nice -n 10 "$bench" montecarlo "$scen" --runs $runs --jobs 2 --out mc "${sets[@]}")
t1=$(date +%s.%N)
(cd "$work/gather" && nice -n 10 "$src/tools/lgc-mc" "$scen" --runs $runs --workers 2 --out mc --lgc-bench "$bench" "${sets[@]}")
t2=$(date +%s.%N)
echo "wall: local pool $(echo "$t1 - $t0" | bc) s, Dask LocalCluster (2 workers) $(echo "$t2 - $t1" | bc) s"

same() {  # same DIR_A DIR_B: montecarlo.json and every run's files identical
  cmp "$1/montecarlo.json" "$2/montecarlo.json" || { echo "FAIL: $1/montecarlo.json differs from $2's"; diff "$1/montecarlo.json" "$2/montecarlo.json" | head -20; exit 1; }
  for k in $(seq 0 $((runs - 1))); do
    d=$(printf run_%04d "$k")
    for f in summary.json run.lcmlog scenario.resolved.yaml; do
      cmp "$1/$d/$f" "$2/$d/$f" || { echo "FAIL: $d/$f differs"; exit 1; }
    done
  done
}
same "$work/local/mc" "$work/gather/mc"
grep -q '"lem_rendezvous_midcourse"' "$work/local/mc/montecarlo.json" || { echo "FAIL: no midcourse statistics"; exit 1; }
echo "gathered to the client: identical"

# A wrapper in front of lgc-bench on the workers: fails the first attempt of the run whose seed
# is FAIL_ONCE, and every attempt of the run whose seed is FAIL_ALWAYS.
seed_of() { "$bench" montecarlo "$scen" --runs $runs --seeds "${sets[@]}" | "$src/.venv/bin/python" -c "import json,sys; print(json.load(sys.stdin)['seeds'][$1])"; }
cat > "$work/flaky-bench" <<SH
#!/usr/bin/env bash
args=" \$* "
if [ -n "\${FAIL_ONCE:-}" ] && [[ "\$args" == *" --seed \$FAIL_ONCE "* ]] && mkdir "$work/failed-once.lock" 2>/dev/null; then
  echo "flaky-bench: failing this attempt on purpose" >&2; exit 3
fi
if [ -n "\${FAIL_ALWAYS:-}" ] && [[ "\$args" == *" --seed \$FAIL_ALWAYS "* ]]; then
  echo "flaky-bench: failing every attempt on purpose" >&2; exit 4
fi
exec "$bench" "\$@"
SH
chmod +x "$work/flaky-bench"

# A cluster as on real machines: a `dask scheduler` and two `dask worker` processes (on a port
# the scheduler picks), reached by --scheduler tcp://...
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$work"' EXIT
"$src/.venv/bin/dask" scheduler --host 127.0.0.1 --port 0 --no-dashboard --scheduler-file "$work/scheduler.json" \
  > "$work/scheduler.log" 2>&1 &
pids+=($!)
for i in $(seq 100); do [ -s "$work/scheduler.json" ] && break; sleep 0.1; done
address=$("$src/.venv/bin/python" -c "import json,sys; print(json.load(open(sys.argv[1]))['address'])" "$work/scheduler.json")
(cd "$work" && exec nice -n 10 env FAIL_ONCE="$(seed_of 1)" "$src/.venv/bin/dask" worker "$address" --nworkers 2 --nthreads 1 \
   --no-dashboard --local-directory "$work/dask-worker" > "$work/workers.log" 2>&1) &
pids+=($!)
(cd "$work/shared" && nice -n 10 "$src/tools/lgc-mc" "$scen" --runs $runs --scheduler "$address" --out mc --shared-dir \
   --lgc-bench "$bench" --worker-lgc-bench "$work/flaky-bench" "${sets[@]}") 2> "$work/shared.err" || { cat "$work/shared.err"; echo "FAIL: shared-dir campaign"; exit 1; }
grep -q "run 1 .* retrying" "$work/shared.err" || { cat "$work/shared.err"; echo "FAIL: run 1 was not retried"; exit 1; }
same "$work/local/mc" "$work/shared/mc"
echo "dask scheduler + 2 workers, shared directory, run 1 retried: identical"

set +e
(cd "$work/failing" && FAIL_ALWAYS=$(seed_of 2) nice -n 10 "$src/tools/lgc-mc" "$scen" --runs $runs --workers 2 --out mc \
   --lgc-bench "$bench" --worker-lgc-bench "$work/flaky-bench" "${sets[@]}") 2> "$work/failing.err"
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat "$work/failing.err"; echo "FAIL: a failed run gave exit $rc, not 1"; exit 1; }
grep -q "run 2 .* failed twice" "$work/failing.err" || { cat "$work/failing.err"; echo "FAIL: run 2's failure not reported"; exit 1; }
[ "$(grep -c 'attempt [12] on' "$work/failing/mc/run_0002/lgc-mc-error.txt")" -eq 2 ] || { echo "FAIL: lgc-mc-error.txt lacks an attempt"; exit 1; }
[ ! -e "$work/failing/mc/run_0002/summary.json" ] || { echo "FAIL: a failed run left a summary.json"; exit 1; }
"$src/.venv/bin/python" - "$work/failing/mc/montecarlo.json" "$runs" <<'PY'
import json, sys
mc = json.load(open(sys.argv[1]))
runs = int(sys.argv[2])
assert mc["runs"] == runs and mc["failed"] == 1, (mc["runs"], mc["failed"])
assert [r["ok"] for r in mc["run_list"]] == [k != 2 for k in range(runs)], mc["run_list"]
n = mc["statistics"]["duration_s"]["n"]
assert n == runs - 1, n
PY
echo "run 2 failing: retried once, reported, counted failed"
echo "lgc-mc: ok"
