#!/usr/bin/python3
"""scripts/plot_attempts: the PNGs from an attempt CSV, attempt axes with whole-number ticks only,
friction axes at least 20 % of the value wide and without an offset (an estimate that barely moves
was drawn as +-0.2 % of itself), the world's mu and xi drawn when given, a CSV without the executor's
columns refused with exit status 1."""
import csv
import importlib.machinery
import importlib.util
import os
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rospkg  # noqa: E402
import rospy  # noqa: E402
import rostest  # noqa: E402

PKG = 'baxter_pivoting'


def load_script():
    path = os.path.join(rospkg.RosPack().get_path(PKG), 'scripts', 'plot_attempts')
    loader = importlib.machinery.SourceFileLoader('plot_attempts', path)
    spec = importlib.util.spec_from_loader('plot_attempts', loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


class PlotAttempts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.m = load_script()
        cls.dir = tempfile.mkdtemp()
        cls.csv = os.path.join(cls.dir, 'attempts.csv')
        with open(cls.csv, 'w', newline='') as f:
            w = csv.writer(f)
            w.writerow(cls.m.FIELDS)
            for goal, target, angles in (('g1', 0.79, (0.3, 0.7, 0.8)), ('g2', 0.05, (0.06,)), ('g3', 0.79, (0.77,))):
                for k, a in enumerate(angles, 1):
                    w.writerow([goal, k, target, 0.05, 0.0, 10.0, 0.0183, 0.0, a - 0.01, a,
                                0.00568 + 1e-7 * k, 11.976 + 1e-4 * k, int(abs(a - target) <= 0.05)])

    def test_writes_the_figures(self):
        out = os.path.join(self.dir, 'out')
        status = self.m.main(['plot_attempts', self.csv, '--out', out, '--fig9', '--world-mu', '0.00568',
                              '--world-xi', '11.976'])
        self.assertEqual(status, 0)
        for name in ('outcomes.png', 'estimation.png', 'fig9.png'):
            path = os.path.join(out, name)
            self.assertTrue(os.path.getsize(path) > 1000, name)

    def test_attempt_ticks_are_whole_numbers(self):
        fig, ax = plt.subplots()
        ax.plot([1, 2, 3], [0.3, 0.7, 0.8])
        self.m.attempt_axis(ax)
        fig.canvas.draw()
        ticks = [t for t in ax.get_xticks() if ax.get_xlim()[0] <= t <= ax.get_xlim()[1]]
        self.assertTrue(ticks)
        self.assertTrue(all(float(t).is_integer() for t in ticks), ticks)
        plt.close(fig)

    def test_a_steady_estimate_is_not_magnified(self):
        fig, ax = plt.subplots()
        values = [11.976, 11.97601, 11.97602]
        ax.plot([1, 2, 3], values)
        self.m.value_axis(ax, values)
        fig.canvas.draw()
        lo, hi = ax.get_ylim()
        self.assertGreaterEqual(hi - lo, 0.2 * 11.976 - 1e-9)
        self.assertLess(lo, min(values))
        self.assertGreater(hi, max(values))
        self.assertEqual(ax.yaxis.get_major_formatter().get_offset(), '', 'the axis uses an offset')
        plt.close(fig)

    def test_a_moving_estimate_keeps_its_range(self):
        fig, ax = plt.subplots()
        values = [1.0, 4.0, 11.0]
        self.m.value_axis(ax, values)
        lo, hi = ax.get_ylim()
        self.assertLessEqual(lo, 1.0)
        self.assertGreaterEqual(hi, 11.0)
        plt.close(fig)

    def test_the_world_is_drawn(self):
        fig, ax = plt.subplots()
        self.m.world_line(ax, 11.976, 'k', 'world xi')
        self.assertEqual([l.get_label() for l in ax.get_lines()], ['world xi'])
        self.m.world_line(ax, None, 'k', 'world xi')
        self.assertEqual(len(ax.get_lines()), 1)
        plt.close(fig)

    def test_a_foreign_csv_is_refused(self):
        bad = os.path.join(self.dir, 'bad.csv')
        with open(bad, 'w') as f:
            f.write('a,b\n1,2\n')
        self.assertEqual(self.m.main(['plot_attempts', bad, '--out', os.path.join(self.dir, 'bad')]), 1)


if __name__ == '__main__':
    rospy.init_node('test_plot_attempts', anonymous=True)
    rostest.rosrun(PKG, 'plot_attempts', PlotAttempts)
