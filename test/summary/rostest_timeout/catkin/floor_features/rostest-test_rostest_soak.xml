<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="1" failures="0" name="unittest.suite.TestSuite" tests="1" time="242.118"><testcase classname="rostest.runner.RosTest" name="testsoak" time="240.1021"><error type="RLTestTimeoutException">max time [240.0s] allotted for test [soak] of type [floor_features/rostest_soak]
  File "/usr/lib/python3.11/unittest/case.py", line 579, in _callTestMethod
    if method() is not None:
  File "/usr/lib/python3/dist-packages/rostest/runner.py", line 148, in fn
    self.test_parent.run_test(test)
  File "/usr/lib/python3/dist-packages/rostest/rostest_parent.py", line 132, in run_test
    return self.runner.run_test(test)
  File "/usr/lib/python3/dist-packages/roslaunch/launch.py", line 701, in run_test
    raise RLTestTimeoutException(
</error></testcase><system-out>&lt;![CDATA[
[ROSTEST]Running test [soak]
[ROSTEST]running test soak
]]&gt;</system-out><system-err>&lt;![CDATA[[ROSTEST]test [soak] timed out
]]&gt;</system-err></testsuite>
