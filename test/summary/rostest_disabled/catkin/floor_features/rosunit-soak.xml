<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="3" failures="0" disabled="1" errors="0" time="61.162" timestamp="2026-12-15T15:55:59.813" name="AllTests">
  <testsuite name="Soak" tests="3" failures="0" disabled="1" skipped="0" errors="0" time="61.162" timestamp="2026-12-15T15:55:59.813">
    <testcase name="RateAndLatency" file="/work/main/test/rostest/soak.cpp" line="40" status="run" result="completed" time="60.1" timestamp="2026-12-15T15:55:59.813" classname="Soak" />
    <testcase name="MemoryBounded" file="/work/main/test/rostest/soak.cpp" line="90" status="run" result="completed" time="1.062" timestamp="2026-12-15T15:56:59.913" classname="Soak" />
    <testcase name="DISABLED_ThreeHours" file="/work/main/test/rostest/soak.cpp" line="120" status="notrun" result="suppressed" time="0" timestamp="2026-12-15T15:57:01.000" classname="Soak" />
  </testsuite>
</testsuites>
