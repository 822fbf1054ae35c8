#!/usr/bin/env python3
"""Tests scripts/test_summary.py on recorded result files (test/summary/).

pass/ is a whole clean run in the formats the tools write: catkin's results (a gtest, a rostest with its node's
rosunit file, a launch check) with the catkin build's ctest list, ctest's JUnit files of the two catkin ctest runs
(--output-junit) and their console log (run_tests.log), the rostest's ROS logs (ros_log/, roslaunch stopping the
nodes at the end), the sanitizer build's gtest and ctest JUnit files with its ctest list and log, and the fuzz run's
JUnit file. Each other directory holds only the files of one case, laid over pass/ (REMOVED lists the files of
pass/ the case does not have), and each case fails once:
  failure               a gtest case that failed (ctest: Failed)
  crash_at_exit         ctest says Failed, the gtest's result file passed: it crashed after writing it (catkin's
                        run_tests.py runs it through a shell, which says "Segmentation fault")
  timeout               a gtest that hung after writing passing results, stopped by its ctest TIMEOUT
  rostest_ctest_timeout a rostest stopped by its ctest TIMEOUT: no rostest-*.xml, the node's passing cases
  rostest_timeout       the node wrote passing results, then the rostest timed out (RLTestTimeoutException)
  rostest_no_results    a rostest whose node wrote no results (rostest's AssertionError and its message)
  crashed_node          a node killed by SIGSEGV while the rostest ran (roslaunch: "process has died")
  crashed_required_node a required node killed by SIGABRT (roslaunch: "REQUIRED process [...] has died!")
  crash_at_shutdown     a node that aborted when roslaunch stopped it with SIGINT
  hang_at_shutdown      a node that did not stop on SIGINT (roslaunch escalated to SIGTERM)
  sanitizer_report      UBSan's "runtime error:" in the output of a sanitizer test that passed
  asan_abort            an ASan report that aborted a sanitizer test before it wrote results
  gtest_skipped         a GTEST_SKIP case
  rostest_disabled      a DISABLED_ case in a rostest node's results
  empty_result          an empty gtest result file
  unparsable_result     a gtest result file cut short
  notrun                ctest could not run a sanitizer test binary ("Unable to find executable")
  missing               the catkin build has a test whose result file is not there
  missing_placeholder   the same, with catkin's failing MISSING- placeholder (counted once)
  missing_fuzz          a fuzz target without a result
and ctest's status, on pass/: 8 ("a test failed") with no failed test, and 2 (ctest could not run the tests).

Run by catkin's run_tests (pyunit-summary_test.xml, counted by the summary), or by hand:
  python3 test/summary/summary_test.py [-v]
FLOOR_FEATURES_SUMMARY=<script> runs the tests against another copy of the summary script.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SUMMARY = os.environ.get('FLOOR_FEATURES_SUMMARY', os.path.join(ROOT, 'scripts', 'test_summary.py'))
FUZZ_TARGETS = ['pcd_reader', 'calibration_reader']
# pass/: catkin 2 gtest + 2 rosunit + 1 launch check, sanitizer 2 + 1, fuzz 2.
PASSED = 10
# ctest's exit status when a test failed.
CTEST_FAILED = 8


class Summary(unittest.TestCase):
    def run_summary(self, case=None, unit=0, rostest=0, sanitize=0, extra=()):
        """Runs the summary on pass/ with case/ laid over it and the ctest runs' exit statuses (the catkin unit
        tests', the rostests', the sanitizer build's); returns (exit code, lines printed)."""
        with tempfile.TemporaryDirectory() as run:
            shutil.copytree(os.path.join(HERE, 'pass'), run, dirs_exist_ok=True)
            if case:
                shutil.copytree(os.path.join(HERE, case), run, dirs_exist_ok=True,
                                ignore=shutil.ignore_patterns('REMOVED'))
                removed = os.path.join(HERE, case, 'REMOVED')
                if os.path.exists(removed):
                    with open(removed) as f:
                        for name in f.read().split():
                            os.remove(os.path.join(run, name))
            command = [sys.executable, SUMMARY,
                       '--catkin', os.path.join(run, 'catkin'),
                       '--catkin-tests', os.path.join(run, 'catkin-tests.json'),
                       '--catkin-ctest', os.path.join(run, 'catkin-ctest-unit.xml'), str(unit),
                       '--catkin-ctest', os.path.join(run, 'catkin-ctest-rostest.xml'), str(rostest),
                       '--catkin-log', os.path.join(run, 'run_tests.log'),
                       '--sanitize', os.path.join(run, 'sanitize'),
                       '--sanitize-tests', os.path.join(run, 'sanitize-tests.json'),
                       '--sanitize-status', str(sanitize),
                       '--sanitize-log', os.path.join(run, 'sanitize-tests.log'),
                       '--ros-log', os.path.join(run, 'ros_log'),
                       '--fuzz', os.path.join(run, 'fuzz'), '--fuzz-targets'] + FUZZ_TARGETS + list(extra)
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  universal_newlines=True, timeout=60)
        return done.returncode, done.stdout.strip().splitlines()

    def assert_fails(self, case, passed, failure_pattern, **statuses):
        code, lines = self.run_summary(case, **statuses)
        output = '\n'.join(lines)
        self.assertNotEqual(code, 0, output)
        self.assertTrue(lines, 'the summary printed nothing')
        self.assertEqual(lines[-1], '%d passed, 1 failed' % passed, output)
        failed = [line for line in lines if line.startswith('FAILED: ')]
        self.assertEqual(len(failed), 1, output)
        self.assertRegex(failed[0], failure_pattern)

    def test_normal_pass(self):
        # The ROS log's clean teardown (roslaunch stops every node with SIGINT, return value 0) passes.
        code, lines = self.run_summary()
        self.assertEqual(code, 0, '\n'.join(lines))
        self.assertEqual(lines, ['%d passed, 0 failed' % PASSED])

    def test_normal_failure(self):
        # ctest's Failed is the failing case's: counted once, by the case.
        self.assert_fails('failure', PASSED - 1, r'GridTypes\.ClassIds \(gtest-grid_types_test\.xml',
                          unit=CTEST_FAILED)

    def test_crash_after_passing_results(self):
        self.assert_fails('crash_at_exit', PASSED,
                          r'^FAILED: _ctest_floor_features_gtest_grid_types_test: ctest says Failed, but its '
                          r'results \(gtest-grid_types_test\.xml\) passed: the test process failed outside its test '
                          r'cases \(a crash or an error at exit\); its output: Segmentation fault$', unit=CTEST_FAILED)

    def test_ctest_timeout_after_passing_results(self):
        self.assert_fails('timeout', PASSED,
                          r'^FAILED: _ctest_floor_features_gtest_grid_types_test: timed out after 60 s '
                          r'\(ctest TIMEOUT 60 s\)$', unit=CTEST_FAILED)

    def test_rostest_ctest_timeout_without_results(self):
        # One failure, the time-out: the rostest-*.xml that rostest never wrote is not counted again.
        self.assert_fails('rostest_ctest_timeout', PASSED,
                          r'^FAILED: _ctest_floor_features_rostest_test_rostest_soak\.test: timed out after 240 s '
                          r'\(ctest TIMEOUT 240 s\)$', rostest=CTEST_FAILED)

    def test_rostest_timeout_after_passing_results(self):
        # The node's two passing cases count; the rostest case's time-out fails.
        self.assert_fails('rostest_timeout', PASSED, r'testsoak .*RLTestTimeoutException', rostest=CTEST_FAILED)

    def test_rostest_failure_says_why(self):
        # A log that shows only the summary (CI) still tells what rostest saw: its message, on one line.
        self.assert_fails('rostest_no_results', PASSED,
                          r'testsoak \(rostest-test_rostest_soak\.xml: failure AssertionError - test \[soak\] did '
                          r'not generate test results File ', rostest=CTEST_FAILED)

    def test_ctest_failed_status_without_a_failed_test(self):
        self.assert_fails(None, PASSED, r'^FAILED: ctest exited 8 \(a test failed\), but catkin-ctest-unit\.xml '
                                        r'shows no failed test$', unit=CTEST_FAILED)

    def test_ctest_could_not_run(self):
        self.assert_fails(None, PASSED, r'^FAILED: ctest exited 2 \(it could not run the tests\)$', rostest=2)

    def test_sanitizer_status_without_a_failed_test(self):
        self.assert_fails(None, PASSED, r'^FAILED: \[asan\+ubsan\] ctest exited 8', sanitize=CTEST_FAILED)

    def test_node_killed_by_a_signal(self):
        self.assert_fails('crashed_node', PASSED,
                          r'^FAILED: rostest test_rostest_soak \(rostest-vm-10133\.log\): node camera/manager-1 was '
                          r'killed by SIGSEGV \(exit code -11\) during the test$')

    def test_required_node_killed_by_a_signal(self):
        self.assert_fails('crashed_required_node', PASSED,
                          r'^FAILED: rostest test_rostest_soak \(rostest-vm-10133\.log\): node camera/manager-1 was '
                          r'killed by SIGABRT \(exit code -6\) during the test$')

    def test_node_crashed_when_stopped(self):
        self.assert_fails('crash_at_shutdown', PASSED,
                          r'^FAILED: rostest test_rostest_soak \(rostest-vm-10133\.log\): node camera/manager-1 was '
                          r'killed by SIGABRT \(return value -6\) while roslaunch stopped it with SIGINT$')

    def test_node_hung_when_stopped(self):
        self.assert_fails('hang_at_shutdown', PASSED,
                          r'^FAILED: rostest test_rostest_soak \(rostest-vm-10133\.log\): node camera/manager-1 did '
                          r'not stop on SIGINT: roslaunch escalated to SIGTERM$')

    def test_sanitizer_report_in_a_passing_test(self):
        self.assert_fails('sanitizer_report', PASSED,
                          r'^FAILED: \[asan\+ubsan\] io_test: a sanitizer report in its output: /work/main/src/io/'
                          r'pcd_reader\.cpp:88:21: runtime error: signed integer overflow')

    def test_sanitizer_abort_counted_once(self):
        # The report says why; the missing gtest file and ctest's "Subprocess aborted" are not counted again.
        self.assert_fails('asan_abort', PASSED - 1,
                          r'^FAILED: \[asan\+ubsan\] io_test: a sanitizer report in its output: ==4242==ERROR: '
                          r'AddressSanitizer: heap-buffer-overflow', sanitize=CTEST_FAILED)

    def test_skipped_gtest_fails(self):
        self.assert_fails('gtest_skipped', PASSED - 1,
                          r'^FAILED: GridTypes\.CellIndex \(gtest-grid_types_test\.xml: skipped - /work/main/test/'
                          r'common/grid_types_test\.cpp:22 no scene library on this machine\)$')

    def test_disabled_rostest_case_fails(self):
        self.assert_fails('rostest_disabled', PASSED,
                          r'^FAILED: Soak\.DISABLED_ThreeHours \(rosunit-soak\.xml: not run \(disabled\)\)$')

    def test_empty_result_file(self):
        self.assert_fails('empty_result', PASSED - 2, r'^FAILED: gtest-grid_types_test\.xml: empty result file$')

    def test_unparsable_result_file(self):
        self.assert_fails('unparsable_result', PASSED - 2,
                          r'^FAILED: gtest-grid_types_test\.xml: unreadable result \(.*line 5')

    def test_ctest_notrun(self):
        self.assert_fails('notrun', PASSED, r'\[asan\+ubsan\] pose_test: ctest could not run it '
                                            r'\(Unable to find executable\)', sanitize=CTEST_FAILED)

    def test_missing_result_file(self):
        self.assert_fails('missing', PASSED, r'floor_features/gtest-calibration_test\.xml: missing', unit=CTEST_FAILED)

    def test_catkin_placeholder_counts_once(self):
        self.assert_fails('missing_placeholder', PASSED, r'Results\.test_ran \(MISSING-gtest-calibration_test\.xml',
                          unit=CTEST_FAILED)

    def test_missing_fuzz_target(self):
        self.assert_fails('missing_fuzz', PASSED - 1, r'\[fuzz\] calibration_reader: no result')

    def test_last_line_format(self):
        # CI reads the last line.
        _, lines = self.run_summary('failure', unit=CTEST_FAILED)
        self.assertRegex(lines[-1], r'^\d+ passed, \d+ failed$')


if __name__ == '__main__':
    if any(arg.startswith('--gtest_output=xml:') for arg in sys.argv):
        import rosunit  # JUnit output where catkin expects it
        rosunit.unitrun('floor_features', 'summary_test', Summary)
    else:
        unittest.main()
