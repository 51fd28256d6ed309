#!/usr/bin/env bash
# tests/cli/failing_allocations.sh OUT BTFX ARGS...: runs `btfx ARGS... -o OUT` with its N-th device
# allocation failing (BTFX_FAIL_ALLOCATION=N, engine/vk/vk_check.h), for N = 1, 2, ... until a run
# allocates fewer than N and succeeds. Each failing run must exit 1 with "out of device memory" and the
# size asked for, print no validation message (everything made so far is destroyed in order), and leave
# no OUT. At least 5 allocations must have been failed (a render makes about a dozen, several mid-frame).
set -uo pipefail
out=$1
shift
for ((n = 1; n <= 64; ++n)); do
  rm -f "$out"
  err=$(BTFX_FAIL_ALLOCATION=$n "$@" -o "$out" 2>&1 >/dev/null)
  rc=$?
  if [ $rc -eq 0 ]; then
    if [ $n -le 5 ]; then echo "only $((n - 1)) allocations failed"; exit 1; fi
    echo "failing_allocations.sh: allocations 1 to $((n - 1)) each failed cleanly"
    exit 0
  fi
  if [ $rc -ne 1 ] || ! grep -q "btfx: error: out of device memory: [0-9.]* \(bytes\|MiB\) asked for" <<<"$err" ||
    grep -qi "validation\|VUID" <<<"$err" || [ -e "$out" ]; then
    echo "allocation $n: exit $rc, output $( [ -e "$out" ] && echo left || echo absent ):"
    echo "$err" | tail -20
    exit 1
  fi
done
echo "still failing at allocation 64"
exit 1
