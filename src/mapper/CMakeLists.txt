# Floor memory: grids fused into a rolling map in odom, and the occupancy costs of the classes.
floor_features_library(floor_features_mapper SOURCES costmap.cpp floor_map.cpp input_health.cpp
                       DEPENDS floor_features_classifier floor_features_common)
