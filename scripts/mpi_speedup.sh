#!/usr/bin/env bash
# Speed-up of `btfx compress` across MPI ranks on one machine: 1 process, then 2 ranks of 1 thread each
# against 1 process of 2 threads, interleaved, medians of wall time over repeats; checks every model's
# bytes against the first.
#   scripts/mpi_speedup.sh DB [REPEATS] [BTFX] [-- extra compress options]
set -euo pipefail
if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ] || [ $# -eq 0 ]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
db=${1:?usage: scripts/mpi_speedup.sh DB [REPEATS] [BTFX] [-- compress options]}
repeats=${2:-3}
btfx=${3:-./build/btfx}
shift $(( $# < 3 ? $# : 3 ))
[ "${1:-}" = "--" ] && shift
extra=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)

wall() { # prints the command's wall seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  awk -v a="$end" -v b="$start" 'BEGIN { printf "%.3f", a - b }'
}
median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

declare -A times
runs=("1 rank, 1 thread" "1 rank, 2 threads" "2 ranks, 1 thread each")
for ((r = 0; r < repeats; ++r)); do
  times[0]+="$(wall "$btfx" compress "$db" -o "$out/a.btfm" --threads 1 "${extra[@]}") "
  times[1]+="$(wall "$btfx" compress "$db" -o "$out/b.btfm" --threads 2 "${extra[@]}") "
  times[2]+="$(wall "${mpi[@]}" -np 2 "$btfx" compress "$db" -o "$out/c.btfm" --threads 1 "${extra[@]}") "
  cmp "$out/a.btfm" "$out/b.btfm" && cmp "$out/a.btfm" "$out/c.btfm" || { echo "models differ" >&2; exit 1; }
done
base=$(echo "${times[0]}" | tr ' ' '\n' | grep . | median)
printf '%-26s %10s %10s   (%d repeats, interleaved; every model byte-identical)\n' run "median s" speed-up "$repeats"
for i in 0 1 2; do
  m=$(echo "${times[$i]}" | tr ' ' '\n' | grep . | median)
  printf '%-26s %10.2f %9.2fx   [%s]\n' "${runs[$i]}" "$m" "$(awk -v a="$base" -v b="$m" 'BEGIN { print a / b }')" "${times[$i]% }"
done
