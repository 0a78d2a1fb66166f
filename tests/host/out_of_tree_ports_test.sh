#!/usr/bin/env bash
# Named input ports as a lab uses them: install the SDK from the build tree into a
# temporary prefix, build tests/host/out_of_tree/two_trials (a plugin with two Points3D
# input ports, linking kinelab::sdk only) out of tree against it, run a config that names
# the ports and check that each trial arrived on its own port; then check that a mistyped
# port name fails `kinelab validate` at its line and column with a suggestion.
#
# usage: out_of_tree_ports_test.sh CMAKE NINJA BUILD_DIR SOURCE_DIR KINELAB_CLI GOOD_FIXTURES_DIR
set -euo pipefail
cmake=$1 ninja=$2 build=$3 src=$4 kinelab=$5 fixtures=$6

tmp=$(mktemp -d "${TMPDIR:-/tmp}/kinelab-ports.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
plugin_src="$src/tests/host/out_of_tree/two_trials"

if grep -rnE 'kinelab/host|framework/' "$plugin_src"; then
  fail "the out-of-tree plugin refers to the host (lines above)"
fi

# 1. Install the SDK and build the plugin against the installed package only.
"$cmake" --install "$build/sdk" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "install"; }
"$cmake" -S "$plugin_src" -B "$tmp/build" -G Ninja -DCMAKE_MAKE_PROGRAM="$ninja" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configure"; }
grep -q "^kinelab_DIR:PATH=$tmp/prefix/" "$tmp/build/CMakeCache.txt" \
  || fail "find_package(kinelab) did not use the installed package: $(grep '^kinelab_DIR' "$tmp/build/CMakeCache.txt")"
"$cmake" --build "$tmp/build" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "build"; }
[ -f "$tmp/build/kinelab-two_trials.so" ] || fail "the plugin built no kinelab-two_trials.so"
grep -q -- "-I$src/sdk/include" "$tmp/build/build.ninja" && fail "the plugin was compiled against the source tree's SDK headers"

# 2. Two trials (different frame counts and landmarks, so each is recognisable), each named
# on its own port. The static trial is listed first, so routing by order would swap them.
cat > "$tmp/compare.yaml" <<'YAML'
kinelab: 1
name: compare
stages:
  - {id: static_trial, use: fixture.points3d, with: {frames: 2, landmarks: [head]}}
  - {id: dynamic_trial, use: fixture.points3d, with: {frames: 7, landmarks: [hip, knee]}}
  - id: compare
    use: lab.two_trials
    inputs:
      reference: static_trial
      points: dynamic_trial
YAML
export KINELAB_PLUGIN_PATH="$tmp/build:$fixtures"
"$kinelab" run "$tmp/compare.yaml" --out "$tmp/out" --quiet > "$tmp/run.out" || fail "the pipeline with the out-of-tree plugin failed"
expected=$'points: 7 frames, hip knee\nreference: 2 frames, head'
[ "$(cat "$tmp/out/compare.ports.txt")" = "$expected" ] \
  || fail "the ports received the wrong trials: $(cat "$tmp/out/compare.ports.txt")"
grep -qF "$tmp/build/kinelab-two_trials.so" "$tmp/out/run.json" || fail "run.json does not name the out-of-tree library"

# 3. A mistyped port name: exit status 2, at the key's line and column, with a suggestion.
sed 's/      reference: static_trial/      refrence: static_trial/' "$tmp/compare.yaml" > "$tmp/typo.yaml"
set +e
"$kinelab" validate "$tmp/typo.yaml" 2> "$tmp/typo.err" > "$tmp/typo.out"
status=$?
set -e
[ "$status" -eq 2 ] || fail "validate of a mistyped port exited with $status, expected 2"
want="$tmp/typo.yaml:9:7: error: unknown input port 'refrence' of stage 'compare' (lab.two_trials) (did you mean 'reference'?); it takes points (Points3D), reference (Points3D)"
grep -qxF "$want" "$tmp/typo.err" || { cat "$tmp/typo.err"; fail "expected the line: $want"; }
echo "PASS: out-of-tree plugin got each trial on its own port; a mistyped port fails at its line"
