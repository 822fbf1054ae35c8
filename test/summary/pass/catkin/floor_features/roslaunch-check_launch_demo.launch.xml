<testsuite errors="0" failures="0" name="roslaunch-check_launch_demo.launch" tests="1" time="1"><testcase classname="Results" name="test_ran" status="run" time="1" /></testsuite>
