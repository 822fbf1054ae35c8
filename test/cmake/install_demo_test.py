#!/usr/bin/env python3
"""The package from an install space: installs the catkin build into a temporary prefix (cmake --install), then in
an environment that knows only that prefix and the system's ROS (what a workspace's install/setup.bash sets for
it), finds the package there and runs the demo (roslaunch floor_features demo.launch) on its own master: it must
write its report.

Run by catkin's run_tests (pyunit-install_demo_test.xml), or by hand after a build:
  python3 test/cmake/install_demo_test.py --build build/catkin [-v]
"""
import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import unittest

BUILD = None
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


class InstallSpace(unittest.TestCase):
    def test_demo_runs_from_the_install_space(self):
        with tempfile.TemporaryDirectory() as prefix:
            install = subprocess.run(['cmake', '--install', BUILD, '--prefix', prefix], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, universal_newlines=True)
            self.assertEqual(install.returncode, 0, install.stdout[-3000:])
            out_dir = os.path.join(prefix, 'demo')
            port = free_port()
            script = ('echo "package: $(rospack find floor_features)" && '
                      'roslaunch -p {port} floor_features demo.launch duration:=6 out_dir:="{out}"').format(
                          prefix=prefix, port=port, out=out_dir)
            env = {'PATH': '/usr/bin:/bin', 'HOME': prefix, 'ROS_HOME': os.path.join(prefix, 'ros_home'),
                   'CMAKE_PREFIX_PATH': prefix, 'LD_LIBRARY_PATH': os.path.join(prefix, 'lib'),
                   'ROS_PACKAGE_PATH': os.path.join(prefix, 'share'),
                   'PYTHONPATH': os.path.join(prefix, 'lib', 'python3', 'dist-packages'),
                   'ROS_MASTER_URI': 'http://127.0.0.1:%d' % port, 'ROS_HOSTNAME': '127.0.0.1', 'PWD': prefix}
            run = subprocess.run(['bash', '-c', script], env=env, cwd=prefix, stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, universal_newlines=True, timeout=240)
            self.assertIn('package: ' + os.path.join(prefix, 'share', 'floor_features'), run.stdout,
                          'the package is found in the install space, not the source tree:\n' + run.stdout[-3000:])
            self.assertEqual(run.returncode, 0, run.stdout[-3000:])
            with open(os.path.join(out_dir, 'summary.json')) as f:
                summary = json.load(f)
            self.assertGreater(summary['maps'], 0, summary)
            self.assertNotEqual(summary['calibration'], 'none', summary)
            for name in ('map.yaml', 'map.png', 'calibration.yaml', 'calibration.json'):
                self.assertTrue(os.path.exists(os.path.join(out_dir, name)), name + ' in ' + str(os.listdir(out_dir)))
            # The demo's calibration is one the installed file tool reads.
            frame = os.path.join(ROOT, 'test', 'data', 'real', 'pcl_grabber_frame_20121214T142255.814212_depth.tiff')
            tool = subprocess.run([os.path.join(prefix, 'lib', 'floor_features', 'floor_tool'), 'classify', frame,
                                   '--intrinsics', '525,525,320,240', '--calibration',
                                   os.path.join(out_dir, 'calibration.json'), '--map',
                                   os.path.join(prefix, 'tool_map.yaml')],
                                  env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
            self.assertEqual(tool.returncode, 0, tool.stdout[-3000:])


if __name__ == '__main__':
    parser = argparse.ArgumentParser()
    parser.add_argument('--build', required=True, help='the catkin build directory')
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    if any(arg.startswith('--gtest_output=xml:') for arg in rest):
        import rosunit  # JUnit output where catkin expects it
        sys.argv = [sys.argv[0]] + rest
        rosunit.unitrun('floor_features', 'install_demo_test', InstallSpace)
    else:
        unittest.main(argv=[sys.argv[0]] + rest)
