#!/usr/bin/env bash
# A rank that dies during an MPI sweep (issue 17, study/distributed.hpp): rank 1 is killed with
# SIGKILL after it delivered its first variant; mpirun then terminates the job, and rank 0 must
# say which rank was lost, write the outputs with the variants it received (those of rank 1
# delivered before its death included) and the lost ones marked, and the job must end non-zero.
#   mpi_rank_lost.sh MPIEXEC BHADYN STUDY OUT_DIR
set -u
mpiexec=$1 bhadyn=$2 study=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$mpiexec" --oversubscribe -np 2 "$bhadyn" sweep "$study" --analyses critical-speeds,forced \
  --threads 1 -o "$out/results" >"$out/stdout" 2>"$out/stderr" &
launcher=$!
fail() {
  echo "FAIL: $*"
  echo "--- stderr"
  cat "$out/stderr"
  kill "$launcher" 2>/dev/null
  exit 1
}
for _ in $(seq 1200); do  # up to 120 s for rank 1's first variant
  grep -q "(rank 1)" "$out/stderr" && break
  sleep 0.1
done
grep -q "(rank 1)" "$out/stderr" || fail "rank 1 delivered no variant"
victim=""
for status in /proc/[0-9]*/status; do  # the children of mpirun (no procps needed)
  dir=${status%/status}
  if grep -qx "PPid:[[:space:]]*$launcher" "$status" 2>/dev/null &&
    tr '\0' '\n' <"$dir/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
    victim=${dir#/proc/}
  fi
done
[ -n "$victim" ] || fail "no process of rank 1 under mpirun $launcher"
kill -9 "$victim"
wait "$launcher"
rc=$?
[ "$rc" -ne 0 ] || fail "mpirun exited with 0 after rank 1 was killed"
grep -q "error: MPI ranks 1 ended before delivering all their variants" "$out/stderr" ||
  fail "rank 0 did not name the lost rank"
json="$out/results/sweep.json"
[ -f "$json" ] || fail "rank 0 wrote no sweep.json"
grep -q '"message": "lost with rank 1: ' "$json" || fail "no variant marked lost with rank 1"
grep -q '"status": "ok"' "$json" || fail "no finished variant kept"
echo "rank 1 killed: mpirun exit $rc, rank 0 named it and wrote $(grep -c '"status": "ok"' "$json") finished variants"
