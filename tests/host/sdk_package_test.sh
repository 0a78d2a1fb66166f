#!/usr/bin/env bash
# The SDK package as a lab uses it: install the SDK from the build tree into a temporary
# prefix, configure and build sdk/examples/segment_length out of tree against it
# (find_package(kinelab), Ninja), then run a pipeline that uses the example plugin and
# check the lengths it computed against the closed form of the fixture's points.
#
# usage: sdk_package_test.sh CMAKE NINJA BUILD_DIR SOURCE_DIR KINELAB_CLI GOOD_FIXTURES_DIR PYTHON
set -euo pipefail
cmake=$1 ninja=$2 build=$3 src=$4 kinelab=$5 fixtures=$6 python=$7

tmp=$(mktemp -d "${TMPDIR:-/tmp}/kinelab-sdk-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
example="$src/sdk/examples/segment_length"

# 1. The example is a lab's plugin: it includes SDK headers only, nothing of the host.
if grep -rnE 'kinelab/host|framework/' "$example"; then
  fail "the SDK example refers to the host (lines above); it may include <kinelab/...> SDK headers only"
fi
grep -q 'find_package(kinelab' "$example/CMakeLists.txt" || fail "the example does not use find_package(kinelab)"

# 2. Install the SDK package (the sdk/ part of the build tree) into a fresh prefix.
"$cmake" --install "$build/sdk" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "install"; }
config=$(find "$tmp/prefix" -name kinelabConfig.cmake | head -n 1)
[ -n "$config" ] || fail "no kinelabConfig.cmake installed"
[ -f "$(dirname "$config")/kinelabConfigVersion.cmake" ] || fail "no kinelabConfigVersion.cmake installed"
[ -f "$tmp/prefix/include/kinelab/plugin.hpp" ] || fail "SDK headers not installed"
[ -f "$tmp/prefix/include/kinelab/sdk_export.hpp" ] || fail "generated export header not installed"
[ ! -e "$tmp/prefix/include/kinelab/host" ] || fail "host headers were installed with the SDK"

# 3. Configure and build the example out of tree against the installed package only.
"$cmake" -S "$example" -B "$tmp/build" -G Ninja -DCMAKE_MAKE_PROGRAM="$ninja" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configure"; }
grep -q "^kinelab_DIR:PATH=$(dirname "$config")\$" "$tmp/build/CMakeCache.txt" \
  || fail "find_package(kinelab) did not use the installed package: $(grep '^kinelab_DIR' "$tmp/build/CMakeCache.txt")"
"$cmake" --build "$tmp/build" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "build"; }
plugin="$tmp/build/kinelab-segment_length.so"
[ -f "$plugin" ] || fail "the example built no $plugin"
# Compiled against the installed headers, not the source tree's.
grep -q -- "-I$src/sdk/include" "$tmp/build/build.ninja" && fail "the example was compiled against the source tree's SDK headers"
grep -q -- "$tmp/prefix/include" "$tmp/build/build.ninja" || fail "the example was not compiled against the installed SDK headers"

# 4. A pipeline: fixture input (closed-form Points3D) -> metric.segment_length (x2) -> CSV.
cat > "$tmp/segment.yaml" <<'YAML'
kinelab: 1
name: segment
stages:
  - {id: src, use: fixture.points3d, with: {frames: 20, landmarks: [hip, knee, ankle]}}
  - {id: thigh, use: metric.segment_length, inputs: [src], with: {from: hip, to: knee, name: thigh_m}}
  - {id: leg, use: metric.segment_length, inputs: [src], with: {from: hip, to: ankle, name: leg_m}}
  - {id: table, use: fixture.exporter, inputs: [thigh, leg], with: {file: lengths.csv}}
YAML
KINELAB_PLUGIN_PATH="$tmp/build:$fixtures" "$kinelab" run "$tmp/segment.yaml" --out "$tmp/out" --quiet \
  || fail "the pipeline with the example plugin failed"

# 5. Check: the plugin came from the out-of-tree build, and the lengths match the closed
# form of fixture.points3d: |landmark b - landmark a| = |b - a| (1 + 0.1 f) sqrt(0.0425) m.
# Tolerance 1e-12 m: the plugin's norm of a difference of doubles of size ~1 m differs from
# the closed form by a few ulp (~1e-16 m); 1e-12 leaves room and still catches any real error.
"$python" - "$tmp/out/run.json" "$tmp/out/lengths.csv" "$plugin" <<'PY'
import csv, json, math, os, sys
run_json, lengths_csv, plugin = sys.argv[1:4]
record = json.load(open(run_json))
assert record["status"] == "ok", record
libraries = {s["id"]: s["library"] for s in record["stages"]}
assert os.path.realpath(libraries["thigh"]) == os.path.realpath(plugin), libraries
assert os.path.realpath(libraries["leg"]) == os.path.realpath(plugin), libraries
rows = list(csv.DictReader(open(lengths_csv)))
assert len(rows) == 20, len(rows)
worst = 0.0
for f, row in enumerate(rows):
    unit = (1 + 0.1 * f) * math.sqrt(0.0425)
    for name, landmarks_apart in (("thigh_m", 1), ("leg_m", 2)):
        err = abs(float(row[name]) - landmarks_apart * unit)
        worst = max(worst, err)
        assert err < 1e-12, (f, name, row[name], landmarks_apart * unit)
print("segment lengths of 20 frames match the closed form; worst error %.3g m" % worst)
PY
echo "PASS: SDK installed, example built out of tree, pipeline lengths correct"
