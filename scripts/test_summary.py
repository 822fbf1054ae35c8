#!/usr/bin/env python3
"""Counts test cases in the JUnit XML files of a test run and prints 'N passed, N failed' (the last line).

The run knows which result files to expect, from the builds themselves:
- catkin: `ctest --show-only=json-v1` of the catkin build lists every gtest, rostest, launch check and
  Python test target (catkin registers each one with ctest); its command names the result file
  (the argument after catkin's run_tests.py). A file that is missing fails, unless catkin's own
  MISSING-<file> placeholder (a failing case) stands in for it.
- the sanitizer build: its ctest list names each test binary (`--gtest_output=xml:<name>.xml`); ctest's own
  JUnit file tells a binary that crashed (an ASan report aborts it) or could not run (status "notrun",
  "Unable to find executable") from one that ran clean. Either fails, and so does a missing gtest file.
- the fuzz run: one case per fuzz target (fuzz/*_fuzzer.cpp); a target without a case fails.

A rostest writes rostest-<file>.xml with one case per <test> node ("test<name>") and the node's own cases in
rosunit-<name>.xml. The node's cases count; the rostest case counts as failed whenever it carries an error
or a failure (a time-out, RLTestTimeoutException, after the node wrote passing results; a node that wrote
no results), and as a pass only when the node left no file of its own. A file without any test case fails.
The exit code is non-zero on any failure, and when nothing passed.
"""
import argparse
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

RUN_TESTS_PY = 'run_tests.py'
GTEST_OUTPUT = '--gtest_output=xml:'
# How much of a failure's message the summary prints.
MESSAGE_CHARS = 400


class Tally:
    def __init__(self):
        self.passed = self.failed = self.skipped = 0
        self.failures = []

    def fail(self, message):
        self.failed += 1
        self.failures.append(message)


def parse(path, tally, prefix=''):
    """The XML root of a result file, or None (counted as a failure) when it cannot be read."""
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as error:
        tally.fail('%s%s: unreadable result (%s)' % (prefix, path, error))
        return None


def problem(case):
    """'failure'/'error' and its message when a test case failed, else None."""
    for tag in ('failure', 'error'):
        element = case.find(tag)
        if element is not None:
            kind = element.get('type') or ''
            # What went wrong, for a log that shows only the summary (CI): the message, else the element's text
            # (rostest puts its own there, e.g. "test [x] did not generate test results").
            message = (element.get('message') or element.text or '').strip()
            if message == kind:
                message = ''
            message = ' '.join(message.split())
            if len(message) > MESSAGE_CHARS:
                message = message[:MESSAGE_CHARS] + '...'
            return ' '.join(part for part in (tag, kind, message and '- ' + message) if part)
    return None


def count_gtest_file(path, tally, prefix='', skip_case=lambda case: False):
    """Counts the cases of a gtest/rosunit/catkin result file; returns how many failed."""
    root = parse(path, tally, prefix)
    if root is None:
        return 1
    cases = list(root.iter('testcase'))
    if not cases:
        tally.fail('%s%s: no test case in the result' % (prefix, os.path.basename(path)))
        return 1
    failed = 0
    for case in cases:
        name = '%s.%s' % (case.get('classname', ''), case.get('name', ''))
        what = problem(case)
        if what:
            tally.fail('%s%s (%s: %s)' % (prefix, name, os.path.basename(path), what.strip()))
            failed += 1
        elif skip_case(case):
            continue
        elif case.find('skipped') is not None or case.get('status') == 'notrun':
            # gtest: a DISABLED_ test (notrun) or GTEST_SKIP (skipped).
            tally.skipped += 1
        else:
            tally.passed += 1
    return failed


def ctest_tests(path, tally, prefix):
    """The tests of a `ctest --show-only=json-v1` listing: [(name, command)]."""
    try:
        with open(path) as f:
            return [(t.get('name', ''), t.get('command', [])) for t in json.load(f).get('tests', [])]
    except (OSError, ValueError) as error:
        tally.fail('%sno list of the expected tests (%s: %s)' % (prefix, path, error))
        return None


def catkin_expected(tests, results, tally):
    """The result files catkin's tests write, as paths under the results directory."""
    expected = []
    for name, command in tests:
        if RUN_TESTS_PY in [os.path.basename(c) for c in command]:
            index = [os.path.basename(c) for c in command].index(RUN_TESTS_PY)
            if index + 1 < len(command):
                # CATKIN_TEST_RESULTS_DIR/<package>/<file>
                file_path = command[index + 1]
                expected.append(os.path.join(results, os.path.basename(os.path.dirname(file_path)),
                                             os.path.basename(file_path)))
                continue
        tally.fail('catkin test %s: its result file is not in its command (%s)' % (name, ' '.join(command)))
    return expected


def summarize_catkin(args, tally):
    files = sorted(glob.glob(os.path.join(args.catkin, '**', '*.xml'), recursive=True))
    tests = ctest_tests(args.catkin_tests, tally, '')
    if tests is not None:
        if not tests:
            tally.fail('the catkin build lists no tests (%s)' % args.catkin_tests)
        for path in catkin_expected(tests, args.catkin, tally):
            missing = os.path.join(os.path.dirname(path), 'MISSING-' + os.path.basename(path))
            # catkin's placeholder is a failing case, counted below with the other files.
            if not os.path.exists(path) and not os.path.exists(missing):
                tally.fail('%s: missing (the test did not run)' % os.path.relpath(path, args.catkin))
    rosunit_names = {os.path.basename(p)[len('rosunit-'):-len('.xml')] for p in files
                     if os.path.basename(p).startswith('rosunit-')}

    def reported_by_rosunit(case):
        name = case.get('name', '')
        return name.startswith('test') and name[len('test'):] in rosunit_names

    for path in files:
        rostest_summary = os.path.basename(path).startswith('rostest-')
        count_gtest_file(path, tally, skip_case=reported_by_rosunit if rostest_summary else (lambda case: False))
    if args.run_tests_status:
        tally.fail('catkin run_tests exited %d' % args.run_tests_status)


def summarize_sanitize(args, tally):
    prefix = '[asan+ubsan] '
    if not args.sanitize_built:
        tally.fail(prefix + 'the sanitizer build failed')
        return
    ctest_file = os.path.join(args.sanitize, 'ctest-junit.xml')
    tests = ctest_tests(args.sanitize_tests, tally, prefix) or []
    if not tests:
        tally.fail(prefix + 'the sanitizer build lists no tests (%s)' % args.sanitize_tests)
    expected = {}
    for name, command in tests:
        outputs = [c[len(GTEST_OUTPUT):] for c in command if c.startswith(GTEST_OUTPUT)]
        # ctest leaves out the command of a test whose executable does not exist; the name is the binary's.
        expected[name] = os.path.join(args.sanitize, os.path.basename(outputs[0]) if outputs else name + '.xml')
    ctest_cases = {}
    if os.path.exists(ctest_file):
        root = parse(ctest_file, tally, prefix)
        if root is not None:
            ctest_cases = {case.get('name', ''): case for case in root.iter('testcase')}
    else:
        tally.fail(prefix + 'ctest wrote no results')
    gtest_files = sorted(set(glob.glob(os.path.join(args.sanitize, '*.xml'))) - {ctest_file})
    for name in sorted(set(expected) | {os.path.splitext(os.path.basename(p))[0] for p in gtest_files}):
        path = expected.get(name, os.path.join(args.sanitize, name + '.xml'))
        failed_cases = count_gtest_file(path, tally, prefix) if os.path.exists(path) else 0
        case = ctest_cases.get(name)
        if not ctest_cases:
            continue  # already failed: no ctest results at all
        if case is None:
            tally.fail(prefix + '%s: not run by ctest' % name)
        elif case.get('status') == 'notrun':
            skipped = case.find('skipped')
            reason = skipped.get('message', '') if skipped is not None else ''
            tally.fail(prefix + '%s: ctest could not run it (%s)' % (name, reason or 'notrun'))
        elif not os.path.exists(path):
            tally.fail(prefix + '%s: wrote no results (%s)' % (name, os.path.basename(path)))
        elif (problem(case) or case.get('status') == 'fail') and not failed_cases:
            # A binary that exited non-zero without a failing test case crashed or leaked.
            tally.fail(prefix + '%s exited with an error (sanitizer report or crash)' % name)


def summarize_fuzz(args, tally):
    prefix = '[fuzz] '
    files = sorted(glob.glob(os.path.join(args.fuzz, '*.xml')))
    if not files:
        tally.fail(prefix + 'no results in %s' % args.fuzz)
    seen = set()
    for path in files:
        count_gtest_file(path, tally, prefix)
        root = parse(path, Tally())
        if root is not None:
            seen |= {case.get('name', '') for case in root.iter('testcase')}
    for target in args.fuzz_targets or []:
        if target not in seen:
            tally.fail(prefix + '%s: no result (not fuzzed)' % target)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--catkin', required=True, help='catkin test results (build/catkin/test_results)')
    parser.add_argument('--catkin-tests', required=True, help='`ctest --show-only=json-v1` of the catkin build')
    parser.add_argument('--run-tests-status', type=int, default=0, help="exit status of catkin's run_tests")
    parser.add_argument('--sanitize', required=True, help='results of the sanitizer build')
    parser.add_argument('--sanitize-tests', required=True, help='`ctest --show-only=json-v1` of the sanitizer build')
    parser.add_argument('--sanitize-built', type=int, default=1)
    parser.add_argument('--fuzz', help='JUnit results of scripts/fuzz.sh (one case per fuzz target)')
    parser.add_argument('--fuzz-targets', nargs='*', help='the fuzz targets that must have a result')
    args = parser.parse_args()

    tally = Tally()
    summarize_catkin(args, tally)
    summarize_sanitize(args, tally)
    if args.fuzz:
        summarize_fuzz(args, tally)

    for name in tally.failures:
        print('FAILED: %s' % name)
    line = '%d passed, %d failed' % (tally.passed, tally.failed)
    if tally.skipped:
        line += ', %d skipped' % tally.skipped
    print(line)
    return 0 if tally.failed == 0 and tally.passed > 0 else 1


if __name__ == '__main__':
    sys.exit(main())
