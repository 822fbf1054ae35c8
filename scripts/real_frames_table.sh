#!/usr/bin/env bash
# Prints the real frames' table (README.md, Limitations; test/data/real/README.md, Truth): per frame of test/data/real
# and profile (kinect_v1, auto), the labelled floor within 3.5 m by class, the labelled obstacles in obstacle cells,
# the drops found and the hazard cells the chair reaches, each frame calibrated by the package and classified as
# floor_tool does. Builds the test it runs (classification_real_frames_test, RealFramesTable) first.
set -euo pipefail
source "$(dirname "$0")/env.sh"
cmake --build "$FLOOR_FEATURES_BUILD" --target classification_real_frames_test -j"${JOBS:-2}" >/dev/null
"$FLOOR_FEATURES_BUILD/devel/lib/floor_features/classification_real_frames_test" --gtest_filter='RealFramesTable.*' |
  sed -n 's/^\[ table    \] //p'
