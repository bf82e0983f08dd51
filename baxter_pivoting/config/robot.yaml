# The robot side shared by the simulated Baxter and the executor (loaded into /pivot).
# Electric gripper, extended_narrow fingers: each percent of Baxter's gripper position widens the
# finger separation by 0.4167 mm (2 x 0.020833 m stroke over 100 %). closed_distance is the
# separation at 0 %: 16 mm (the inner-face gap of extended_narrow slot 2, paddle tips), so the
# paper's working range d = 17.1 .. 18.7 mm lies at 2.6 .. 6.5 %, and d0 = 18.9 mm at 7.0 %.
#   d = closed_distance + percent * metres_per_percent
gripper:
  closed_distance: 0.016      # m at position 0 %
  metres_per_percent: 0.0004167
base_frame: base              # root of /robot_description
pivot_frame: pivot            # fixed to <side>_gripper at the finger contact point (launch/pivot_frames.launch)
