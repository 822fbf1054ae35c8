<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="3"
	failures="1"
	disabled="0"
	skipped="0"
	hostname=""
	time="1"
	timestamp="2026-12-15T15:50:01"
	>
	<testcase name="_ctest_floor_features_gtest_grid_types_test" classname="_ctest_floor_features_gtest_grid_types_test" time="0.0353143" status="run">
		<system-out>-- run_tests.py: execute commands with working directory "/work/main"
  /work/main/build/catkin/devel/lib/floor_features/grid_types_test --gtest_output=xml:/work/main/build/catkin/test_results/floor_features/gtest-grid_types_test.xml
Running main() from ./googletest/src/gtest_main.cc
[==========] Running 2 tests from 1 test suite.
[----------] Global test environment set-up.
[----------] 2 tests from GridTypes
[ RUN      ] GridTypes.ClassIds
[       OK ] GridTypes.ClassIds (0 ms)
[ RUN      ] GridTypes.CellIndex
[       OK ] GridTypes.CellIndex (0 ms)
[----------] 2 tests from GridTypes (0 ms total)

[----------] Global test environment tear-down
[==========] 2 tests from 1 test suite ran. (0 ms total)
[  PASSED  ] 2 tests.
-- run_tests.py: verify result "/work/main/build/catkin/test_results/floor_features/gtest-grid_types_test.xml"
</system-out>
	</testcase>
	<testcase name="_ctest_floor_features_roslaunch-check_launch_demo.launch" classname="_ctest_floor_features_roslaunch-check_launch_demo.launch" time="0.43" status="run">
		<system-out>-- run_tests.py: execute commands
  /usr/bin/cmake -E make_directory /work/main/build/catkin/test_results/floor_features
  /usr/bin/python3 /usr/lib/python3/dist-packages/roslaunch/__main__.py --check /work/main/launch/demo.launch
-- run_tests.py: verify result "/work/main/build/catkin/test_results/floor_features/roslaunch-check_launch_demo.launch.xml"
</system-out>
	</testcase>
	<testcase name="_ctest_floor_features_gtest_calibration_test" classname="_ctest_floor_features_gtest_calibration_test" time="0.0412" status="fail">
		<failure message=""/>
		<system-out>-- run_tests.py: execute commands with working directory "/work/main"
  /work/main/build/catkin/devel/lib/floor_features/calibration_test --gtest_output=xml:/work/main/build/catkin/test_results/floor_features/gtest-calibration_test.xml
sh: 1: /work/main/build/catkin/devel/lib/floor_features/calibration_test: not found
-- run_tests.py: verify result "/work/main/build/catkin/test_results/floor_features/gtest-calibration_test.xml"
Cannot find results, writing failure results to '/work/main/build/catkin/test_results/floor_features/MISSING-gtest-calibration_test.xml'
</system-out>
	</testcase>
</testsuite>
