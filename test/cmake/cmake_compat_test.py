#!/usr/bin/env python3
"""The build's CMake on what Noetic's machines have: configures the core-only build in a temporary directory
  - with FindGTest as it was before CMake 3.20 (findgtest_3_16/: GTest::GTest and GTest::Main, no GTest::gtest):
    the tests link GoogleTest through those targets;
  - without GoogleTest and tests off (the default outside `make test`): it configures;
  - without GoogleTest and tests on: it fails and says what is missing.

Run by catkin's run_tests (pyunit-cmake_compat_test.xml), or by hand: python3 test/cmake/cmake_compat_test.py [-v]
"""
import glob
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def configure(build, *args):
    """cmake's exit code and output for the core-only build of the source tree in `build`."""
    run = subprocess.run(['cmake', '-S', ROOT, '-B', build, '-DFLOOR_FEATURES_CORE_ONLY=ON'] + list(args),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    return run.returncode, run.stdout


class CMakeCompat(unittest.TestCase):
    def test_tests_link_the_pre_3_20_gtest_targets(self):
        with tempfile.TemporaryDirectory() as build:
            code, out = configure(build, '-DFLOOR_FEATURES_TESTS=ON',
                                  '-DCMAKE_MODULE_PATH=' + os.path.join(HERE, 'findgtest_3_16'))
            self.assertEqual(code, 0, out)
            links = glob.glob(os.path.join(build, 'CMakeFiles', '*_test.dir', 'link.txt'))
            self.assertGreater(len(links), 10, 'the core tests are configured')
            for link in links:
                with open(link) as f:
                    self.assertIn('libgtest', f.read(), link)

    def test_without_googletest_tests_are_off_by_default(self):
        with tempfile.TemporaryDirectory() as build:
            code, out = configure(build, '-DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON')
            self.assertEqual(code, 0, out)
            self.assertEqual(glob.glob(os.path.join(build, 'CMakeFiles', '*_test.dir')), [])

    def test_tests_on_without_googletest_say_so(self):
        with tempfile.TemporaryDirectory() as build:
            code, out = configure(build, '-DFLOOR_FEATURES_TESTS=ON', '-DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON')
            self.assertNotEqual(code, 0, out)
            self.assertIn('GTest', out)


if __name__ == '__main__':
    if any(arg.startswith('--gtest_output=xml:') for arg in sys.argv):
        import rosunit  # JUnit output where catkin expects it
        rosunit.unitrun('floor_features', 'cmake_compat_test', CMakeCompat)
    else:
        unittest.main()
