#!/usr/bin/env python3
"""robot.launch against arcos_emulator's two devices in one world. Learn mode
(~mode learn): teleoperate forward and check that the URG's front range
shrinks by what odom says was driven (one robot seen by both devices), then
that imitation_node recorded the drive with the measured velocity. Run mode
(~mode run): the robot drives itself from a model on the emulated devices."""

import math
import os
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan


def front_range(scan):
    i = int(round((0.0 - scan.angle_min) / scan.angle_increment))
    values = [r for r in scan.ranges[max(0, i - 2):i + 3] if math.isfinite(r)]
    return sorted(values)[len(values) // 2] if values else float('nan')


class RobotEmulatedTest(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.scan = None
        self.odom = None
        rospy.Subscriber('scan', LaserScan, self.on_scan)
        rospy.Subscriber('odom', Odometry, self.on_odom)
        self.teleop = rospy.Publisher('teleop/cmd_vel', Twist, queue_size=10)

    def on_scan(self, msg):
        with self.lock:
            self.scan = msg

    def on_odom(self, msg):
        with self.lock:
            self.odom = msg

    def wait(self, condition, timeout):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return True
            time.sleep(0.05)
        return False

    def settled(self):
        """Front range and odom x once the robot stands still (fresh scan after odom)."""
        time.sleep(0.6)
        with self.lock:
            return front_range(self.scan), self.odom.pose.pose.position.x

    def test_drive_is_seen_by_both_devices_and_recorded(self):
        if rospy.get_param('~mode', 'learn') != 'learn':
            self.skipTest('run mode')
        self.assertTrue(self.wait(lambda: self.scan is not None and self.odom is not None, 40),
                        'no scan or odom from the emulated robot')
        range0, x0 = self.settled()
        self.assertTrue(math.isfinite(range0))
        forward = Twist()
        forward.linear.x = 0.25
        for _ in range(30):  # 3 s at 10 Hz through imitation_node's operator input
            self.teleop.publish(forward)
            time.sleep(0.1)
        self.teleop.publish(Twist())
        self.assertTrue(self.wait(lambda: abs(self.odom.twist.twist.linear.x) < 1e-3, 10))
        range1, x1 = self.settled()
        driven = x1 - x0
        self.assertGreater(driven, 0.4)
        # Same robot, same world: the wall ahead came closer by the drive.
        self.assertAlmostEqual(range0 - range1, driven, delta=0.03)

        log = rospy.get_param('~log')
        self.assertTrue(self.wait(lambda: os.path.exists(log), 10))
        with open(log) as f:
            speeds = [float(line.split()[1].rstrip(',')) for line in f if line.startswith('velocities:')]
        self.assertTrue(any(abs(v - 250) < 25 for v in speeds),
                        'no record at 250 mm/s in %s (%d records)' % (log, len(speeds)))

    def test_runs_by_itself(self):
        if rospy.get_param('~mode', 'learn') != 'run':
            self.skipTest('learn mode')
        commands = []
        rospy.Subscriber('cmd_vel', Twist, lambda m: commands.append(m))
        self.assertTrue(self.wait(lambda: self.scan is not None and self.odom is not None, 40),
                        'no scan or odom from the emulated robot')
        with self.lock:
            start = self.odom.pose.pose.position
        # imitation_node decides on every scan; the base follows.
        self.assertTrue(self.wait(lambda: any(abs(c.linear.x) > 0.01 or abs(c.angular.z) > 0.01
                                              for c in commands), 20),
                        'imitation_node sent no moving command')

        def moved():
            p = self.odom.pose.pose.position
            return math.hypot(p.x - start.x, p.y - start.y) > 0.05 or \
                abs(self.odom.twist.twist.angular.z) > 0.02
        self.assertTrue(self.wait(moved, 20), 'the emulated base did not move')


if __name__ == '__main__':
    rospy.init_node('robot_emulated_test')
    rostest.rosrun('bayes_imitation', 'robot_emulated_test', RobotEmulatedTest)
