#!/usr/bin/env bash
# Runs one study of tools/design_study.sh and checks that its result and every
# figure it promises (PNG and SVG) were written and are not empty.
#   check_study.sh STUDY OUTDIR
set -euo pipefail
study="$1" out="$2"
case "$study" in
  rt-rb) dir=rt_rb; figures=(contour_roll_angle contour_a_w contour_pitch_angle contour_roll_angle_vs_pad_aw dlc_sws_vs_rad) ;;
  radar) dir=radar; figures=(radar lines_body lines_dlc) ;;
  *) echo "check_study.sh: no check for '$study'" >&2; exit 2 ;;
esac
rm -rf "${out:?}/$dir"
tools/design_study.sh --out "$out" --jobs 2 "$study" > "$out.$dir.log"
"${HYDRONET_PYTHON:-python3}" - "$out/$dir/sweep.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "hydronet-sweep/1"
assert len(d["points"]) == d["num_points"], "every point evaluated"
assert all("error" not in p and p["converged"] for p in d["points"]), "no failed or unconverged point"
print(f"{sys.argv[1]}: {d['num_points']} points")
PY
for f in "${figures[@]}"; do
  for ext in png svg; do
    test -s "$out/$dir/$f.$ext" || { echo "missing figure $out/$dir/$f.$ext" >&2; exit 1; }
  done
done
echo "study $study: ${#figures[@]} figures as PNG and SVG in $out/$dir"
