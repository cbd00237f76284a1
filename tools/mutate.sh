#!/usr/bin/env bash
# Mutation check: does the test suite bite? Each mutation in tools/mutations.txt is a deliberate
# formula change (file, exact original text, replacement, test targets, ctest regex). For each:
# the original text must occur exactly once in the file (else the script stops: the source moved
# on and the list needs an update), the file is mutated, only the listed test targets are rebuilt,
# only the listed tests are run, the mutation is recorded as killed (a test failed) or survived
# (all passed), and the file is ALWAYS restored (trap), also on Ctrl-C or a failed build.
#
#   tools/mutate.sh [-n] [-b BUILD_DIR] [-l LIST] [-o RESULT.tsv] [ID ...]
#
# -n: only check that every mutation applies (its text occurs once); build and run nothing.
#
# Default build dir: build (configured as in CONTRIBUTING.md). Without IDs every mutation runs.
# Result: a TSV (id, file, result, first failing tests) and a summary; exit 1 if any mutation
# survived or could not be applied. A mutation whose build fails is reported as "build-error"
# (not counted as killed: the list must hold compiling changes). CPU heavy: each mutation
# rebuilds one object and relinks its test binaries; keep each test set small (-j2).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
list=$root/tools/mutations.txt
out=$root/build/mutations.tsv
dry_run=0
while getopts "nb:l:o:" opt; do
  case $opt in
    n) dry_run=1 ;;
    b) build=$OPTARG ;;
    l) list=$OPTARG ;;
    o) out=$OPTARG ;;
    *) echo "usage: $0 [-n] [-b BUILD_DIR] [-l LIST] [-o RESULT.tsv] [ID ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
only=("$@")
[[ -d $build ]] || { echo "no build directory $build (configure first)" >&2; exit 2; }

backup=""
target_file=""
restore() {
  if [[ -n $backup && -f $backup ]]; then
    cp "$backup" "$target_file"  # new mtime: the next build recompiles the restored source
    rm -f "$backup"
    backup=""
  fi
}
trap restore EXIT
trap 'restore; echo "interrupted" >&2; exit 130' INT TERM

# Literal count and replace of $FROM by $TO in a file, with perl (no regex, no shell quoting).
count_of() { FROM=$1 perl -0777 -ne '$n = () = /\Q$ENV{FROM}\E/g; print $n' "$2"; }
replace_in() { FROM=$1 TO=$2 perl -0777 -pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/' "$3"; }

# Parse the list: blocks of "key: value" lines separated by blank lines; '#' lines are comments.
ids=(); files=(); froms=(); tos=(); targets=(); tests=()
flush() {
  if [[ -n ${m_id:-} ]]; then
    ids+=("$m_id"); files+=("$m_file"); froms+=("$m_from"); tos+=("$m_to")
    targets+=("$m_targets"); tests+=("$m_tests")
  fi
  m_id=""; m_file=""; m_from=""; m_to=""; m_targets=""; m_tests=""
}
flush
while IFS= read -r line || [[ -n $line ]]; do
  [[ $line =~ ^# ]] && continue
  if [[ -z ${line//[[:space:]]/} ]]; then flush; continue; fi
  key=${line%%:*}
  value=${line#*: }
  case $key in
    id) m_id=$value ;;
    file) m_file=$value ;;
    from) m_from=$value ;;
    to) m_to=$value ;;
    targets) m_targets=$value ;;
    tests) m_tests=$value ;;
    why) ;;
    *) echo "$list: unknown key '$key' in: $line" >&2; exit 2 ;;
  esac
done < "$list"
flush

# Check every selected mutation applies before running any (fail loudly, change nothing).
selected=()
for i in "${!ids[@]}"; do
  if ((${#only[@]})); then
    keep=0
    for o in "${only[@]}"; do [[ $o == "${ids[$i]}" ]] && keep=1; done
    ((keep)) || continue
  fi
  f=$root/${files[$i]}
  [[ -f $f ]] || { echo "mutation ${ids[$i]}: no file ${files[$i]}" >&2; exit 2; }
  [[ -n ${froms[$i]} && -n ${targets[$i]} && -n ${tests[$i]} ]] ||
    { echo "mutation ${ids[$i]}: from, targets and tests are required" >&2; exit 2; }
  n=$(count_of "${froms[$i]}" "$f")
  if [[ $n != 1 ]]; then
    echo "mutation ${ids[$i]}: the original text occurs $n times in ${files[$i]} (must be 1):" >&2
    echo "  ${froms[$i]}" >&2
    exit 2
  fi
  selected+=("$i")
done
((${#selected[@]})) || { echo "no mutation selected" >&2; exit 2; }
if ((dry_run)); then
  echo "${#selected[@]} mutations apply (each original text occurs once)"
  exit 0
fi

printf "id\tfile\tresult\tkilled by\n" > "$out"
killed=0; survived=0; errors=0
for i in "${selected[@]}"; do
  id=${ids[$i]}
  target_file=$root/${files[$i]}
  backup=$(mktemp)
  cp "$target_file" "$backup"
  replace_in "${froms[$i]}" "${tos[$i]}" "$target_file"
  echo "=== $id (${files[$i]}): '${froms[$i]}' -> '${tos[$i]}'"
  log=$build/mutation_$id.log
  # shellcheck disable=SC2086  # targets is a space-separated list
  if ! cmake --build "$build" --target ${targets[$i]} -j2 > "$log" 2>&1; then
    result=build-error; by="(see $log)"; errors=$((errors + 1))
  elif ctest --test-dir "$build" -R "${tests[$i]}" -j2 --timeout 600 --no-tests=error \
      >> "$log" 2>&1; then
    result=SURVIVED; by="-"; survived=$((survived + 1))
  else
    if grep -q "No tests were found" "$log"; then
      result=no-tests; by="(regex matched no test)"; errors=$((errors + 1))
    else
      result=killed
      by=$(sed -n '/The following tests FAILED:/,$p' "$log" | grep -E '^[[:space:]]+[0-9]+ - ' |
           sed -E 's/^[[:space:]]+[0-9]+ - ([^ ]+).*/\1/' | head -3 | paste -sd, -)
      killed=$((killed + 1))
    fi
  fi
  restore
  echo "    $result $by"
  printf "%s\t%s\t%s\t%s\n" "$id" "${files[$i]}" "$result" "$by" >> "$out"
done
echo "killed $killed, survived $survived, errors $errors of ${#selected[@]} (table: $out)"
((survived == 0 && errors == 0))
