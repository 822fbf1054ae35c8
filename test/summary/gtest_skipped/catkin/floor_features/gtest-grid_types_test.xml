<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2" failures="0" disabled="0" errors="0" time="0.002" timestamp="2026-12-15T15:50:01.120" name="AllTests">
  <testsuite name="GridTypes" tests="2" failures="0" disabled="0" skipped="1" errors="0" time="0.002" timestamp="2026-12-15T15:50:01.120">
    <testcase name="ClassIds" file="/work/main/test/common/grid_types_test.cpp" line="10" status="run" result="completed" time="0.001" timestamp="2026-12-15T15:50:01.120" classname="GridTypes" />
    <testcase name="CellIndex" file="/work/main/test/common/grid_types_test.cpp" line="20" status="run" result="skipped" time="0" timestamp="2026-12-15T15:50:01.121" classname="GridTypes">
      <skipped message="/work/main/test/common/grid_types_test.cpp:22&#x0A;no scene library on this machine"><![CDATA[/work/main/test/common/grid_types_test.cpp:22
no scene library on this machine]]></skipped>
    </testcase>
  </testsuite>
</testsuites>
