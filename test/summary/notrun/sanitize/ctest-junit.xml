<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="floor_features"
	tests="3"
	failures="0"
	disabled="0"
	skipped="1"
	hostname=""
	time="1"
	timestamp="2026-12-15T16:01:01"
	>
	<testcase name="grid_types_test" classname="grid_types_test" time="0.31" status="run">
		<system-out>[  PASSED  ] 2 tests.</system-out>
	</testcase>
	<testcase name="io_test" classname="io_test" time="0.52" status="run">
		<system-out>[  PASSED  ] 1 test.</system-out>
	</testcase>
	<testcase name="pose_test" classname="pose_test" time="0" status="notrun">
		<skipped message="Unable to find executable"/>
		<system-out>Unable to find executable: /work/main/build/sanitize/pose_test</system-out>
	</testcase>
</testsuite>
