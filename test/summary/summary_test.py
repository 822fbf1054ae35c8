#!/usr/bin/env python3
"""Tests scripts/test_summary.py on recorded result files (test/summary/).

pass/ is a whole clean run in the formats the tools write: catkin's results (a gtest, a rostest with its node's
rosunit file, a launch check) with the catkin build's ctest list, the sanitizer build's gtest and ctest JUnit
files with its ctest list, and the fuzz run's JUnit file. Each other directory holds only the files of one
case, laid over pass/:
  rostest_timeout      the node wrote passing results, then the rostest timed out (RLTestTimeoutException)
  notrun               ctest could not run a sanitizer test binary ("Unable to find executable")
  missing              the catkin build has a test whose result file is not there
  missing_placeholder  the same, with catkin's failing MISSING- placeholder (counted once)
  missing_fuzz         a fuzz target without a result
  failure              a gtest case that failed
  rostest_no_results   a rostest whose node wrote no results (rostest's AssertionError and its message)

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


class Summary(unittest.TestCase):
    def run_summary(self, case=None, extra=()):
        """Runs the summary on pass/ with case/ laid over it; returns (exit code, lines printed)."""
        with tempfile.TemporaryDirectory() as run:
            shutil.copytree(os.path.join(HERE, 'pass'), run, dirs_exist_ok=True)
            if case:
                shutil.copytree(os.path.join(HERE, case), run, dirs_exist_ok=True)
            command = [sys.executable, SUMMARY,
                       '--catkin', os.path.join(run, 'catkin'),
                       '--catkin-tests', os.path.join(run, 'catkin-tests.json'),
                       '--sanitize', os.path.join(run, 'sanitize'),
                       '--sanitize-tests', os.path.join(run, 'sanitize-tests.json'),
                       '--fuzz', os.path.join(run, 'fuzz'), '--fuzz-targets'] + FUZZ_TARGETS + list(extra)
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  universal_newlines=True, timeout=60)
        return done.returncode, done.stdout.strip().splitlines()

    def assert_fails(self, case, passed, failure_pattern, extra=()):
        code, lines = self.run_summary(case, extra)
        output = '\n'.join(lines)
        self.assertNotEqual(code, 0, output)
        self.assertTrue(lines, 'the summary printed nothing')
        self.assertEqual(lines[-1], '%d passed, 1 failed' % passed, output)
        failed = [line for line in lines if line.startswith('FAILED: ')]
        self.assertEqual(len(failed), 1, output)
        self.assertRegex(failed[0], failure_pattern)

    def test_normal_pass(self):
        code, lines = self.run_summary()
        self.assertEqual(code, 0, '\n'.join(lines))
        self.assertEqual(lines, ['%d passed, 0 failed' % PASSED])

    def test_rostest_timeout_after_passing_results(self):
        # The node's two passing cases count; the rostest case's time-out fails.
        self.assert_fails('rostest_timeout', PASSED, r'testsoak .*RLTestTimeoutException')

    def test_rostest_failure_says_why(self):
        # A log that shows only the summary (CI) still tells what rostest saw: its message, on one line.
        self.assert_fails('rostest_no_results', PASSED,
                          r'testsoak \(rostest-test_rostest_soak\.xml: failure AssertionError - test \[soak\] did '
                          r'not generate test results File ')

    def test_ctest_notrun(self):
        self.assert_fails('notrun', PASSED, r'\[asan\+ubsan\] pose_test: ctest could not run it '
                                            r'\(Unable to find executable\)')

    def test_missing_result_file(self):
        self.assert_fails('missing', PASSED, r'floor_features/gtest-calibration_test\.xml: missing')

    def test_catkin_placeholder_counts_once(self):
        self.assert_fails('missing_placeholder', PASSED, r'Results\.test_ran \(MISSING-gtest-calibration_test\.xml')

    def test_missing_fuzz_target(self):
        self.assert_fails('missing_fuzz', PASSED - 1, r'\[fuzz\] calibration_reader: no result')

    def test_normal_failure(self):
        self.assert_fails('failure', PASSED - 1, r'GridTypes\.ClassIds \(gtest-grid_types_test\.xml')

    def test_run_tests_verdict(self):
        self.assert_fails(None, PASSED, r'catkin run_tests exited 2', extra=['--run-tests-status', '2'])

    def test_last_line_format(self):
        # CI reads the last line.
        _, lines = self.run_summary('failure')
        self.assertRegex(lines[-1], r'^\d+ passed, \d+ failed(, \d+ skipped)?$')


if __name__ == '__main__':
    if any(arg.startswith('--gtest_output=xml:') for arg in sys.argv):
        import rosunit  # JUnit output where catkin expects it
        rosunit.unitrun('floor_features', 'summary_test', Summary)
    else:
        unittest.main()
