#!/usr/bin/env bash
# Regenerates every picture of docs/images from the shipped examples, with the current build
# (issue 16: the docs' pictures come from one command, not from hand runs).
#   tools/docs-images.sh            # builds bhadyn (tools/build.sh bhadyn), writes docs/images/*.png
#   BHADYN=path/to/bhadyn tools/docs-images.sh   # use an existing executable, no build
# The commands are the ones docs/gui.md shows under each picture; the GUI screenshots come from
# the headless tour docs/images/gui_tour.txt. Needs a GUI build (OSMesa); no display.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z ${BHADYN:-} ]]; then
  tools/build.sh bhadyn
  BHADYN=build/bhadyn
fi
out=docs/images
size=(--size 1100x460)
main=examples/rotary-pendulum-12in.json
motor=examples/motor-6.75in-near-vertical.json
erd=examples/horizontal-erd-8.5in.json

for p in bha well mode-shapes critical-speeds lateral-map natfreq buckling snaking bending-moment \
  statics-modes; do
  "$BHADYN" render "$p" "$main" -o "$out/render_$p.png" "${size[@]}"
done
"$BHADYN" render bha "$motor" -o "$out/render_bha_motor.png" --size 1100x420
"$BHADYN" render well "$erd" -o "$out/render_well_erd.png" "${size[@]}"
# The rotary example has no excitation (zero response): the forced plots use the motor example.
"$BHADYN" render resonance-curve "$motor" -o "$out/render_resonance-curve.png" "${size[@]}"
"$BHADYN" render dynamic-bending-moment "$motor" --rpm 150 \
  -o "$out/render_dynamic-bending-moment.png" "${size[@]}"
# The forced map with a 60000 ft.lbf moment threshold added to the motor example (a temporary case
# next to the example, so that its relative paths resolve).
threshold_case=$(mktemp examples/.docs-images-XXXXXX.json)
trap 'rm -f "$threshold_case"' EXIT
python3 - "$motor" "$threshold_case" <<'PY'
import json, sys
case = json.load(open(sys.argv[1]))
case.setdefault("analysis", {}).setdefault("forced", {})["moment_threshold"] = "60000 ft.lbf"
json.dump(case, open(sys.argv[2], "w"), indent=2)
PY
"$BHADYN" render forced-map "$threshold_case" -o "$out/render_forced-map.png" "${size[@]}"
"$BHADYN" render 3d-view "$motor" --view side --exaggeration 3 --size 1100x600 \
  -o "$out/render_3d_view_side.png"
# Field data against the model: the synthetic record of tools/field-data-example.py.
"$BHADYN" spectrum examples/field-data/rotary-pendulum-bending-moment.csv --case "$main" \
  --channel bending_moment --fmax "6 Hz" --png "$out/spectrum_rotary-pendulum.png" >/dev/null
"$BHADYN" gui --headless --size 1280x800 --script "$out/gui_tour.txt"
# One page of the PDF report (docs/examples/report.md): the critical-speeds section's first page,
# found through its heading, rendered by pdftoppm (poppler-utils) at 80 dpi.
report_pdf=$(mktemp --suffix=.pdf)
trap 'rm -f "$threshold_case" "$report_pdf"' EXIT
"$BHADYN" report "$main" --analyses critical-speeds -o "$report_pdf"
pages=$(pdfinfo "$report_pdf" | awk '/^Pages:/ {print $2}')
for ((page = 3; page <= pages; page++)); do
  if pdftotext -f "$page" -l "$page" "$report_pdf" - | grep -q "^4. Critical speeds"; then
    pdftoppm -png -r 80 -f "$page" -l "$page" -singlefile "$report_pdf" "$out/report_critical_speeds_page"
    break
  fi
done
rm -f "$out"/*.png.layout  # the screenshots' panel layouts (for the tests), not pictures
echo "docs-images: wrote $(ls "$out"/*.png | wc -l) pictures in $out"
