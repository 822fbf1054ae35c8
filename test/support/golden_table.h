// The golden table (test/data/golden/classification.txt): the classifier's answer, cell for cell, for every library
// scene, sensor scene and real frame at 2 and 1 cm. Per frame a line holds a hash of the class matrix, one of the
// hazard and unknown_reason layers (as integers) and the class counts, so one changed cell fails the test.
//
// Two tests fill it, each from frames it classifies anyway, so no frame is classified twice: the scene-library test
// (classification_scenes_test) the library scenes' first frames, the golden test (classification_golden_test) the
// sensor scenes and the real frames. A change that means to change classes regenerates the table (and says so in its
// commit), running both with FLOOR_FEATURES_REGENERATE_GOLDEN=1: each writes its frames into the source tree's table
// instead of comparing them.
#pragma once

#include "floor_features/classifier/classifier.h"

#include <map>
#include <string>

namespace floor_features
{
namespace test
{
using GoldenTable = std::map<std::string, std::string>;  ///< frame key -> fingerprint

/// Frames 0 .. kGoldenFramesPerScene - 1 of each scene (seeds 0, 1) are in the table.
constexpr int kGoldenFramesPerScene = 2;

/// One frame's line: rows x cols, the class hash, the hazard + unknown_reason hash, the class counts.
std::string goldenFingerprint(const ClassifiedGrid& grid);

/// "2cm", "1cm": the resolution part of a key.
std::string goldenResolutionTag(double resolution_m);

/// The key of a scene's frame: "scene/<name>/<frame>/<tag>".
std::string goldenSceneKey(const std::string& scene, int frame, double resolution_m);

/// The stored table (empty when there is none).
GoldenTable readGoldenTable();

/// True when FLOOR_FEATURES_REGENERATE_GOLDEN=1 asks to write the table instead of comparing with it.
bool regeneratingGolden();

/// Compares every frame of `now` with its stored line, a gtest failure for each frame missing or differing; when
/// regenerating, writes them into the stored table instead, keeping its other lines but those `stale` says to drop.
void checkGolden(const GoldenTable& now, bool (*stale)(const std::string& key) = nullptr);
}  // namespace test
}  // namespace floor_features
