<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2" failures="0" disabled="0" errors="0" time="0.002" timestamp="2026-12-15T15:50:01.120" name="AllTests">
  <testsuite name="GridTypes" tests="2" failures="0" disabled="0" skipped="0" errors="0" time="0.002" timestamp="2026-12-15T15:50:01.120">
    <testcase name="ClassIds" file="/work/main/test/common/grid_types_test.cpp" line="10" status="run" result="completed" time="0.001" timestamp="2026-12-15T15:50:01.120" classname="GridTypes" />
    <testcase name="CellIndex" file="/work/main/test/common/grid