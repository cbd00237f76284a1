#!/bin/sh
# check.sh REGEX... -- COMMAND ARGS...: runs COMMAND, shows its output, and exits 0 only when it
# exited 0 and every REGEX (grep -E) matches a line of its output; 77 (skipped) passes through.
n=0
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  n=$((n + 1)); eval "re_$n=\$1"; shift
done
[ "$#" -gt 0 ] && shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
[ "$rc" -eq 77 ] && exit 77
if [ "$rc" -ne 0 ]; then echo "check.sh: exit code $rc (expected 0)"; exit 1; fi
i=1
while [ "$i" -le "$n" ]; do
  eval "re=\$re_$i"
  if ! printf '%s\n' "$out" | grep -Eq -- "$re"; then echo "check.sh: no line matches '$re'"; exit 1; fi
  i=$((i + 1))
done
exit 0
