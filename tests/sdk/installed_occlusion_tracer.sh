#!/usr/bin/env bash
# Installs the SDK component of this build (library, headers, CMake package with
# perspecta::testing) into a scratch prefix, builds sdk/examples/occlusion_tracer against it
# out of tree with find_package(perspecta COMPONENTS testing), and runs its conformance
# test with ctest. The scratch folder has a fixed place in the build tree so ccache hits
# from one run to the next; it is removed afterwards.
set -euo pipefail
BUILD="$1"
SRC="$2"
WORK="$BUILD/sdk_occlusion_tracer_example"
rm -rf "$WORK"
trap 'rm -rf "$WORK"' EXIT
cmake --install "$BUILD" --prefix "$WORK/prefix" --component sdk >/dev/null
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$SRC/sdk/examples/occlusion_tracer" -B "$WORK/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$WORK/prefix" "${launcher[@]}" >/dev/null
cmake --build "$WORK/build"
ls "$WORK/build"/perspecta_example_straight_line.so
ctest --test-dir "$WORK/build" --output-on-failure
echo "installed SDK: occlusion tracer example built out of tree and passed its conformance suite"
