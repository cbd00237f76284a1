#!/usr/bin/env bash
# Seed corpus and dictionary of one fuzz target, generated from the repository so that they follow
# the code: seeds from examples/, tool_library/ and tests/data/ (plus every saved regression input
# in tests/data/fuzz/TARGET/), dictionary entries from the field names and enum values the io layer
# reads (src/io/*.cpp) and from the unit table (src/model/units.cpp).
#   tests/fuzz/corpus.sh TARGET OUTDIR   ->  OUTDIR/seeds/*  and  OUTDIR/TARGET.dict
# Input layout per target (see tests/fuzz/fuzz_checks.hpp):
#   case_file, tool_library: the file as is;
#   survey_csv: one byte (odd: SI default units) + the CSV text;
#   quantity: three bytes (dimension index, unit system, flavour) + the text;
#   gui_script: the script as is;
#   witsml: the XML document as is (seeds in tests/data/witsml/);
#   study_file: the study file as is (base_case resolved in examples/).
set -euo pipefail
target=${1:?usage: corpus.sh TARGET OUTDIR}
out=${2:?usage: corpus.sh TARGET OUTDIR}
root="$(cd "$(dirname "$0")/../.." && pwd)"
rm -rf "$out/seeds"
mkdir -p "$out/seeds"
dict="$out/$target.dict"

# Dictionary helpers: one quoted token per line (libFuzzer -dict format: '"' and '\' escaped,
# bytes outside printable ASCII as \xNN).
emit() {
  printf '%s' "$1" | perl -e 'local $/; my $t = <STDIN>;
    $t =~ s/([\\"])/\\$1/g; $t =~ s/([^\x20-\x7e])/sprintf("\\x%02X", ord($1))/ge; print "\"$t\"\n"'
}
unit_names() {
  grep -oE '^\s*\{"[^"]+"|^\s*\{"\\""' "$root/src/model/units.cpp" | sed -E 's/^\s*\{"//; s/"$//; s/\\"/"/g'
}
field_names() { grep -ohE '"[a-z][a-z0-9_]*"' "$root"/src/io/*.cpp | tr -d '"' | sort -u; }

# The Dimension enumerators in declaration order: their index is the first byte of a quantity
# input.
dimension_index() {
  sed -n '/^enum class Dimension/,/^};/p' "$root/include/bhadyn/model/units.hpp" |
    grep -oE '^\s*k[A-Za-z]+' | tr -d ' ' | grep -nx "$1" | cut -d: -f1 | awk '{print $1 - 1}'
}

copy_seeds() {
  local prefix=$1 tag=$2
  shift 2
  local n=0 f
  for f in "$@"; do
    [[ -f $f ]] || continue
    n=$((n + 1))
    { printf "$prefix"; cat "$f"; } >"$out/seeds/$tag$n.$(basename "$f")"
  done
}

regressions=("$root/tests/data/fuzz/$target"/*)
case $target in
  case_file)
    copy_seeds '' s "$root"/examples/*.json "$root"/tests/data/*.json "$root"/tests/data/*/*.json \
      "${regressions[@]}"
    {
      field_names | while read -r k; do emit "$k"; emit "\"$k\":"; done
      unit_names | while read -r u; do emit " $u\""; done
      for t in '{' '}' '[' ']' ':' ',' 'null' 'true' 'false' '"bhadyn": 1' '"units": "si"' \
        '"file": "horizontal-erd-8.5in-survey.csv"' '1e308' '-0' '0.5' '"ref": "' \
        '"ref": "dc-8in-2.8125"'; do emit "$t"; done
      grep -ohE '"id": "[^"]+"' "$root"/tool_library/*.json | sed -E 's/"id": //' |
        while read -r id; do emit "$id"; done
    } | sort -u >"$dict"
    ;;
  tool_library)
    copy_seeds '' s "$root"/tool_library/*.json "${regressions[@]}"
    {
      field_names | while read -r k; do emit "$k"; emit "\"$k\":"; done
      unit_names | while read -r u; do emit " $u\""; done
      for t in '{' '}' '[' ']' ':' ',' 'null' 'true' 'false' '"bhadyn_library": 1' \
        '"units": "si"' '"components": ['; do emit "$t"; done
    } | sort -u >"$dict"
    ;;
  survey_csv)
    copy_seeds '\000' oilfield "$root"/examples/*.csv "$root"/tests/data/*.csv
    copy_seeds '\001' si "$root"/examples/*.csv
    copy_seeds '' regression "${regressions[@]}"
    printf '\001md_m;inc_deg;azi_deg\n0;0;0\n100,5;1,5;45\n' >"$out/seeds/semicolon.csv"
    printf '\000"MD (ft)"\t"Inc [deg]"\tAzimuth\r\n0\t0\t0\r\n# note\r\n\r\n1000\t3\t"12"\r\n' \
      >"$out/seeds/tab.csv"
    {
      for t in md inc azi incl az depth inclination azimuth 'measured depth' ft m deg rad feet \
        meters degrees ' (' ')' '[' ']' _ , ';' '#' '"' '""' 1e308 -0 +; do
        emit "$t"
      done
      printf '"\\xEF\\xBB\\xBF"\n"\\x09"\n"\\x0D\\x0A"\n"\\x0A"\n'
    } | sort -u >"$dict"
    ;;
  time_series_csv)
    # Seeds: the hand-written inputs (tests/data/fuzz/time_series_csv) and the head of the shipped
    # synthetic record (the whole record is 188 kB, too slow to mutate).
    copy_seeds '' regression "${regressions[@]}"
    head -n 40 "$root/examples/field-data/rotary-pendulum-bending-moment.csv" \
      >"$out/seeds/field_data_head.csv"
    printf 't (ms);x [g]\n0;0,5\n10;0,25\n20;-0,5\n' >"$out/seeds/semicolon.csv"
    {
      unit_names | while read -r u; do emit "[$u]"; emit " ($u)"; done
      for t in time t ' [s]' ' [ms]' ' [min]' '[' ']' '(' ')' , ';' '#' '"' '""' 1e308 -0 + \
        nan inf 0.02 1e-300; do
        emit "$t"
      done
      printf '"\\xEF\\xBB\\xBF"\n"\\x09"\n"\\x0D\\x0A"\n"\\x0A"\n'
    } | sort -u >"$dict"
    ;;
  quantity)
    # One seed per unit: "12.5 <unit>" for its own dimension, oilfield and SI, default flavour.
    n=0
    while IFS=$'\t' read -r unit dim; do
      idx=$(dimension_index "$dim")
      [[ -n $idx ]] || continue
      n=$((n + 1))
      printf "\\$(printf '%03o' "$idx")\\000\\000%s" "12.5 $unit" >"$out/seeds/unit.$n"
      printf "\\$(printf '%03o' "$idx")\\001\\001%s" "-0.001 $unit" >"$out/seeds/unit_si.$n"
    done < <(grep -oE '^\s*\{"([^"]+|\\")", D::k[A-Za-z]+' "$root/src/model/units.cpp" |
      sed -E 's/^\s*\{"(.*)", D::(k[A-Za-z]+)$/\1\t\2/; s/\\"/"/g')
    printf '\001\000\001%s' '6.75' >"$out/seeds/bare"
    printf '\001\000\002%s' '  +1e3 ft ' >"$out/seeds/spaces"
    copy_seeds '' regression "${regressions[@]}"
    {
      unit_names | while read -r u; do emit "$u"; emit " $u"; done
      for t in e E e+308 e-324 . - + ' ' inf nan 0x 1e308 4.9e-324 2.2250738585072014e-308; do
        emit "$t"
      done
    } | sort -u >"$dict"
    ;;
  gui_script)
    # Seeds: the shipped scripts (tests/gui/scripts, docs/images) and the example in docs/gui.md.
    copy_seeds '' s "$root"/tests/gui/scripts/*.txt "$root"/docs/images/*.txt "${regressions[@]}"
    awk '/^Example \(the CTest session/ { on = 1 } on && /^```$/ { if (in_block) exit; in_block = 1; next }
      in_block' "$root/docs/gui.md" >"$out/seeds/docs_gui_md.txt"
    printf 'units si\nframes 3\nwait 5\nselect 0\nexpect-not "x \\"y\\" \\\\"\n' \
      >"$out/seeds/numbers.txt"
    {
      # The verbs, as the parser lists them (src/gui/script_parse.cpp), and their keywords.
      sed -n '/^const std::vector<std::string>& script_verbs/,/^}/p' \
        "$root/src/gui/script_parse.cpp" | grep -oE '"[a-z-]+"' | tr -d '"' |
        while read -r v; do emit "$v"; emit "$v "; emit "
$v "; done
      for t in oilfield si '"' '\"' '\\' '#' ' ' $'\t' $'\r\n' $'\n' 0 1 300 100000 100001 \
        2147483648 -1 '"bha[2].od"' '"6.75 in"' '"Critical speeds"' '"Analysis"' @CASE@; do
        emit "$t"
      done
    } | sort -u >"$dict"
    ;;
  study_file)
    # Seeds: the shipped study (its base case is next to it, in examples/, where the fuzz target
    # resolves base_case) and the saved regression inputs.
    copy_seeds '' s "$root"/examples/*-study.json "${regressions[@]}"
    {
      field_names | while read -r k; do emit "$k"; emit "\"$k\":"; done
      unit_names | while read -r u; do emit " $u\""; done
      for t in '{' '}' '[' ']' ':' ',' 'null' 'true' 'false' '"bhadyn_study": 1' \
        '"base_case": "motor-6.75in-near-vertical.json"' '"base_case": "rotary-pendulum-12in.json"' \
        '"change": "' 'add_stabilizer' 'move_stabilizer' 'remove_stabilizer' 'stabilizer_gauge' \
        'swap_component' 'component_length' 'rpm' 'wob' 'flow_rate' 'mud_weight' '1e308' '-0'; do
        emit "$t"
      done
    } | sort -u >"$dict"
    ;;
  witsml)
    copy_seeds '' s "$root"/tests/data/witsml/*.xml "${regressions[@]}"
    {
      # Element names and uom spellings the reader knows (src/witsml/*.cpp, the unit table).
      grep -ohE '"[a-z][A-Za-z]+"' "$root"/src/witsml/*.cpp | tr -d '"' | sort -u |
        while read -r e; do emit "<$e>"; emit "</$e>"; emit "<$e uom=\""; done
      unit_names | while read -r u; do emit "uom=\"$u\""; done
      for t in '<?xml version="1.0"?>' 'xmlns="http://www.witsml.org/schemas/1series"' \
        'witsml:' '<![CDATA[' ']]>' '<!--' '-->' '&amp;' '&#x41;' '/>' 1e308 -0 nan; do
        emit "$t"
      done
    } | sort -u >"$dict"
    ;;
  *)
    echo "corpus.sh: unknown target '$target' (case_file, quantity, survey_csv, time_series_csv, tool_library," \
      "gui_script, witsml, study_file)" >&2
    exit 2
    ;;
esac
echo "$(find "$out/seeds" -type f | wc -l) seeds, $(wc -l <"$dict") dictionary entries for $target"
