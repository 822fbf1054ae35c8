<?xml version="1.0" encoding="UTF-8"?>
<testsuite tests="1" failures="1" time="1" errors="0" name="gtest-calibration_test.xml">
  <testcase name="test_ran" status="run" time="1" classname="Results">
    <failure message="Unable to find test results for gtest-calibration_test.xml, test did not run.\nExpected results in /work/main/build/catkin/test_results/floor_features/gtest-calibration_test.xml" type=""/>
  </testcase>
</testsuite>
