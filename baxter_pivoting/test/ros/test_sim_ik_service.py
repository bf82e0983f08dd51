#!/usr/bin/python3
"""sim_baxter's /ExternalTools/<side>/PositionKinematicsNode/IKService called the way Rethink's
baxter_examples/scripts/ik_service_client.py calls it (result_type decoded from uint8[] with
struct.unpack): its two example poses come back valid, and the arm commanded to the answer in
position mode puts /robot/limb/<side>/endpoint_state at the pose (1 mm, 0.01 rad); an unreachable
pose is invalid; SEED_USER answers from the given seed (result_type 1), SEED_CURRENT from the joints
now (2), SEED_NS_MAP from the nullspace setpoints (3); one request with several poses gets one
answer per pose, and bad poses or seeds make only their own answer invalid."""
import math
import struct
import threading
import unittest

import rospy
import rostest
from baxter_core_msgs.msg import EndpointState, JointCommand
from baxter_core_msgs.srv import SolvePositionIK, SolvePositionIKRequest
from geometry_msgs.msg import Point, Pose, PoseStamped, Quaternion
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Header

from ros_wait import wait_until

PKG = 'baxter_pivoting'
JOINTS = ('s0', 's1', 'e0', 'e1', 'w0', 'w1', 'w2')
# ik_service_client.py's poses.
EXAMPLES = {
    'left': ((0.657579481614, 0.851981417433, 0.0388352386502),
             (-0.366894936773, 0.885980397775, 0.108155782462, 0.262162481772)),
    'right': ((0.656982770038, -0.852598021641, 0.0388609422173),
              (0.367048116303, 0.885911751787, -0.108908281936, 0.261868353356)),
}


def stamped(position, orientation, frame='base'):
    return PoseStamped(header=Header(stamp=rospy.Time.now(), frame_id=frame),
                       pose=Pose(position=Point(*position), orientation=Quaternion(*orientation)))


def angle_between(q1, q2):
    dot = abs(sum(a * b for a, b in zip(q1, q2)))
    return 2.0 * math.acos(min(1.0, dot))


class SimIkService(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.endpoint = {}
        cls.joints = {}
        cls.services, cls.command_pubs = {}, {}
        cls.subs = [rospy.Subscriber('/robot/joint_states', JointState, cls._on_joints, queue_size=5)]
        for side in ('left', 'right'):
            name = 'ExternalTools/' + side + '/PositionKinematicsNode/IKService'  # as the client names it
            rospy.wait_for_service(name, 20.0)
            cls.services[side] = rospy.ServiceProxy(name, SolvePositionIK)
            cls.subs.append(rospy.Subscriber('/robot/limb/%s/endpoint_state' % side, EndpointState,
                                             lambda m, s=side: cls._on_endpoint(s, m), queue_size=5))
            cls.command_pubs[side] = rospy.Publisher('/robot/limb/%s/joint_command' % side, JointCommand,
                                                     queue_size=1)
            # Full speed, so that the moves take seconds (latched, like baxter_interface's).
            rospy.Publisher('/robot/limb/%s/set_speed_ratio' % side, Float64, queue_size=1,
                            latch=True).publish(Float64(1.0))
        wait_until(lambda: len(cls.endpoint) == 2 and len(cls.joints) == 2, 'endpoint and joint states', 20.0,
                   cls.lock)

    @classmethod
    def _on_endpoint(cls, side, msg):
        with cls.lock:
            cls.endpoint[side] = msg

    @classmethod
    def _on_joints(cls, msg):
        pos = dict(zip(msg.name, msg.position))
        with cls.lock:
            for side in ('left', 'right'):
                names = ['%s_%s' % (side, j) for j in JOINTS]
                if all(n in pos for n in names):
                    cls.joints[side] = [pos[n] for n in names]

    def call(self, side, poses, seeds=(), mode=SolvePositionIKRequest.SEED_AUTO):
        req = SolvePositionIKRequest()
        req.pose_stamp = list(poses)
        req.seed_angles = list(seeds)
        req.seed_mode = mode
        resp = self.services[side](req)
        # rospy gives uint8[] as bytes: decoded as ik_service_client.py does.
        types = struct.unpack('<%dB' % len(resp.result_type), resp.result_type)
        self.assertEqual(len(resp.joints), len(req.pose_stamp))
        self.assertEqual(len(resp.isValid), len(req.pose_stamp))
        self.assertEqual(len(types), len(req.pose_stamp))
        for joints, valid, t in zip(resp.joints, resp.isValid, types):
            self.assertEqual(list(joints.name), ['%s_%s' % (side, j) for j in JOINTS])
            self.assertEqual(bool(valid), t != resp.RESULT_INVALID)
            self.assertEqual(len(joints.position), 7 if valid else 0)
        return resp, types

    def endpoint_pose(self, side):
        with self.lock:
            p = self.endpoint[side].pose
        return (p.position.x, p.position.y, p.position.z), (p.orientation.x, p.orientation.y, p.orientation.z,
                                                            p.orientation.w)

    def current(self, side):
        with self.lock:
            return list(self.joints[side])

    def move_to(self, side, joint_state, position, orientation):
        """Position mode to the answer, re-sent at 50 Hz like baxter_interface, until the joints are
        there (1e-3 rad); then the endpoint must be at the pose."""
        cmd = JointCommand(mode=JointCommand.POSITION_MODE, names=list(joint_state.name),
                           command=list(joint_state.position))
        deadline = rospy.get_time() + 30.0
        arrived = False
        while not rospy.is_shutdown() and rospy.get_time() < deadline and not arrived:
            self.command_pubs[side].publish(cmd)
            arrived = max(abs(a - b) for a, b in zip(self.current(side), joint_state.position)) < 1e-3
            rospy.sleep(0.02)
        self.assertTrue(arrived, '%s: the arm did not reach the answer in position mode' % side)
        rospy.sleep(0.1)  # an endpoint_state of the joints at rest
        p, q = self.endpoint_pose(side)
        err = (math.sqrt(sum((a - b) ** 2 for a, b in zip(p, position))), angle_between(q, orientation))
        print('sim_ik_service: %s endpoint %.2e m, %.2e rad from the pose' % (side, err[0], err[1]))
        self.assertLess(err[0], 1e-3, '%s: the endpoint is not at the pose' % side)
        self.assertLess(err[1], 0.01, '%s: the endpoint is not at the orientation' % side)

    def test_1_client_example_poses_are_valid_and_reached(self):
        for side in ('left', 'right'):
            position, orientation = EXAMPLES[side]
            resp, types = self.call(side, [stamped(position, orientation)])
            self.assertTrue(resp.isValid[0], '%s example pose invalid' % side)
            self.assertIn(types[0], (SolvePositionIKRequest.SEED_USER, SolvePositionIKRequest.SEED_CURRENT,
                                     SolvePositionIKRequest.SEED_NS_MAP))
            self.assertNotEqual(types[0], SolvePositionIKRequest.SEED_USER)  # no seed was given
            print('sim_ik_service: %s example solved from seed type %d: %s' %
                  (side, types[0], ', '.join('%.3f' % x for x in resp.joints[0].position)))
            self.move_to(side, resp.joints[0], position, orientation)

    def test_2_unreachable_pose_is_invalid(self):
        position, orientation = EXAMPLES['left']
        far = (position[0] + 3.0, position[1], position[2])
        for mode in (SolvePositionIKRequest.SEED_AUTO, SolvePositionIKRequest.SEED_CURRENT,
                     SolvePositionIKRequest.SEED_NS_MAP):
            resp, types = self.call('left', [stamped(far, orientation)], mode=mode)
            self.assertFalse(resp.isValid[0])
            self.assertEqual(types[0], resp.RESULT_INVALID)

    def test_3_seed_modes(self):
        side = 'right'
        position, orientation = self.endpoint_pose(side)
        now = self.current(side)
        seed = JointState(name=['%s_%s' % (side, j) for j in JOINTS], position=now)
        here = stamped(position, orientation)
        _, types = self.call(side, [here], seeds=[seed], mode=SolvePositionIKRequest.SEED_USER)
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_USER)
        _, types = self.call(side, [here], seeds=[seed])  # auto: the user seed first
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_USER)
        _, types = self.call(side, [here])  # auto without a seed: the joints now
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_CURRENT)
        _, types = self.call(side, [here], seeds=[seed], mode=SolvePositionIKRequest.SEED_CURRENT)
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_CURRENT)
        _, types = self.call(side, [stamped(*EXAMPLES[side])], mode=SolvePositionIKRequest.SEED_NS_MAP)
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_NS_MAP)
        # SEED_USER without a seed has nothing to try.
        resp, types = self.call(side, [here], mode=SolvePositionIKRequest.SEED_USER)
        self.assertEqual(types[0], resp.RESULT_INVALID)
        # A seed in another order, with the other limb's joints too (a whole joint_states): by name.
        other = ['left_%s' % j for j in JOINTS]
        mixed = JointState(name=other + list(reversed(seed.name)), position=[0.0] * 7 + list(reversed(now)))
        resp, types = self.call(side, [here], seeds=[mixed], mode=SolvePositionIKRequest.SEED_USER)
        self.assertEqual(types[0], SolvePositionIKRequest.SEED_USER)
        for a, b in zip(resp.joints[0].position, now):
            self.assertAlmostEqual(a, b, delta=0.01)  # already there: the seed is the answer

    def test_4_several_poses_and_bad_input(self):
        side = 'left'
        position, orientation = EXAMPLES[side]
        far = (position[0] + 3.0, position[1], position[2])
        good_seed = JointState(name=['%s_%s' % (side, j) for j in JOINTS], position=self.current(side))
        poses = [
            stamped(position, orientation),                          # valid
            stamped(far, orientation),                               # unreachable
            stamped((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), frame='left_gripper'),  # where the gripper is: tf
            stamped((float('nan'), 0.0, 0.0), orientation),          # not finite
            stamped(position, (0.0, 0.0, 0.0, 0.0)),                 # no orientation
            stamped(position, orientation, frame='no_such_frame'),   # tf does not know it
            stamped(position, (2.0 * orientation[0], 2.0 * orientation[1], 2.0 * orientation[2],
                               2.0 * orientation[3])),               # normalised: valid
            stamped(position, orientation),                          # a seed with an unknown joint
        ]
        bad_seed = JointState(name=list(good_seed.name[:6]) + ['left_w3'], position=list(good_seed.position))
        seeds = [JointState()] * 7 + [bad_seed]
        start = rospy.get_time()
        resp, types = self.call(side, poses, seeds=seeds)
        took = rospy.get_time() - start
        print('sim_ik_service: %d poses answered in %.3f s: %s' % (len(poses), took, list(types)))
        self.assertEqual([bool(v) for v in resp.isValid], [True, False, True, False, False, False, True, False])
        self.assertEqual(types[2], SolvePositionIKRequest.SEED_CURRENT)  # the gripper is there now
        for a, b in zip(resp.joints[2].position, self.current(side)):
            self.assertAlmostEqual(a, b, delta=0.01)
        self.assertLess(took, 5.0)
        # A seed whose names and positions differ in length: that pose alone is invalid.
        short = JointState(name=list(good_seed.name), position=list(good_seed.position[:6]))
        resp, types = self.call(side, [stamped(position, orientation)] * 2, seeds=[short, good_seed])
        self.assertEqual([bool(v) for v in resp.isValid], [False, True])
        # An empty request gets an empty answer.
        resp, types = self.call(side, [])
        self.assertEqual(len(resp.joints), 0)


if __name__ == '__main__':
    rospy.init_node('test_sim_ik_service')
    rostest.rosrun(PKG, 'sim_ik_service', SimIkService)
