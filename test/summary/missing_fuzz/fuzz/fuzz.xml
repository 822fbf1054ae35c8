<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="fuzz" tests="1">
  <testcase classname="fuzz" name="pcd_reader" time="15"><system-out><![CDATA[Done 21342 runs in 15 second(s)]]></system-out></testcase>
</testsuite>
