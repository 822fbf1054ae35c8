<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="fuzz" tests="2">
  <testcase classname="fuzz" name="pcd_reader" time="15"><system-out><![CDATA[Done 21342 runs in 15 second(s)]]></system-out></testcase>
  <testcase classname="fuzz" name="calibration_reader" time="15"><system-out><![CDATA[Done 40211 runs in 15 second(s)]]></system-out></testcase>
</testsuite>
