#!/usr/bin/env python3
"""Counts test cases in the JUnit XML files of a test run and prints 'N passed, N failed' (the last line).

The run knows which result files to expect, from the builds themselves:
- catkin: `ctest --show-only=json-v1` of the catkin build lists every gtest, rostest, launch check and
  Python test target (catkin registers each one with ctest); its command names the result file
  (the argument after catkin's run_tests.py). A file that is missing fails, unless catkin's own
  MISSING-<file> placeholder (a failing case) stands in for it.
- the sanitizer build: its ctest list names each test binary (`--gtest_output=xml:<name>.xml`).
- the fuzz run: one case per fuzz target (fuzz/*_fuzzer.cpp); a target without a case fails.

A rostest writes rostest-<file>.xml with one case per <test> node ("test<name>") and the node's own cases in
rosunit-<name>.xml. The node's cases count; the rostest case counts as failed whenever it carries an error
or a failure (a time-out, RLTestTimeoutException, after the node wrote passing results; a node that wrote
no results), and as a pass only when the node left no file of its own. A skipped or disabled case fails, and so
does an empty or unreadable result file, or one without any test case.

ctest's own verdict on each test (its JUnit file, `--output-junit`, and its console log, whose "The following tests
FAILED:" lines say how each failed) fails:
- a test ctest reports as failed while its result file passed (the process crashed or failed after writing it,
  e.g. at exit), by its ctest name and ctest's word for it (Failed, SEGFAULT, Subprocess aborted, ...);
- a test that ran into its ctest TIMEOUT, by name, whatever its result file says;
- a test ctest could not run or skipped, and a non-zero ctest status its tests do not explain (8 is "some test
  failed": a failed test must be there; anything else: ctest could not run the tests);
- a sanitizer report (ASan, LSan, UBSan's "runtime error:", TSan) anywhere in a test's output.
The rostests' ROS logs (rostest-*.log, written after --ros-log-since) fail each node that was killed by a signal:
"process has died [... exit code -N" while the test ran, a crash while roslaunch stopped it (a return value of -N
other than the signal roslaunch sent), or a node that did not stop on SIGINT (roslaunch escalated to SIGTERM), and
a sanitizer report in any of them.
The exit code is non-zero on any failure, and when nothing passed.
"""
import argparse
import glob
import json
import os
import re
import signal
import sys
import xml.etree.ElementTree as ET

RUN_TESTS_PY = 'run_tests.py'
GTEST_OUTPUT = '--gtest_output=xml:'
# How much of a failure's message the summary prints.
MESSAGE_CHARS = 400
# What the sanitizers print when they find something (UBSan: "file.cpp:12:5: runtime error: ...").
SANITIZER_REPORT = re.compile(r'ERROR: (?:AddressSanitizer|LeakSanitizer)|WARNING: ThreadSanitizer|runtime error: ')
# ctest's console log: the list after "The following tests FAILED:", one "<number> - <name> (<status>)" a line.
CTEST_FAILED_HEADER = 'The following tests FAILED:'
CTEST_LISTED = re.compile(r'^\s*\d+ - (\S+) \(([^()]*)\)\s*$')
CTEST_TIMEOUT = 'Timeout'
# What a shell or the C++ runtime prints when a process dies (catkin runs each test through a shell, so ctest sees an
# exit code, "Failed", where the process died from a signal).
PROCESS_DIED = re.compile(r'Segmentation fault|Aborted|core dumped|terminate called|Bus error|Illegal instruction|'
                          r'Floating point exception|^Killed')
# roslaunch's log: a process that died while the launch ran (a required one: "REQUIRED process [name] has died!",
# then the same words), one roslaunch stopped at the end, and one that did not stop on SIGINT.
NODE_DIED = re.compile(r'\[([^\]\s]+)\] (?:has died!\s*)?process has died \[pid \d+, exit code (-?\d+)')
NODE_STOPPED = re.compile(r'process\[([^\]\s]+)\]: (SIGINT|SIGTERM) killed with return value (-?\d+)')
NODE_ESCALATED = re.compile(r'\[([^\]\s]+)\] escalating to (SIGTERM|SIGKILL)')
ROSTEST_RESULTS = re.compile(r"'results_filename': '([^']+)'")


class Tally:
    def __init__(self):
        self.passed = self.failed = 0
        self.failures = []

    def fail(self, message):
        self.failed += 1
        self.failures.append(message)


def shorten(text):
    text = ' '.join(text.split())
    return text[:MESSAGE_CHARS] + '...' if len(text) > MESSAGE_CHARS else text


def signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return 'signal %d' % number


def parse(path, tally, prefix=''):
    """The XML root of a result file, or None (counted as a failure) when it cannot be read."""
    try:
        if os.path.getsize(path) == 0:
            tally.fail('%s%s: empty result file' % (prefix, os.path.basename(path)))
            return None
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as error:
        tally.fail('%s%s: unreadable result (%s)' % (prefix, os.path.basename(path), error))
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
            message = shorten(message)
            return ' '.join(part for part in (tag, kind, message and '- ' + message) if part)
    return None


def skipped(case):
    """Why a gtest case did not run (GTEST_SKIP: <skipped>; a DISABLED_ test: status notrun), else None."""
    element = case.find('skipped')
    if element is not None:
        message = shorten(element.get('message') or element.text or '')
        return 'skipped' + (' - ' + message if message else '')
    if case.get('status') == 'notrun':
        return 'not run (disabled)'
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
        what = problem(case) or skipped(case)
        if what:
            tally.fail('%s%s (%s: %s)' % (prefix, name, os.path.basename(path), what.strip()))
            failed += 1
        elif skip_case(case):
            continue
        else:
            tally.passed += 1
    return failed


def ctest_tests(path, tally, prefix):
    """The tests of a `ctest --show-only=json-v1` listing: [(name, command, properties)]."""
    try:
        with open(path) as f:
            return [(t.get('name', ''), t.get('command', []),
                     {p.get('name'): p.get('value') for p in t.get('properties', [])})
                    for t in json.load(f).get('tests', [])]
    except (OSError, ValueError) as error:
        tally.fail('%sno list of the expected tests (%s: %s)' % (prefix, path, error))
        return None


def ctest_log_statuses(paths):
    """{test name: ctest's word for its failure} from the "The following tests FAILED:" lists of ctest logs."""
    statuses = {}
    for path in paths or []:
        try:
            with open(path, errors='replace') as f:
                lines = f.read().splitlines()
        except OSError:
            continue
        listing = False
        for line in lines:
            if line.strip() == CTEST_FAILED_HEADER:
                listing = True
                continue
            match = CTEST_LISTED.match(line) if listing else None
            if match:
                statuses[match.group(1)] = match.group(2)
            else:
                listing = False
    return statuses


class CtestRun:
    """One ctest run: its JUnit file, its exit status and its console log."""

    def __init__(self, junit, status, logs):
        self.junit, self.status, self.logs = junit, status, logs


def check_ctest(runs, expected, failed_in_file, timeouts, tally, prefix):
    """ctest's verdict on the tests of `runs` against their result files.

    expected: {ctest name: result file}; failed_in_file: {result file: failed cases counted there} for the files
    that exist. Returns the names whose failure is counted here, so that the result-file checks leave them out.
    """
    counted = set()
    seen = set()
    all_read = True
    for run in runs:
        all_read = all_read and os.path.exists(run.junit)
        if not os.path.exists(run.junit):
            tally.fail(prefix + 'ctest wrote no results (%s; ctest exited %d)' % (os.path.basename(run.junit),
                                                                                  run.status))
            continue
        root = parse(run.junit, tally, prefix)
        if root is None:
            all_read = False
            continue
        statuses = ctest_log_statuses(run.logs)
        failed_tests = 0
        for case in root.iter('testcase'):
            name = case.get('name', '')
            seen.add(name)
            output = case.findtext('system-out') or ''
            report = next((line.strip() for line in output.splitlines() if SANITIZER_REPORT.search(line)), None)
            if report:
                tally.fail(prefix + '%s: a sanitizer report in its output: %s' % (name, shorten(report)))
                counted.add(name)
            status = case.get('status')
            if status in ('notrun', 'disabled'):
                failed_tests += 1  # ctest counts a test it could not run as failed (a skipped one not)
                reason = case.find('skipped')
                reason = reason.get('message', '') if reason is not None else ''
                tally.fail(prefix + '%s: ctest could not run it (%s)' % (name, reason or status))
                counted.add(name)
                continue
            if status != 'fail':
                continue
            failed_tests += 1
            word = statuses.get(name, 'Failed')
            path = expected.get(name)
            if word == CTEST_TIMEOUT:
                limit = timeouts.get(name)
                tally.fail(prefix + '%s: timed out after %.0f s (ctest TIMEOUT%s)' % (
                    name, float(case.get('time') or 0), ' %g s' % float(limit) if limit else ''))
                counted.add(name)
            elif name in counted:
                continue  # its sanitizer report says why
            elif path is None or (path in failed_in_file and not failed_in_file[path]):
                died = next((line.strip() for line in output.splitlines() if PROCESS_DIED.search(line)), None)
                tally.fail(prefix + '%s: ctest says %s, but its results%s passed: the test process failed outside '
                           'its test cases (a crash or an error at exit)%s' % (
                               name, word, ' (%s)' % os.path.basename(path) if path else '',
                               '; its output: ' + shorten(died) if died else ''))
                counted.add(name)
            # else: its result file is missing or failed, which is counted there
        if run.status == 8 and not failed_tests:
            tally.fail(prefix + 'ctest exited 8 (a test failed), but %s shows no failed test'
                       % os.path.basename(run.junit))
        elif run.status not in (0, 8):
            tally.fail(prefix + 'ctest exited %d (it could not run the tests)' % run.status)
    for name in sorted(set(expected) - seen):
        if runs and all_read:
            tally.fail(prefix + '%s: not run by ctest' % name)
            counted.add(name)
    return counted


def catkin_expected(tests, results, tally):
    """{ctest name: result file} of catkin's tests, as paths under the results directory."""
    expected = {}
    for name, command, _ in tests:
        names = [os.path.basename(c) for c in command]
        if RUN_TESTS_PY in names and names.index(RUN_TESTS_PY) + 1 < len(command):
            # CATKIN_TEST_RESULTS_DIR/<package>/<file>
            file_path = command[names.index(RUN_TESTS_PY) + 1]
            expected[name] = os.path.join(results, os.path.basename(os.path.dirname(file_path)),
                                          os.path.basename(file_path))
        else:
            tally.fail('catkin test %s: its result file is not in its command (%s)' % (name, ' '.join(command)))
    return expected


def ctest_runs(pairs, logs):
    return [CtestRun(junit, int(status), logs) for junit, status in pairs or []]


def summarize_catkin(args, tally):
    files = sorted(glob.glob(os.path.join(args.catkin, '**', '*.xml'), recursive=True))
    tests = ctest_tests(args.catkin_tests, tally, '')
    expected = {}
    timeouts = {}
    if tests is not None:
        if not tests:
            tally.fail('the catkin build lists no tests (%s)' % args.catkin_tests)
        expected = catkin_expected(tests, args.catkin, tally)
        timeouts = {name: properties.get('TIMEOUT') for name, _, properties in tests}
    rosunit_names = {os.path.basename(p)[len('rosunit-'):-len('.xml')] for p in files
                     if os.path.basename(p).startswith('rosunit-')}

    def reported_by_rosunit(case):
        name = case.get('name', '')
        return name.startswith('test') and name[len('test'):] in rosunit_names

    failed_in_file = {}
    for path in files:
        rostest_summary = os.path.basename(path).startswith('rostest-')
        failed_in_file[path] = count_gtest_file(
            path, tally, skip_case=reported_by_rosunit if rostest_summary else (lambda case: False))
    runs = ctest_runs(args.catkin_ctest, args.catkin_log)
    counted = check_ctest(runs, expected, failed_in_file, timeouts, tally, '')
    for name, path in sorted(expected.items()):
        missing = os.path.join(os.path.dirname(path), 'MISSING-' + os.path.basename(path))
        # catkin's placeholder is a failing case, counted with the other files.
        if name not in counted and not os.path.exists(path) and not os.path.exists(missing):
            tally.fail('%s: missing (the test did not run)' % os.path.relpath(path, args.catkin))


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
    for name, command, _ in tests:
        outputs = [c[len(GTEST_OUTPUT):] for c in command if c.startswith(GTEST_OUTPUT)]
        # ctest leaves out the command of a test whose executable does not exist; the name is the binary's.
        expected[name] = os.path.join(args.sanitize, os.path.basename(outputs[0]) if outputs else name + '.xml')
    timeouts = {name: properties.get('TIMEOUT') for name, _, properties in tests}
    gtest_files = sorted(set(glob.glob(os.path.join(args.sanitize, '*.xml'))) - {ctest_file})
    failed_in_file = {path: count_gtest_file(path, tally, prefix) for path in gtest_files}
    runs = [CtestRun(ctest_file, args.sanitize_status, args.sanitize_log)]
    counted = check_ctest(runs, expected, failed_in_file, timeouts, tally, prefix)
    for name, path in sorted(expected.items()):
        if name not in counted and not os.path.exists(path):
            tally.fail(prefix + '%s: wrote no results (%s)' % (name, os.path.basename(path)))


def summarize_ros_logs(args, tally):
    """Nodes killed by a signal, and sanitizer reports, in the ROS logs written during the run."""
    since = os.path.getmtime(args.ros_log_since) if args.ros_log_since else None
    for path in sorted(glob.glob(os.path.join(args.ros_log, '**', '*.log'), recursive=True)):
        if since is not None and os.path.getmtime(path) < since:
            continue
        try:
            with open(path, errors='replace') as f:
                text = f.read()
        except OSError:
            continue
        where = os.path.relpath(path, args.ros_log)
        results = ROSTEST_RESULTS.search(text)
        if results:
            where = 'rostest %s (%s)' % (os.path.splitext(results.group(1))[0], where)
        nodes = set()
        for match in NODE_DIED.finditer(text):
            code = int(match.group(2))
            if code < 0 and match.group(1) not in nodes:
                nodes.add(match.group(1))
                tally.fail('%s: node %s was killed by %s (exit code %d) during the test' % (
                    where, match.group(1), signal_name(-code), code))
        for match in NODE_STOPPED.finditer(text):
            code, sent = int(match.group(3)), getattr(signal, match.group(2))
            if code < 0 and -code != sent and match.group(1) not in nodes:
                nodes.add(match.group(1))
                tally.fail('%s: node %s was killed by %s (return value %d) while roslaunch stopped it with %s' % (
                    where, match.group(1), signal_name(-code), code, match.group(2)))
        for match in NODE_ESCALATED.finditer(text):
            if match.group(1) not in nodes:
                nodes.add(match.group(1))
                tally.fail('%s: node %s did not stop on SIGINT: roslaunch escalated to %s' % (
                    where, match.group(1), match.group(2)))
        report = next((line.strip() for line in text.splitlines() if SANITIZER_REPORT.search(line)), None)
        if report:
            tally.fail('%s: a sanitizer report: %s' % (where, shorten(report)))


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
    parser.add_argument('--catkin-ctest', nargs=2, action='append', metavar=('JUNIT', 'STATUS'),
                        help="a ctest run of the catkin build: its --output-junit file and its exit status")
    parser.add_argument('--catkin-log', nargs='*', help="the catkin ctest runs' console output")
    parser.add_argument('--sanitize', required=True, help='results of the sanitizer build (and ctest-junit.xml)')
    parser.add_argument('--sanitize-tests', required=True, help='`ctest --show-only=json-v1` of the sanitizer build')
    parser.add_argument('--sanitize-built', type=int, default=1)
    parser.add_argument('--sanitize-status', type=int, default=0, help="the sanitizer ctest run's exit status")
    parser.add_argument('--sanitize-log', nargs='*', help="the sanitizer ctest run's console output")
    parser.add_argument('--ros-log', help='ROS_LOG_DIR of the rostests')
    parser.add_argument('--ros-log-since', help='only the ROS logs written after this file')
    parser.add_argument('--fuzz', help='JUnit results of scripts/fuzz.sh (one case per fuzz target)')
    parser.add_argument('--fuzz-targets', nargs='*', help='the fuzz targets that must have a result')
    args = parser.parse_args()

    tally = Tally()
    summarize_catkin(args, tally)
    summarize_sanitize(args, tally)
    if args.ros_log:
        summarize_ros_logs(args, tally)
    if args.fuzz:
        summarize_fuzz(args, tally)

    for name in tally.failures:
        print('FAILED: %s' % name)
    print('%d passed, %d failed' % (tally.passed, tally.failed))
    return 0 if tally.failed == 0 and tally.passed > 0 else 1


if __name__ == '__main__':
    sys.exit(main())
