<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="floor_features"
	tests="2"
	failures="1"
	disabled="0"
	skipped="0"
	hostname=""
	time="1"
	timestamp="2026-12-15T16:01:01"
	>
	<testcase name="grid_types_test" classname="grid_types_test" time="0.31" status="run">
		<system-out>[  PASSED  ] 2 tests.</system-out>
	</testcase>
	<testcase name="io_test" classname="io_test" time="0.61" status="fail">
		<failure message=""/>
		<system-out>[==========] Running 1 test from 1 test suite.
[ RUN      ] Io.ReadsPcd
=================================================================
==4242==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x602000000014 at pc 0x55d0c2 bp 0x7ffd sp 0x7ffc
READ of size 4 at 0x602000000014 thread T0
    #0 0x55d0c2 in floor_features::readPcd(std::string const&amp;) /work/main/src/io/pcd_reader.cpp:91
SUMMARY: AddressSanitizer: heap-buffer-overflow /work/main/src/io/pcd_reader.cpp:91 in floor_features::readPcd
==4242==ABORTING</system-out>
	</testcase>
</testsuite>
