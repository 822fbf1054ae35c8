// dynamic_reconfigure configs <-> core parameter structs, in one place for the nodelets and the tests.
#pragma once

#include "floor_features/CalibrationConfig.h"
#include "floor_features/ClassifierConfig.h"
#include "floor_features/MapperConfig.h"
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/mapper/floor_map.h"

namespace floor_features
{
/// `base` with every field the config carries replaced by the config's value.
ClassifierParams classifierParamsFromConfig(const ClassifierConfig& config, ClassifierParams base = ClassifierParams());
CalibrationParams calibrationParamsFromConfig(const CalibrationConfig& config,
                                              CalibrationParams base = CalibrationParams());
FloorMapParams mapperParamsFromConfig(const MapperConfig& config, FloorMapParams base = FloorMapParams());

}  // namespace floor_features
