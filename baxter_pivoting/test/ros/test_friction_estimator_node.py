#!/usr/bin/python3
"""rostest of the friction_estimator node (test/ros/friction_estimator.test).

The node under test runs in /pivot with the prior mu 0.1, xi 1 (the paper's wrong guess). Every
test starts from a reset. The persistence and bad-parameter tests start their own node processes
in other namespaces. Every wait is bounded.
"""
import math
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import roslib.packages
import rospy
import rostest
import yaml

from baxter_pivoting.msg import FrictionEstimate, Grasp, PivotObservation
from baxter_pivoting.srv import AddObservation, ReplayObservations, ResetFriction

PKG = 'baxter_pivoting'
TIMEOUT = 15.0


def observation(start=0.0, velocity=21.0, distance=0.0171, observed=0.554, gravity=0.0, weight=0.0):
    o = PivotObservation()
    o.header.stamp = rospy.Time.now()
    o.start_angle = start
    o.initial_velocity = velocity
    o.finger_distance = distance
    o.gravity = gravity
    o.gravity_direction = 0.0
    o.observed_angle = observed
    o.weight = weight
    return o


class Latest(object):
    """Keeps the messages of a topic; waits (bounded) for one that satisfies a condition."""

    def __init__(self, topic, msg_type):
        self.messages = []
        self.sub = rospy.Subscriber(topic, msg_type, self.messages.append)

    def wait_for(self, condition, timeout=TIMEOUT):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            for m in reversed(self.messages):
                if condition(m):
                    return m
            time.sleep(0.05)
        return None

    def close(self):
        self.sub.unregister()


def copy_params(src, dst):
    """Copies the node's shared and private parameters into another namespace."""
    for name in ('tool', 'initial_friction', 'grid', 'finger_sigma', 'side', 'gripper', 'release'):
        rospy.set_param(dst + '/' + name, rospy.get_param(src + '/' + name))
    rospy.set_param(dst + '/friction_estimator', rospy.get_param(src + '/friction_estimator'))


def start_node(ns):
    binary = roslib.packages.find_node(PKG, 'friction_estimator')[0]
    return subprocess.Popen([binary, '__ns:=' + ns, '__name:=friction_estimator'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def stop_node(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=TIMEOUT)


class FrictionEstimatorNodeTest(unittest.TestCase):

    def setUp(self):
        rospy.wait_for_service('/pivot/add_observation', timeout=TIMEOUT)
        rospy.wait_for_service('/pivot/reset_friction', timeout=TIMEOUT)
        self.add = rospy.ServiceProxy('/pivot/add_observation', AddObservation)
        self.reset = rospy.ServiceProxy('/pivot/reset_friction', ResetFriction)
        r = self.reset(0.0, 0.0)
        self.assertTrue(r.success, r.message)
        self.prior = r.estimate

    def test_reset_gives_the_configured_prior_and_it_is_latched(self):
        self.assertAlmostEqual(self.prior.mu, 0.1)
        self.assertAlmostEqual(self.prior.xi, 1.0)
        self.assertEqual(self.prior.observations_used, 0)
        friction = Latest('/pivot/friction', FrictionEstimate)  # a late subscriber: latched
        m = friction.wait_for(lambda m: m.observations_used == 0)
        friction.close()
        self.assertIsNotNone(m, 'no latched /pivot/friction')
        self.assertAlmostEqual(m.mu, 0.1)
        self.assertAlmostEqual(m.xi, 1.0)
        self.assertGreater(m.covariance[0], 0.0)

    def test_a_good_observation_updates_the_estimate_and_both_topics(self):
        friction = Latest('/pivot/friction', FrictionEstimate)
        accepted = Latest('/pivot/observations', PivotObservation)
        self.wait_connected(accepted.sub)
        r = self.add(observation())
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.estimate.observations_used, 1)
        self.assertGreater(r.estimate.mu, 0.0)
        self.assertGreater(r.estimate.xi, 0.0)
        self.assertLess(r.estimate.mu, 0.05, 'one fast pivot must pull mu far down from the wrong 0.1')
        self.assertIn('unconstrained', r.estimate.message)  # one observation, two unknowns
        self.assertFalse(r.estimate.identified)
        m = friction.wait_for(lambda m: m.observations_used == 1)
        self.assertIsNotNone(m, '/pivot/friction not updated')
        self.assertAlmostEqual(m.mu, r.estimate.mu)
        o = accepted.wait_for(lambda o: abs(o.observed_angle - 0.554) < 1e-12)
        self.assertIsNotNone(o, 'accepted observation not republished on /pivot/observations')
        friction.close()
        accepted.close()

    def test_the_grasps_finger_error_weighs_the_observations(self):
        # The executor's /pivot/grasp says the gripper's rests show 0.3 mm of finger error per go
        # (configured 0.1 mm): the estimate is refitted with it and its covariance grows; back at 0
        # (as configured) the first fit returns.
        # One pivot at the widest grip, where the finger error moves the landing most.
        self.assertTrue(self.add(observation(distance=0.0187, observed=1.2)).success)
        friction = Latest('/pivot/friction', FrictionEstimate)
        believed = friction.wait_for(lambda m: m.observations_used == 1)
        self.assertIsNotNone(believed)
        grasp = rospy.Publisher('/pivot/grasp', Grasp, queue_size=1, latch=True)
        self.wait_connected(grasp)
        try:
            grasp.publish(Grasp(finger_sigma=3e-4))
            wider = friction.wait_for(lambda m: m.header.stamp > believed.header.stamp and
                                      m.covariance[0] > believed.covariance[0] * 1.01)
            self.assertIsNotNone(wider, "/pivot/friction not refitted with the grasp's finger error")
        finally:
            grasp.publish(Grasp(finger_sigma=0.0))
        back = friction.wait_for(lambda m: abs(m.covariance[0] - believed.covariance[0]) <= 1e-3 * believed.covariance[0]
                                 and m.header.stamp > wider.header.stamp)
        self.assertIsNotNone(back, 'the configured finger error not restored')
        friction.close()
        grasp.unregister()

    def test_the_stops_split_changes_the_fit_and_a_bad_one_is_refused(self):
        # A pivot whose stop ran partly along the tool (stop_along_share, a downward pivot's ~0.8)
        # is predicted to go further down, so the same landing means more friction than with the
        # whole push across the tool (both shares 0, what a client that sends none gets).
        def fit(turn, along):
            self.assertTrue(self.reset(0.0, 0.0).success)
            o = observation(start=1.2, velocity=-21.0, observed=0.65)
            o.stop_deceleration = 1100.0
            o.stop_turn_share = turn
            o.stop_along_share = along
            r = self.add(o)
            self.assertTrue(r.success, r.message)
            return r.estimate
        across = fit(0.0, 0.0)
        split = fit(0.27, 0.8)
        self.assertTrue(split.mu > across.mu * 1.005 or split.xi > across.xi * 1.005,
                        'the split did not change the fit: %r' % ((split.mu, split.xi, across.mu, across.xi),))
        for turn, along in ((float('nan'), 0.0), (0.0, 40.0)):
            before = fit(0.27, 0.8)
            o = observation(start=1.2, velocity=-21.0, observed=0.65)
            o.stop_turn_share = turn
            o.stop_along_share = along
            r = self.add(o)
            self.assertFalse(r.success, (turn, along))
            self.assertIn('stop shares', r.message)
            self.assertEqual(r.estimate.observations_used, before.observations_used)

    def test_bad_observations_are_refused_and_change_nothing(self):
        # (A negative theta_dot_0 is a downward pivot, valid; beyond the velocity limit it is not.)
        before = self.add(observation()).estimate
        bad = [observation(velocity=float('nan')), observation(start=float('inf')),
               observation(distance=0.0189), observation(distance=0.0), observation(distance=-0.01),
               observation(velocity=0.0), observation(velocity=-1e6), observation(gravity=20.0),
               observation(weight=-1.0), observation(observed=float('inf'))]
        for o in bad:
            r = self.add(o)
            self.assertFalse(r.success, 'accepted %s' % o)
            self.assertIn('invalid observation', r.message)
            self.assertEqual(r.estimate.mu, before.mu)
            self.assertEqual(r.estimate.xi, before.xi)
            self.assertEqual(r.estimate.observations_used, 1)
            self.assertEqual(r.estimate.observations_rejected, 0)

    def test_uninformative_observations_are_rejected_with_a_reason_and_counted(self):
        before = self.add(observation()).estimate
        cases = [(observation(observed=float('nan')), 'NaN'),
                 (observation(start=0.3, observed=0.3005), 'did not move'),
                 (observation(start=0.3, observed=0.1), 'backwards')]
        for count, (o, reason) in enumerate(cases, start=1):
            r = self.add(o)
            self.assertFalse(r.success)
            self.assertIn('rejected', r.message)
            self.assertIn(reason, r.message)
            self.assertEqual(r.estimate.observations_rejected, count)
            self.assertEqual(r.estimate.mu, before.mu)
            self.assertEqual(r.estimate.observations_used, 1)

    def test_resets(self):
        used = self.add(observation()).estimate
        for mu, xi in [(0.006, 0.0), (0.0, 12.0), (-0.006, 12.0), (float('nan'), 12.0), (0.006, 1e7)]:
            r = self.reset(mu, xi)
            self.assertFalse(r.success, 'reset (%g, %g) accepted' % (mu, xi))
            self.assertIn('refused', r.message)
            self.assertEqual(r.estimate.observations_used, 1)
            self.assertEqual(r.estimate.mu, used.mu)
        r = self.reset(0.006, 12.0)
        self.assertTrue(r.success, r.message)
        self.assertAlmostEqual(r.estimate.mu, 0.006)
        self.assertAlmostEqual(r.estimate.xi, 12.0)
        self.assertEqual(r.estimate.observations_used, 0)
        r = self.reset(0.0, 0.0)
        self.assertAlmostEqual(r.estimate.mu, 0.1)

    def test_replayed_observations_are_fitted(self):
        friction = Latest('/pivot/friction', FrictionEstimate)
        replay = self.replay_service()
        r = replay([observation(), observation(distance=0.0187, observed=0.772)])
        self.assertTrue(r.success, r.message)
        self.assertEqual((r.used, r.refused), (2, 0), r.message)
        self.assertEqual(r.estimate.observations_used, 2)
        m = friction.wait_for(lambda m: m.observations_used == 2)
        self.assertIsNotNone(m, 'replayed observations not published')
        self.assertLess(m.mu, 0.02)
        # Two finger distances separate the viscous from the Coulomb friction.
        self.assertTrue(m.identified, m.message)
        friction.close()

    def test_a_2000_observation_replay_uses_every_one_or_counts_it(self):
        # The replay: 2000 observations; a topic with a queue of 100 used 624 of them.
        good = []
        for i in range(2000):
            noise = 0.01 * math.sin(1.7 * i)  # deterministic, +-0.01 rad
            if i % 2:
                good.append(observation(distance=0.0187, observed=0.772 + noise))
            else:
                good.append(observation(observed=0.554 + noise))
        r = self.replay_service()(good)
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.used, 2000, r.message)
        self.assertEqual(r.refused, 0, r.reasons[:3])
        self.assertEqual(r.estimate.observations_used, 2000)
        self.assertLess(abs(r.estimate.mu - 0.00568) / 0.00568, 0.3, r.estimate.message)
        # A batch with absurd entries among good ones: each refused one is counted with its index.
        self.reset(0.0, 0.0)
        mixed = good[:10] + [observation(velocity=1e6), observation(observed=1e300), observation(weight=1e300),
                             observation(observed=float('nan'))]
        r = self.replay_service()(mixed)
        self.assertEqual((r.used, r.refused), (10, 4), r.message)
        self.assertEqual([x.split(':')[0] for x in r.reasons], ['10', '11', '12', '13'])
        self.assertIn('exceeds the configured limit', r.reasons[0])
        self.assertTrue(r.success, r.message)

    def test_absurd_observations_are_refused_and_change_nothing(self):
        # Finite but physically impossible: the configured limits (estimator.yaml, robot.yaml).
        before = self.add(observation()).estimate
        cases = [(observation(velocity=1e6), 'exceeds the configured limit'),
                 (observation(observed=1e300), 'outside the measurable range'),
                 (observation(observed=1000.0), 'outside the measurable range'),
                 (observation(start=-50.0, observed=-49.0), 'start angle'),
                 (observation(weight=1e300), 'weight must lie in'),
                 (observation(distance=0.0155), "gripper's range")]
        for o, reason in cases:
            r = self.add(o)
            self.assertFalse(r.success, 'accepted %s' % o)
            self.assertIn('invalid observation', r.message)
            self.assertIn(reason, r.message)
            self.assertEqual(r.estimate.mu, before.mu)
            self.assertEqual(r.estimate.xi, before.xi)
            self.assertEqual(r.estimate.rms, before.rms)
            self.assertTrue(r.estimate.converged)
            self.assertEqual(r.estimate.observations_used, 1)
        # The next good observations still move the estimate, toward the paper's friction.
        r = self.add(observation(distance=0.0187, observed=0.772))
        self.assertTrue(r.success, r.message)
        self.assertLess(r.estimate.mu, 0.02, r.message)
        self.assertTrue(math.isfinite(r.estimate.rms))

    def test_a_stored_absurd_observation_is_refused_at_load_naming_the_line(self):
        ns = '/absurdfile'
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder, True)
        path = os.path.join(folder, 'friction.yaml')
        with open(path, 'w') as f:
            f.write('prior: {mu: 0.1, xi: 1}\nobservations:\n'
                    '  - {start_angle: 0, initial_velocity: 21, finger_distance: 0.0171, gravity: 0, '
                    'gravity_direction: 0, observed_angle: 0.554, weight: 1}\n'
                    '  - {start_angle: 0, initial_velocity: 1000000, finger_distance: 0.0171, gravity: 0, '
                    'gravity_direction: 0, observed_angle: 0.554, weight: 1}\n')
        copy_params('/pivot', ns)
        rospy.set_param(ns + '/friction_estimator/observations_file', path)
        proc = start_node(ns)
        try:
            out, err = proc.communicate(timeout=30.0)
        except subprocess.TimeoutExpired:
            stop_node(proc)
            self.fail('the node started from a file with a 1e6 rad/s observation')
        self.assertEqual(proc.returncode, 1)
        output = out.decode() + err.decode()
        self.assertIn(path + ':4: observation refused: initial velocity', output)
        with open(path) as f:
            self.assertIn('1000000', f.read(), 'the refused file was overwritten')

    def replay_service(self):
        rospy.wait_for_service('/pivot/replay_observations', timeout=TIMEOUT)
        return rospy.ServiceProxy('/pivot/replay_observations', ReplayObservations)

    def test_observations_survive_a_restart(self):
        ns = '/persist'
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder, True)
        path = os.path.join(folder, 'friction.yaml')
        copy_params('/pivot', ns)
        rospy.set_param(ns + '/friction_estimator/observations_file', path)
        proc = start_node(ns)
        try:
            rospy.wait_for_service(ns + '/add_observation', timeout=TIMEOUT)
            add = rospy.ServiceProxy(ns + '/add_observation', AddObservation)
            add(observation())
            r = add(observation(distance=0.0187, observed=0.772))
            self.assertTrue(r.success, r.message)
            before = r.estimate
        finally:
            stop_node(proc)
        with open(path) as f:
            stored = yaml.safe_load(f)
        self.assertEqual(len(stored['observations']), 2)
        self.assertAlmostEqual(stored['prior']['mu'], 0.1)
        proc = start_node(ns)
        try:
            friction = Latest(ns + '/friction', FrictionEstimate)
            m = friction.wait_for(lambda m: m.observations_used == 2)
            friction.close()
            self.assertIsNotNone(m, 'the restarted node did not restore the observations')
            self.assertAlmostEqual(m.mu / before.mu, 1.0, places=6)
            self.assertAlmostEqual(m.xi / before.xi, 1.0, places=4)
        finally:
            stop_node(proc)

    def test_a_bad_parameter_stops_the_node_naming_it(self):
        ns = '/badparam'
        copy_params('/pivot', ns)
        rospy.set_param(ns + '/friction_estimator/loss/type', 'tukey')
        proc = start_node(ns)
        try:
            out, err = proc.communicate(timeout=30.0)
        except subprocess.TimeoutExpired:
            stop_node(proc)
            self.fail('the node did not exit on a bad parameter')
        self.assertEqual(proc.returncode, 1)
        output = out.decode() + err.decode()
        self.assertIn('loss/type', output)
        self.assertIn('tukey', output)

    def wait_connected(self, endpoint):
        deadline = time.time() + TIMEOUT
        while endpoint.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreater(endpoint.get_num_connections(), 0, 'no connection to the node')


if __name__ == '__main__':
    rospy.init_node('test_friction_estimator_node')
    rostest.rosrun(PKG, 'friction_estimator_node', FrictionEstimatorNodeTest)
