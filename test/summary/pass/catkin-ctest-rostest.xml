<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="1"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="68"
	timestamp="2026-12-15T15:55:59"
	>
	<testcase name="_ctest_floor_features_rostest_test_rostest_soak.test" classname="_ctest_floor_features_rostest_test_rostest_soak.test" time="68.58" status="run">
		<system-out>-- run_tests.py: execute commands
  /usr/bin/python3 /usr/bin/rostest --pkgdir=/work/main --package=floor_features --results-filename test_rostest_soak.xml --results-base-dir "/work/main/build/catkin/test_results" /work/main/test/rostest/soak.test 
... logging to /work/main/build/ros_home/log/rostest-vm-10133.log
[ROSUNIT] Outputting test results to /work/main/build/catkin/test_results/floor_features/rostest-test_rostest_soak.xml
[Testcase: testsoak] ... ok

[ROSTEST]-----------------------------------------------------------------------

[floor_features.rosunit-soak/RateAndLatency][passed]
[floor_features.rosunit-soak/MemoryBounded][passed]

SUMMARY
 * RESULT: SUCCESS
 * TESTS: 2
 * ERRORS: 0
 * FAILURES: 0

rostest log file is in /work/main/build/ros_home/log/rostest-vm-10133.log
-- run_tests.py: verify result "/work/main/build/catkin/test_results/floor_features/rostest-test_rostest_soak.xml"
</system-out>
	</testcase>
</testsuite>
