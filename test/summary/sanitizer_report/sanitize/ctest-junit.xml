<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="floor_features"
	tests="2"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="1"
	timestamp="2026-12-15T16:01:01"
	>
	<testcase name="grid_types_test" classname="grid_types_test" time="0.31" status="run">
		<system-out>[  PASSED  ] 2 tests.</system-out>
	</testcase>
	<testcase name="io_test" classname="io_test" time="0.52" status="run">
		<system-out>[==========] Running 1 test from 1 test suite.
[ RUN      ] Io.ReadsPcd
/work/main/src/io/pcd_reader.cpp:88:21: runtime error: signed integer overflow: 2147483647 + 1 cannot be represented in type 'int'
[       OK ] Io.ReadsPcd (10 ms)
[  PASSED  ] 1 test.</system-out>
	</testcase>
</testsuite>
