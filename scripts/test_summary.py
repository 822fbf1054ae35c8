#!/usr/bin/env python3
"""Counts test cases in the JUnit XML files of a test run and prints 'N passed, N failed'.

catkin writes one file per gtest/rostest/launch check (and a failing one for a test that wrote none);
the sanitizer build writes one gtest file per binary plus ctest's own JUnit file, which tells a binary that
crashed (an ASan report aborts it) from one that ran clean.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def count_cases(path, skip_case=lambda case: False):
    passed, failed, skipped, failures = 0, 0, 0, []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        return 0, 1, 0, ['%s: unreadable result (%s)' % (path, error)]
    for case in root.iter('testcase'):
        if skip_case(case):
            continue
        name = '%s.%s' % (case.get('classname', ''), case.get('name', ''))
        if case.find('failure') is not None or case.find('error') is not None:
            failed += 1
            failures.append('%s (%s)' % (name, os.path.basename(path)))
        elif case.find('skipped') is not None or case.get('status') == 'notrun':
            skipped += 1
        else:
            passed += 1
    return passed, failed, skipped, failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--catkin', required=True)
    parser.add_argument('--sanitize', required=True)
    parser.add_argument('--sanitize-built', type=int, default=1)
    parser.add_argument('--fuzz', help='JUnit results of scripts/fuzz.sh (one case per fuzz target)')
    args = parser.parse_args()

    passed = failed = skipped = 0
    failures = []
    catkin_files = sorted(glob.glob(os.path.join(args.catkin, '**', '*.xml'), recursive=True))
    if not catkin_files:
        failures.append('no catkin test results in %s' % args.catkin)
        failed += 1
    # rostest writes rostest-*.xml with one case per <test> node ("test<name>"), and the node's own cases in
    # rosunit-<name>.xml. Count a node's own cases; its rostest case only when it left none (it never ran).
    rosunit_names = {os.path.basename(p)[len('rosunit-'):-len('.xml')] for p in catkin_files
                     if os.path.basename(p).startswith('rosunit-')}

    def reported_by_rosunit(case):
        name = case.get('name', '')
        return name.startswith('test') and name[len('test'):] in rosunit_names

    for path in catkin_files:
        rostest_summary = os.path.basename(path).startswith('rostest-')
        p, f, s, names = count_cases(path, reported_by_rosunit if rostest_summary else (lambda case: False))
        passed, failed, skipped = passed + p, failed + f, skipped + s
        failures += names

    if not args.sanitize_built:
        failures.append('the sanitizer build failed')
        failed += 1
    else:
        ctest = os.path.join(args.sanitize, 'ctest-junit.xml')
        gtest_files = [p for p in sorted(glob.glob(os.path.join(args.sanitize, '*.xml'))) if p != ctest]
        binaries_with_failures = set()
        for path in gtest_files:
            p, f, s, names = count_cases(path)
            passed, failed, skipped = passed + p, failed + f, skipped + s
            failures += ['[asan+ubsan] ' + n for n in names]
            if f:
                binaries_with_failures.add(os.path.splitext(os.path.basename(path))[0])
        if not os.path.exists(ctest):
            failures.append('[asan+ubsan] ctest wrote no results')
            failed += 1
        else:
            for case in ET.parse(ctest).getroot().iter('testcase'):
                binary = case.get('name', '')
                bad = case.find('failure') is not None or case.find('error') is not None or case.get('status') == 'fail'
                # A binary that exited non-zero without a failing test case crashed or leaked.
                if bad and binary not in binaries_with_failures:
                    failures.append('[asan+ubsan] %s exited with an error (sanitizer report or crash)' % binary)
                    failed += 1

    if args.fuzz:
        fuzz_files = sorted(glob.glob(os.path.join(args.fuzz, '*.xml')))
        if not fuzz_files:
            failures.append('[fuzz] no results in %s' % args.fuzz)
            failed += 1
        for path in fuzz_files:
            p, f, s, names = count_cases(path)
            passed, failed, skipped = passed + p, failed + f, skipped + s
            failures += ['[fuzz] ' + n for n in names]

    for name in failures:
        print('FAILED: %s' % name)
    line = '%d passed, %d failed' % (passed, failed)
    if skipped:
        line += ', %d skipped' % skipped
    print(line)
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == '__main__':
    sys.exit(main())
