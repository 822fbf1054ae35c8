#!/usr/bin/env python3
"""Measures the running demo pipeline (launch/demo.launch report:=false): end-to-end latency from the depth
stamp to the map reaching a subscriber in another process (an upper bound of "depth stamp -> map
published": it adds serialization and TCP), CPU time of the nodelet manager per map, and frames dropped
(gaps in the stamps of the maps at the player's rate).

usage: measure_pipeline.py [--duration 60] [--rate 30]   (run inside the ROS environment)
"""
import argparse
import os
import struct
import sys
import threading
import xmlrpc.client

import rosgraph
import rosnode
import rospy

MANAGER = '/camera/floor_features_manager'
TOPIC = '/camera/floor_classifier/grid_map'


def percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))] if ordered else float('nan')


def cpu_seconds(pid):
    """User + system CPU time of a process [s] (/proc/PID/stat fields 14 and 15, in clock ticks)."""
    with open('/proc/%d/stat' % pid) as stat:
        fields = stat.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def manager_pid(timeout_s=120.0):
    """The nodelet manager's process id, asked over its XML-RPC API once it has registered."""
    deadline = rospy.get_time() + timeout_s
    uri = None
    while not uri and rospy.get_time() < deadline and not rospy.is_shutdown():
        try:
            uri = rosnode.get_api_uri(rosgraph.Master('/measure_pipeline'), MANAGER)
        except rosgraph.MasterError:
            uri = None
        if not uri:
            rospy.sleep(0.5)
    if not uri:
        sys.exit('no %s running (start launch/demo.launch report:=false)' % MANAGER)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/measure_pipeline')
    return pid


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--duration', type=float, default=60.0, help='measuring window [s]')
    parser.add_argument('--rate', type=float, default=30.0, help='frame rate the scene is played at [Hz]')
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node('measure_pipeline')
    pid = manager_pid()

    lock = threading.Lock()
    state = {'measuring': False, 'latencies_ms': [], 'stamps': []}

    def on_map(msg):
        # Raw bytes: GridMap starts with info.header (uint32 seq, uint32 secs, uint32 nsecs). Decoding the
        # whole map in Python would make this subscriber, not the pipeline, the bottleneck.
        now = rospy.Time.now()
        _, secs, nsecs = struct.unpack_from('<III', msg._buff, 0)
        stamp = rospy.Time(secs, nsecs)
        with lock:
            if state['measuring']:
                state['latencies_ms'].append((now - stamp).to_sec() * 1000.0)
                state['stamps'].append(stamp.to_sec())

    rospy.Subscriber(TOPIC, rospy.AnyMsg, on_map, queue_size=100, buff_size=1 << 26, tcp_nodelay=True)
    rospy.wait_for_message(TOPIC, rospy.AnyMsg, timeout=120.0)
    rospy.sleep(3.0)  # past the start-up calibration

    cpu_begin = cpu_seconds(pid)
    wall_begin = rospy.get_time()
    with lock:
        state['measuring'] = True
    end = wall_begin + args.duration
    while not rospy.is_shutdown() and rospy.get_time() < end:
        rospy.sleep(1.0)
    with lock:
        state['measuring'] = False
        latencies = list(state['latencies_ms'])
        stamps = list(state['stamps'])
    cpu = cpu_seconds(pid) - cpu_begin
    wall = rospy.get_time() - wall_begin

    period = 1.0 / args.rate
    dropped = sum(max(0, int(round((b - a) / period)) - 1) for a, b in zip(stamps, stamps[1:]))
    maps = len(stamps)
    print('window %.1f s at %.0f Hz input: %d maps (%.2f Hz), expected %d' %
          (wall, args.rate, maps, maps / wall, int(round(wall * args.rate))))
    print('latency depth stamp -> map at a subscriber: median %.1f ms, p99 %.1f ms, max %.1f ms' %
          (percentile(latencies, 0.5), percentile(latencies, 0.99), max(latencies) if latencies else float('nan')))
    print('dropped frames (stamp gaps in the maps): %d of %d' % (dropped, maps + dropped))
    print('nodelet manager CPU: %.1f s in %.1f s = %.0f %% of one core, %.1f ms per map' %
          (cpu, wall, 100.0 * cpu / wall, 1000.0 * cpu / maps if maps else float('nan')))


if __name__ == '__main__':
    main()
