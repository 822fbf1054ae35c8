#!/usr/bin/env python3
"""Runs Debian's rviz headless (Xvfb) with one of the package's configs on the running demo pipeline, takes a
screenshot and checks it: the thesis's class colours on screen (classification view), or the depth cloud's floor
at height 0 in base_footprint (calibration view). The screenshot is kept in $ROS_HOME/floor_features_rviz_<config>.png for people to look at."""
import os
import shutil
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from PIL import Image

# Thesis colours, as floorClassColour() in src/common/types.cpp.
FLOOR = (120, 190, 255)
OBSTACLE = (140, 0, 0)
UNKNOWN = (0, 0, 110)


def colour_counts(image):
    """(count, (r, g, b)) for each colour on screen: a few thousand colours, not a million pixels, to test."""
    rgb = image.convert('RGB')
    return rgb.getcolors(maxcolors=rgb.width * rgb.height)


def count_near(image, colour, tolerance=6):
    return sum(n for n, p in colour_counts(image) if all(abs(p[i] - colour[i]) <= tolerance for i in range(3)))


class RvizScreenshot(unittest.TestCase):
    def setUp(self):
        self.config = rospy.get_param('~config')
        self.expect = rospy.get_param('~expect', 'classes')
        self.display = ':%d' % (90 + os.getpid() % 9)
        self.processes = []

    def tearDown(self):
        for process in reversed(self.processes):
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()

    def start(self, command, env=None):
        process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.processes.append(process)
        return process

    def test_class_colours_on_screen(self):
        self.assertIsNotNone(shutil.which('Xvfb'), 'Xvfb is not installed')
        started = time.time()
        self.start(['Xvfb', self.display, '-screen', '0', '1280x900x24', '-nolisten', 'tcp'])
        # Up once it listens on its socket (its own: made after it started, not one an earlier server left).
        socket = '/tmp/.X11-unix/X' + self.display.lstrip(':')
        listening = lambda: os.path.exists(socket) and os.stat(socket).st_mtime >= started - 1.0
        deadline = time.time() + 20.0
        while not listening() and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(listening(), 'Xvfb %s did not start' % self.display)
        env = dict(os.environ, DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE='1')
        rviz = self.start(['rosrun', 'rviz', 'rviz', '-d', self.config], env=env)
        # Let rviz start, subscribe and draw a few frames (the pipeline calibrates meanwhile).
        deadline = time.time() + 60.0
        shot = os.path.join(os.environ.get('ROS_HOME', '/tmp'), 'floor_features_rviz_%s.png' %
                            os.path.splitext(os.path.basename(self.config))[0])
        best = None
        while time.time() < deadline:
            time.sleep(1.0)
            self.assertIsNone(rviz.poll(), 'rviz exited with %s' % rviz.returncode)
            subprocess.run(['/usr/bin/import', '-display', self.display, '-window', 'root', shot], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=30)
            image = Image.open(shot)
            counts = {name: count_near(image, colour) for name, colour in
                      (('floor', FLOOR), ('obstacle', OBSTACLE), ('unknown', UNKNOWN))}
            best = counts
            if self.expect == 'classes' and counts['floor'] > 2000 and counts['obstacle'] > 50:
                break
            if self.expect == 'floor_at_zero' and self.floor_at_zero(image) > 20000:
                break
        rospy.loginfo('rviz screenshot %s: %s', shot, best)
        if self.expect == 'classes':
            self.assertGreater(best['floor'], 2000, 'no floor colour on screen: %s' % best)
            self.assertGreater(best['obstacle'], 50, 'no obstacle colour on screen: %s' % best)
        else:
            # The depth cloud is coloured by height in base_footprint (rainbow over -0.3..0.3 m): the floor
            # shows in the middle colour only when the calibration's transform puts it at z = 0.
            floor = self.floor_at_zero(Image.open(shot))
            self.assertGreater(floor, 20000, 'the floor is not at z = 0 in base_footprint (%d pixels)' % floor)

    @staticmethod
    def floor_at_zero(image):
        return sum(n for n, p in colour_counts(image) if p[0] < 40 and p[1] > 215 and 90 < p[2] < 175)


if __name__ == '__main__':
    rospy.init_node('rviz_screenshot')
    rostest.rosrun('floor_features', 'rviz_screenshot', RvizScreenshot, sys.argv)
