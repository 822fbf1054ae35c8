<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="1" name="unittest.suite.TestSuite" tests="1" time="95.3"><testcase classname="rostest.runner.RosTest" name="testsoak" time="94.8"><failure type="AssertionError">test [soak] did not generate test results
  File "/usr/lib/python3.11/unittest/case.py", line 579, in _callTestMethod
    if method() is not None:
  File "/usr/lib/python3/dist-packages/rostest/runner.py", line 168, in fn
    self.fail(errorMsg)
</failure></testcase><system-out>&lt;![CDATA[
[ROSTEST]Running test [soak]
]]&gt;</system-out><system-err>&lt;![CDATA[
]]&gt;</system-err></testsuite>
