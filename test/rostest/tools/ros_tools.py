#!/usr/bin/env python3
"""The ROS command-line tools a user reaches for, run as from a shell (Debian's /usr/bin first on PATH) on the
running demo pipeline (ros_tools.test): rostopic hz and rostopic echo on every topic the package publishes,
rosservice call on its services, dynparam get/set on the three reconfigurable nodelets with a change that shows
in their output, dynparam dump read back by floor_tool --params, and roswtf.

Each tool's output is checked for what a user would look for; the effects are watched with rospy subscribers.
"""
import ast
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from concurrent.futures import ThreadPoolExecutor

import rospy
import rostest
from floor_features.msg import FloorPlane
from nav_msgs.msg import OccupancyGrid

# A shell's environment: Debian's ROS tools are Python 3 programs for /usr/bin/python3.
ENV = dict(os.environ, PATH='/usr/bin:' + os.environ.get('PATH', ''))

CALIBRATION = '/camera/floor_calibration'
CLASSIFIER = '/camera/floor_classifier'
MAPPER = '/camera/floor_mapper'
PACKAGE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))  # test/rostest/tools/
SCENE = os.path.join(PACKAGE_DIR, 'test', 'rostest', 'data', 'fig55_standing.yaml')


def package_executable(name):
    """The package's own program, where rosrun looks first (catkin's libexec directory). Not through rosrun itself:
    rosrun skips everything below <package>/build/, which is where this clone's devel space is."""
    libexec = subprocess.run(['catkin_find', '--without-underlays', '--libexec', 'floor_features'], env=ENV,
                             stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout.split()
    return next(os.path.join(d, name) for d in libexec if os.access(os.path.join(d, name), os.X_OK))


# Every topic the package publishes in the demo (README, Nodelets): whether to echo it with --noarr (its arrays
# are large), and texts its echoed message must contain.
ECHO = {
    '/camera/depth/image_raw': (True, ['encoding: "16UC1"', 'width: 640']),
    '/camera/depth/camera_info': (True, ['distortion_model: "plumb_bob"', 'frame_id: "camera_depth_optical_frame"']),
    CALIBRATION + '/plane': (True, ['source: "live"', 'noise_measured: True']),
    CLASSIFIER + '/grid_map': (True, ['frame_id: "base_footprint"', 'length_x: 3.5']),
    CLASSIFIER + '/costmap': (True, ['frame_id: "base_footprint"', 'resolution: 0.0199']),
    CLASSIFIER + '/class_image': (True, ['encoding: "rgb8"']),
    CLASSIFIER + '/cloud': (True, ['frame_id: "base_footprint"', 'point_step: 32']),
    MAPPER + '/grid_map': (True, ['frame_id: "odom"', 'length_x: 8.0']),
    MAPPER + '/costmap': (True, ['frame_id: "odom"', 'resolution: 0.0199']),
    MAPPER + '/costmap_updates': (True, ['frame_id: "odom"', 'width: ']),
    MAPPER + '/class_image': (True, ['encoding: "rgb8"']),
    '/diagnostics': (False, ['hardware_id: "floor ']),
    '/tf_static': (False, ['frame_id: "base_footprint"', 'child_frame_id: "camera_depth_optical_frame"']),
    '/tf': (False, ['frame_id: "odom"', 'child_frame_id: "base_footprint"']),
}
# Topics of the graph that are not the package's outputs: ROS logging, and dynamic_reconfigure's own pair per
# reconfigurable nodelet (dynparam, checked below, reads and writes through them).
NOT_OUTPUTS = re.compile(r'^/rosout(_agg)?$|/parameter_(descriptions|updates)$')

# Costmap values (README, Outputs).
FLOOR, BUMP, OBSTACLE, UNKNOWN = 0, 60, 100, -1


def run(args, timeout=60.0):
    """Runs a command as a user would; returns (exit code, stdout + stderr)."""
    completed = subprocess.run(args, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               universal_newlines=True, timeout=timeout)
    return completed.returncode, completed.stdout


def run_for(args, seconds):
    """Runs a command that does not end by itself (rostopic hz) for `seconds`, then stops it as Ctrl-C does."""
    process = subprocess.Popen(args, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               universal_newlines=True)
    time.sleep(seconds)
    process.send_signal(signal.SIGINT)
    try:
        output, _ = process.communicate(timeout=15.0)
    except subprocess.TimeoutExpired:
        process.kill()
        output, _ = process.communicate()
    return output


class Costmaps(object):
    """The costmaps a topic carries, with the wall time each arrived."""

    def __init__(self, topic):
        self.lock = threading.Lock()
        self.received = []
        self.subscriber = rospy.Subscriber(topic, OccupancyGrid, self.on_costmap, queue_size=5)

    def on_costmap(self, costmap):
        counts = {value: costmap.data.count(value) for value in (FLOOR, BUMP, OBSTACLE, UNKNOWN)}
        with self.lock:
            self.received.append((time.time(), counts))
            del self.received[:-300]

    def after(self, since, count, timeout=20.0):
        """The class counts of the first `count` costmaps that arrived after wall time `since`."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                maps = [counts for stamp, counts in self.received if stamp > since]
            if len(maps) >= count:
                return maps[:count]
            time.sleep(0.05)
        raise AssertionError('fewer than %d costmaps in %.0f s on %s' % (count, timeout, self.subscriber.name))

    def between(self, start, end):
        """The class counts of the costmaps that arrived between wall times `start` and `end` (waits for `end`)."""
        time.sleep(max(0.0, end - time.time()))
        with self.lock:
            return [counts for stamp, counts in self.received if start <= stamp <= end]

    def mean(self, value, since, count=5):
        maps = self.after(since, count)
        return sum(m[value] for m in maps) / float(len(maps))


class RosTools(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.classifier_costmaps = Costmaps(CLASSIFIER + '/costmap')
        cls.mapper_costmaps = Costmaps(MAPPER + '/costmap')
        # The demo is running once the calibration is in and the mapper shows the floor it fused.
        deadline = time.time() + 90.0
        while time.time() < deadline:
            with cls.mapper_costmaps.lock:
                last = cls.mapper_costmaps.received[-1][1] if cls.mapper_costmaps.received else None
            if last and last[FLOOR] > 1000:
                break
            time.sleep(0.2)
        else:
            raise AssertionError('the demo pipeline shows no fused floor after 90 s')
        cls.scratch = tempfile.mkdtemp(prefix='ros_tools_')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def dynparam_get(self, node):
        code, output = run(['rosrun', 'dynamic_reconfigure', 'dynparam', 'get', node])
        self.assertEqual(code, 0, output)
        return ast.literal_eval(output.strip())

    def dynparam_set(self, node, name, value):
        code, output = run(['rosrun', 'dynamic_reconfigure', 'dynparam', 'set', node, name, str(value)])
        self.assertEqual(code, 0, output)

    def latest_plane(self):
        return rospy.wait_for_message(CALIBRATION + '/plane', FloorPlane, timeout=10.0)

    # --- rostopic ---------------------------------------------------------------------------------------------

    def test_rostopic_echo_every_topic(self):
        code, output = run(['rostopic', 'list', '-v'])
        self.assertEqual(code, 0, output)
        published = output.split('Subscribed topics:')[0]
        topics = set(re.findall(r'^ \* (\S+) \[', published, re.MULTILINE))
        outputs = {t for t in topics if not NOT_OUTPUTS.search(t)}
        # A topic the package publishes that this test does not echo is a failure too: add it to ECHO.
        self.assertEqual(outputs, set(ECHO), 'rostopic list -v:\n' + output)

        def echo(topic):
            # /diagnostics: enough messages to hear each nodelet's updater (1 Hz each).
            count = '12' if topic == '/diagnostics' else '1'
            return run(['rostopic', 'echo', '-n', count] + (['--noarr'] if ECHO[topic][0] else []) + [topic],
                       timeout=40.0)

        # The longest first (/diagnostics waits for 12 messages), so the others run beside it.
        topics = sorted(ECHO, key=lambda t: (t != '/diagnostics', t))
        with ThreadPoolExecutor(max_workers=4) as pool:
            results = dict(zip(topics, pool.map(echo, topics)))
        for topic, (code, output) in sorted(results.items()):
            self.assertEqual(code, 0, 'rostopic echo -n 1 %s: %s' % (topic, output))
            for text in ECHO[topic][1]:
                self.assertIn(text, output, 'rostopic echo -n 1 %s:\n%s' % (topic, output[:3000]))
        self.assertNotIn('Cannot load message class', ''.join(output for _, output in results.values()))
        for hardware in ('floor calibration', 'floor classifier', 'floor mapper', 'scene fig55_standing'):
            self.assertIn('hardware_id: "%s"' % hardware, results['/diagnostics'][1])

    def test_rostopic_hz(self):
        # The scene player's 30 Hz, and what the pipeline makes of it: a map per frame, at most the camera's rate.
        rates = {
            '/camera/depth/image_raw': (25.0, 33.0),
            CLASSIFIER + '/costmap': (10.0, 33.0),
            MAPPER + '/costmap': (10.0, 33.0),
            '/tf': (25.0, 33.0),
        }
        with ThreadPoolExecutor(max_workers=len(rates)) as pool:
            outputs = dict(zip(rates, pool.map(lambda t: run_for(['rostopic', 'hz', t], 6.0), rates)))
        for topic, (low, high) in rates.items():
            averages = re.findall(r'average rate: ([0-9.]+)', outputs[topic])
            self.assertTrue(averages, 'rostopic hz %s printed no rate:\n%s' % (topic, outputs[topic]))
            rate = float(averages[-1])
            self.assertGreaterEqual(rate, low, 'rostopic hz %s: %.2f Hz' % (topic, rate))
            self.assertLessEqual(rate, high, 'rostopic hz %s: %.2f Hz' % (topic, rate))

    # --- rosservice -------------------------------------------------------------------------------------------

    def test_rosservice_calibrate(self):
        before = self.latest_plane()
        code, output = run(['rosservice', 'call', CALIBRATION + '/calibrate'])
        self.assertEqual(code, 0, output)
        self.assertIn('success: True', output)
        after = self.latest_plane()
        self.assertGreater(after.calibrated, before.calibrated, 'no new calibration on ~plane')
        self.assertAlmostEqual(after.height, 1.0, delta=0.03)

    def test_rosservice_clear(self):
        known = lambda counts: counts[FLOOR] + counts[BUMP] + counts[OBSTACLE]
        # A steady map first: a stall of the demo's one manager (a calibration's solve beside the scene player that
        # also plays the odometry) makes the mapper's remembered floor unknown (degraded input) until it is seen again.
        deadline = time.time() + 20.0
        before = known(self.mapper_costmaps.after(time.time() - 1.0, 1)[0])
        while time.time() < deadline:
            now = known(self.mapper_costmaps.after(time.time() + 1.0, 1)[0])
            steady = abs(now - before) <= 0.05 * max(now, 1)
            before = now
            if steady:
                break
        self.assertGreater(before, 1000)
        called = time.time()
        code, output = run(['rosservice', 'call', MAPPER + '/clear'])
        self.assertEqual(code, 0, output)
        self.assertIn('success: True', output)
        # The map starts again (floor shows after two frames): the fewest known cells among the maps from the call
        # until a second after it returned.
        maps = self.mapper_costmaps.between(called, time.time() + 1.0)
        self.assertTrue(maps, 'no map after ~clear')
        fewest = min(known(counts) for counts in maps)
        self.assertLess(fewest, 0.5 * before, 'the map was not cleared (%d cells known, %d before)' % (fewest, before))

    # --- dynamic_reconfigure ----------------------------------------------------------------------------------

    def test_dynparam_calibration(self):
        self.assertEqual(self.latest_plane().frames, 10)  # the launch file's calibration_frames
        try:
            self.dynparam_set(CALIBRATION, 'frames', 7)
            self.assertEqual(self.dynparam_get(CALIBRATION)['frames'], 7)
            # The next calibration accumulates 7 frames.
            code, output = run(['rosservice', 'call', CALIBRATION + '/calibrate'])
            self.assertIn('success: True', output)
            self.assertEqual(self.latest_plane().frames, 7)
        finally:
            self.dynparam_set(CALIBRATION, 'frames', 10)

    def test_dynparam_classifier_and_its_dump_in_floor_tool(self):
        maps = self.classifier_costmaps
        now = time.time()
        before = {value: maps.mean(value, now) for value in (FLOOR, OBSTACLE, UNKNOWN)}
        tuned = os.path.join(self.scratch, 'tuned.yaml')
        try:
            # A lower obstacle step (0.035 -> 0.02 m): far floor cells whose predicted gradient noise reaches it
            # become unknown (unjudgeable_sigmas), and more edges obstacles, in the next maps.
            self.dynparam_set(CLASSIFIER, 'obstacle_gradient', 0.02)
            changed = time.time() + 0.3  # maps in flight when the set returned
            self.assertAlmostEqual(self.dynparam_get(CLASSIFIER)['obstacle_gradient'], 0.02)
            after = {value: maps.mean(value, changed) for value in (FLOOR, OBSTACLE, UNKNOWN)}
            code, output = run(['rosrun', 'dynamic_reconfigure', 'dynparam', 'dump', CLASSIFIER, tuned])
            self.assertEqual(code, 0, output)
        finally:
            self.dynparam_set(CLASSIFIER, 'obstacle_gradient', 0.035)
        counts = 'floor, obstacle, unknown cells %s -> %s' % (before, after)
        self.assertLess(after[FLOOR], 0.9 * before[FLOOR], counts)
        self.assertGreater(after[UNKNOWN], before[UNKNOWN] + 0.5 * (before[FLOOR] - after[FLOOR]), counts)
        self.assertGreater(after[OBSTACLE], before[OBSTACLE], counts)

        # dynparam dump writes a tagged Python object (!!python/object/new:...Config) with the values at the top
        # under `dictitems:`, the groups nested below.
        with open(tuned) as f:
            dumped = re.search(r'^  obstacle_gradient: (\S+)$', f.read(), re.MULTILINE)
        self.assertIsNotNone(dumped, 'no obstacle_gradient in the dump')
        self.assertAlmostEqual(float(dumped.group(1)), 0.02)
        # floor_tool reads it: a frame of the same scene on files (floor_sim writes it with its calibration and
        # intrinsics), classified with the defaults and with the dump.
        drive = os.path.join(self.scratch, 'drive')
        code, output = run([package_executable('floor_sim'), 'drive', SCENE, '--out', drive, '--seconds', '0.05'])
        self.assertEqual(code, 0, output)
        with open(os.path.join(drive, 'SEQUENCE.csv')) as f:
            frame = os.path.join(drive, list(csv.DictReader(f))[-1]['file'])
        with open(os.path.join(drive, 'intrinsics.txt')) as f:
            intrinsics = f.read().strip()

        def classify(name, *params):
            completed = subprocess.run(
                [package_executable('floor_tool'), 'classify', frame, '--intrinsics', intrinsics,
                 '--calibration', os.path.join(drive, 'calibration.json'), '--map',
                 os.path.join(self.scratch, name + '.yaml')] + list(params),
                env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=60.0)
            self.assertEqual(completed.returncode, 0, completed.stderr)
            return json.loads(completed.stdout)

        default, from_dump = classify('default'), classify('tuned', '--params', tuned)
        self.assertNotIn('obstacle_gradient', default['params'])
        self.assertAlmostEqual(from_dump['params']['obstacle_gradient'], 0.02)
        # The change seen live: fewer floor cells.
        self.assertLess(from_dump['cells']['floor'], 0.95 * default['cells']['floor'],
                        '%s vs %s' % (from_dump['cells'], default['cells']))

    def test_dynparam_mapper(self):
        maps = self.mapper_costmaps
        self.assertGreater(maps.mean(FLOOR, time.time()), 1000)
        try:
            # Evidence decays by 0.8 a frame, so no cell ever holds 20: no floor is shown, but under the chair,
            # which stands on it (the default footprint, 1.1 m x 0.7 m: 55 x 35 cells of 2 cm, a row and a column
            # more on the cell borders).
            self.dynparam_set(MAPPER, 'min_evidence', 20)
            changed = time.time() + 0.3  # after the maps in flight
            self.assertAlmostEqual(self.dynparam_get(MAPPER)['min_evidence'], 20.0)
            floor_after = maps.mean(FLOOR, changed)
        finally:
            self.dynparam_set(MAPPER, 'min_evidence', 1.5)
        self.assertLessEqual(floor_after, 56 * 36, 'min_evidence 20 still shows floor beyond the footprint')
        restored = time.time() + 0.3
        self.assertGreater(maps.mean(FLOOR, restored), 1000, 'min_evidence 1.5 does not show the floor again')

    # --- roswtf -----------------------------------------------------------------------------------------------

    def test_roswtf(self):
        # In the package's directory, as a user in their clone: roswtf checks the package, the environment and the
        # running graph. Debian sets no ROS_ROOT, and roswtf's package checks then die with KeyError 'ROS_ROOT';
        # with the value roswtf assumes itself they run. That directory does not exist on Debian (the rosbuild
        # `ros` package is not packaged), which roswtf reports as its one static error: the environment's, not
        # the package's, so it is the one error allowed.
        env = dict(ENV, ROS_ROOT=ENV.get('ROS_ROOT', '/usr/share/ros'))
        completed = subprocess.run(['roswtf'], env=env, cwd=PACKAGE_DIR, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=90.0)
        output = re.sub(r'\x1b\[[0-9;]*m', '', completed.stdout)  # its colours
        self.assertEqual(completed.returncode, 0, output)
        self.assertIn('Package: floor_features', output, output)
        static, online = output.split('Online checks summary:') if 'Online checks summary:' in output else (output, '')
        self.assertTrue(online, 'roswtf did not examine the running graph:\n' + output)
        errors = re.findall(r'^ERROR (.*)$', static, re.MULTILINE)
        environment = [e for e in errors if re.match(r'ROS_ROOT \[\S+\] does not point to a directory', e)]
        self.assertEqual(errors, environment, 'roswtf static errors:\n' + output)
        self.assertEqual(re.findall(r'^ERROR (.*)$', online, re.MULTILINE), [], 'roswtf online checks:\n' + output)


if __name__ == '__main__':
    rospy.init_node('ros_tools_test')
    rostest.rosrun('floor_features', 'ros_tools', RosTools, sys.argv)
