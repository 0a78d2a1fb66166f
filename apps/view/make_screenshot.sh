#!/bin/sh
# Makes docs/images/viewer.png and viewer_saved.png, the pictures in docs/viewing.md: the
# stock analysis (configs/hurdling.yaml without its render stages) run into a temporary
# folder, then `kinelab view` on it under Xvfb with the free view turned, the left thigh and
# shank picked and the trajectories on: its window saved by --screenshot, and the same view
# saved by --save (render.four_pane, without a window).
# Usage: apps/view/make_screenshot.sh [BUILD_DIR]   (default: build)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -n "1,/^  # ---- The paper's figures/p" "$root/configs/hurdling.yaml" |
  sed "s#model: models/#model: $root/configs/models/#; s#\.\./data/#$root/data/#g" > "$tmp/analysis.yaml"
"$build/bin/kinelab" run "$tmp/analysis.yaml" --out "$tmp/run" > "$tmp/run.log" 2>&1 || { cat "$tmp/run.log" >&2; exit 1; }
xvfb-run -a -s "-screen 0 1280x800x24" "$build/bin/kinelab" view "$tmp/run" --phi 35 --theta 20 --frame 30 \
  --trajectories --pick left_hip-left_knee,left_knee-left_ankle --screenshot "$root/docs/images/viewer.png"
xvfb-run -a "$build/bin/kinelab" view "$tmp/run" --phi 35 --theta 20 --frame 30 \
  --trajectories --pick left_hip-left_knee,left_knee-left_ankle --save "$root/docs/images/viewer_saved.png"
