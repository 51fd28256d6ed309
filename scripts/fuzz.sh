#!/usr/bin/env bash
# Fuzzes the readers (fuzz/): runs each libFuzzer target for N executions from a copy of its seed corpus
# (and its regression inputs) in a scratch folder, and appends a row per target to fuzz/RESULTS.md
# (date, commit, target, executions, executions/s, crashes, seconds). Run by hand, never from CI (CI only
# replays the corpora: ctest -R fuzz.replay).
#
#   scripts/fuzz.sh [TARGET...] [--runs N]     (default: every target, N = 1000000)
#
# Builds build-fuzz (clang-14, -DBTFX_FUZZ=ON: libFuzzer, ASan, UBSan) when it is missing; BTFX_FUZZ_BUILD
# names another build folder. Each input runs under a 10 s timeout and a 2 GiB RSS limit. A crash stops
# that target's run; its reproducer is kept in the scratch folder (printed) and belongs, minimised
# (-minimize_crash=1), in fuzz/regressions/TARGET/. Exit 1 if any target crashed, 2 on bad usage.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
all=(model database rig_json capture_set scene mesh image spirv)
runs=1000000
targets=()
while [ $# -gt 0 ]; do
  case $1 in
  --runs) runs=${2:?--runs needs a number}; shift 2 ;;
  --runs=*) runs=${1#--runs=}; shift ;;
  -h | --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
  *)
    if [[ ! " ${all[*]} " == *" $1 "* ]]; then echo "fuzz.sh: unknown target $1 (targets: ${all[*]})" >&2; exit 2; fi
    targets+=("$1"); shift ;;
  esac
done
[[ $runs =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --runs needs a number" >&2; exit 2; }
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

build=${BTFX_FUZZ_BUILD:-$root/build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 nice -n 19 cmake -S "$root" -B "$build" -DBTFX_FUZZ=ON -DBTFX_TESTS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
nice -n 19 cmake --build "$build" -j2 --target "${targets[@]/#/btfx_fuzz_}"

results=$root/fuzz/RESULTS.md
if [ ! -f "$results" ]; then
  {
    echo "# Fuzzing results"
    echo
    echo "Rows appended by scripts/fuzz.sh, one per target and run (target: 0 crashes)."
    echo
    echo "| date | commit | target | executions | executions/s | crashes | seconds |"
    echo "|---|---|---|---|---|---|---|"
  } >"$results"
fi
commit=$(git -C "$root" rev-parse --short HEAD)
git -C "$root" diff --quiet HEAD -- . ':!fuzz/RESULTS.md' || commit="$commit+dirty"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/btfx-fuzz-run.XXXXXX")
echo "fuzz.sh: scratch folder $scratch"
failed=0
for t in "${targets[@]}"; do
  work=$scratch/$t
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -r "$root/fuzz/corpus/$t/." "$work/corpus/"
  if [ -d "$root/fuzz/regressions/$t" ]; then cp -r "$root/fuzz/regressions/$t/." "$work/corpus/"; fi
  rm -f "$work/corpus/README.md"
  start=$(date +%s.%N)
  set +e
  # -close_fd_mask=3: the codecs' own warnings (libpng, OpenEXR) stay out of the log; libFuzzer and the
  # sanitizers still report there.
  (cd "$work" && TMPDIR=$work nice -n 19 "$build/fuzz/btfx_fuzz_$t" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -close_fd_mask=3 -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" >"$work/log" 2>&1)
  rc=$?
  set -e
  end=$(date +%s.%N)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' | tail -1)
  execs=${execs:-0}
  crashes=$(find "$work/artifacts" -type f | wc -l)
  if [ "$rc" -ne 0 ] && [ "$crashes" -eq 0 ]; then crashes=1; fi # died without an artifact
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }')
  rate=$(awk -v n="$execs" -v s="$seconds" 'BEGIN { printf "%.0f", (s > 0 ? n / s : n) }')
  echo "| $(date +%Y-%m-%d) | $commit | $t | $execs | $rate | $crashes | $seconds |" >>"$results"
  echo "fuzz.sh: $t: $execs executions, $rate/s, $crashes crashes, $seconds s (log: $work/log)"
  if [ "$crashes" -gt 0 ]; then
    failed=1
    find "$work/artifacts" -type f -printf 'fuzz.sh:   reproducer %p\n'
  fi
done
exit $failed
