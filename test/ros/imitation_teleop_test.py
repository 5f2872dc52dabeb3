#!/usr/bin/env python3
"""teleop_keyboard in a pseudo-terminal: its keys publish teleop_twist_keyboard's
twists on teleop/cmd_vel, the key timeout stops, Ctrl-C sends a zero twist."""

import os
import pty
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts',
                      'teleop_keyboard')


class TeleopKeyboardTest(unittest.TestCase):

    def setUp(self):
        self.twists = []
        self.lock = threading.Lock()
        self.subscriber = rospy.Subscriber('teleop/cmd_vel', Twist, self.on_twist)
        master, slave = pty.openpty()
        self.master = master
        # The installed copy runs with /usr/bin/python3; so does the source here.
        self.process = subprocess.Popen(
            ['/usr/bin/python3', SCRIPT, '__name:=teleop_under_test', '_key_timeout:=0.5'],
            stdin=slave, stdout=slave, stderr=slave, close_fds=True)
        os.close(slave)
        self.output = b''
        self.reader = threading.Thread(target=self.read_output)
        self.reader.daemon = True
        self.reader.start()
        deadline = time.time() + 20.0
        while self.subscriber.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreater(self.subscriber.get_num_connections(), 0, 'teleop never published')
        time.sleep(0.3)

    def tearDown(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        self.subscriber.unregister()

    def read_output(self):
        while True:
            try:
                data = os.read(self.master, 1024)
            except OSError:
                return
            if not data:
                return
            self.output += data

    def on_twist(self, twist):
        with self.lock:
            self.twists.append((round(twist.linear.x, 6), round(twist.angular.z, 6)))

    def press(self, key, wait=0.3):
        before = len(self.twists)
        os.write(self.master, key.encode())
        time.sleep(wait)
        with self.lock:
            return self.twists[before:]

    def test_keys_speeds_timeout_and_exit(self):
        self.assertIn(b'Moving around', self.output, 'help text on start')
        self.assertEqual(self.twists, [], 'nothing is sent before the first key')
        # teleop_twist_keyboard's map at speed 0.5 m/s, turn 1.0 rad/s.
        self.assertEqual(self.press('i', 0.2), [(0.5, 0.0)])
        self.assertEqual(self.press('u', 0.2), [(0.5, 1.0)])
        self.assertEqual(self.press('o', 0.2), [(0.5, -1.0)])
        self.assertEqual(self.press('j', 0.2), [(0.0, 1.0)])
        self.assertEqual(self.press('l', 0.2), [(0.0, -1.0)])
        self.assertEqual(self.press('m', 0.2), [(-0.5, -1.0)])
        self.assertEqual(self.press(',', 0.2), [(-0.5, 0.0)])
        self.assertEqual(self.press('.', 0.2), [(-0.5, 1.0)])
        self.assertEqual(self.press('k', 0.2), [(0.0, 0.0)])
        # q: both speeds x1.1; w: linear only; c: angular x0.9. Standing still, each
        # speed key re-sends the (zero) twist, as teleop_twist_keyboard does.
        self.press('q', 0.2)
        self.assertEqual(self.press('i', 0.2), [(0.55, 0.0)])
        self.press('w', 0.2)
        self.press('c', 0.2)
        self.assertEqual(self.press('u', 0.2), [(0.605, 0.99)])
        # No key for key_timeout (0.5 s) while moving: one zero twist, then silence.
        time.sleep(1.2)
        with self.lock:
            self.assertEqual(self.twists[-1], (0.0, 0.0))
            count = len(self.twists)
        time.sleep(1.0)
        self.assertEqual(len(self.twists), count, 'a quiet operator sends nothing')
        # Ctrl-C: a zero twist and a clean exit.
        self.press('i', 0.2)
        after = self.press('\x03', 1.5)
        self.assertEqual(after[-1:], [(0.0, 0.0)])
        self.assertEqual(self.process.wait(5.0), 0)


if __name__ == '__main__':
    rospy.init_node('imitation_teleop_test')
    rostest.rosrun('bayes_imitation', 'imitation_teleop_test', TeleopKeyboardTest, sys.argv)
