# Gravity from an accelerometer, and a knock on the camera.
floor_features_library(floor_features_imu SOURCES gravity_estimator.cpp knock_detector.cpp
                       DEPENDS floor_features_common)
