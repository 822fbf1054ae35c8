#!/usr/bin/env python3
"""grid_map compatibility of ~grid_map without grid_map installed.

Debian ships no grid_map_msgs, and a second catkin package cannot join this single-package build, so the
test builds grid_map_msgs/GridMap the way a grid_map_msgs package would: from the upstream .msg text in
test/grid_map_msgs/msg (genmsg computes the md5sum, genpy generates the classes at test time). A rospy
subscriber of that type connects only when the md5sums agree, and decodes what it receives with the
upstream definition; the layout is then checked against grid_map's conventions.
"""
import os
import sys
import unittest

import genmsg
import genmsg.msg_loader
import genpy.dynamic
import rospkg
import rospy
import rostest

GRID_MAP_MD5 = '95681e052b1f73bf87b7eb984382b401'
TOPIC = '/camera/floor_classifier/grid_map'


def load_spec(message_type):
    """genmsg's context and spec of a message type, from the upstream copy or this package's msg/."""
    rospack = rospkg.RosPack()
    package = rospack.get_path('floor_features')
    search = {
        'grid_map_msgs': [os.path.join(package, 'test', 'grid_map_msgs', 'msg')],
        'floor_features': [os.path.join(package, 'msg')],
        'std_msgs': [os.path.join(rospack.get_path('std_msgs'), 'msg')],
        'geometry_msgs': [os.path.join(rospack.get_path('geometry_msgs'), 'msg')],
    }
    context = genmsg.MsgContext.create_default()
    spec = genmsg.msg_loader.load_msg_by_type(context, message_type, search)
    genmsg.msg_loader.load_depends(context, spec, search)
    return context, spec


def upstream_grid_map_class():
    """grid_map_msgs/GridMap generated from the upstream text, and the md5sum genmsg computes for it."""
    context, spec = load_spec('grid_map_msgs/GridMap')
    md5 = genmsg.compute_md5(context, spec)
    classes = genpy.dynamic.generate_dynamic('grid_map_msgs/GridMap', genmsg.compute_full_text(context, spec))
    return classes['grid_map_msgs/GridMap'], md5


class GridMapCompatibility(unittest.TestCase):
    def test_md5sums_agree(self):
        grid_map_class, md5 = upstream_grid_map_class()
        self.assertEqual(md5, GRID_MAP_MD5)
        self.assertEqual(grid_map_class._md5sum, GRID_MAP_MD5)
        context, spec = load_spec('floor_features/GridMap')
        self.assertEqual(genmsg.compute_md5(context, spec), GRID_MAP_MD5)

    def test_upstream_subscriber_connects_and_decodes(self):
        grid_map_class, _ = upstream_grid_map_class()
        received = []
        subscriber = rospy.Subscriber(TOPIC, grid_map_class, received.append, queue_size=1)

        def floor_cells(grid_map):
            if 'class' not in grid_map.layers:
                return 0
            return sum(1 for c in grid_map.data[grid_map.layers.index('class')].data if c == 1.0)

        # Maps before the calibration's tf are all unknown; wait for a classified one.
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and \
                not (received and floor_cells(received[-1]) > 100):
            rospy.sleep(0.05)
        subscriber.unregister()
        self.assertTrue(received, 'no grid_map_msgs/GridMap decoded from %s' % TOPIC)
        grid_map = received[-1]
        self.assertGreater(floor_cells(grid_map), 100, 'a level floor must show floor cells')
        self.assertIsInstance(grid_map, grid_map_class)
        self.assertEqual(grid_map._type, 'grid_map_msgs/GridMap')
        self.assertEqual(grid_map.info.header.frame_id, 'base_footprint')
        for layer in ('elevation', 'elevation_filled', 'gradient', 'elevation_smooth', 'slope', 'class'):
            self.assertIn(layer, grid_map.layers)
        self.assertEqual(len(grid_map.data), len(grid_map.layers))
        resolution = grid_map.info.resolution
        self.assertGreater(resolution, 0.0)
        # grid_map: rows along x, columns along y; each layer column-major, dim[0] = column_index.
        rows = int(round(grid_map.info.length_x / resolution))
        cols = int(round(grid_map.info.length_y / resolution))
        for layer, array in zip(grid_map.layers, grid_map.data):
            dims = array.layout.dim
            self.assertEqual(len(dims), 2, layer)
            self.assertEqual(dims[0].label, 'column_index', layer)
            self.assertEqual(dims[1].label, 'row_index', layer)
            self.assertEqual(dims[0].size, cols, layer)
            self.assertEqual(dims[1].size, rows, layer)
            self.assertEqual(dims[0].stride, rows * cols, layer)
            self.assertEqual(dims[1].stride, rows, layer)
            self.assertEqual(len(array.data), rows * cols, layer)
        self.assertEqual(grid_map.outer_start_index, 0)
        self.assertEqual(grid_map.inner_start_index, 0)
        classes = grid_map.data[grid_map.layers.index('class')].data
        self.assertTrue(all(c in (0.0, 1.0, 2.0, 3.0, 4.0) for c in classes))


if __name__ == '__main__':
    rospy.init_node('grid_map_compat_test')
    rostest.rosrun('floor_features', 'grid_map_compat', GridMapCompatibility, sys.argv)
