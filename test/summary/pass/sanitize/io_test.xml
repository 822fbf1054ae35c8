<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="1" failures="0" disabled="0" errors="0" time="0.01" timestamp="2026-12-15T16:01:02.000" name="AllTests">
  <testsuite name="Io" tests="1" failures="0" disabled="0" skipped="0" errors="0" time="0.01" timestamp="2026-12-15T16:01:02.000">
    <testcase name="ReadsPcd" file="/work/main/test/io/io_test.cpp" line="12" status="run" result="completed" time="0.01" timestamp="2026-12-15T16:01:02.000" classname="Io" />
  </testsuite>
</testsuites>
