<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="68.392"><testcase classname="rostest.runner.RosTest" name="testsoak" time="68.3909" /><system-out>&lt;![CDATA[
[ROSTEST]Running test [soak]
[ROSTEST]running test soak
]]&gt;</system-out><system-err>&lt;![CDATA[]]&gt;</system-err></testsuite>
