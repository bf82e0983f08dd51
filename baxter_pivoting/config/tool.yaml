# The held tool and the robot side: shared by every node, loaded into the /pivot namespace
# (rosparam command="load" ns="/pivot"). Defaults are the paper's tool (Table I).
side: left                  # arm holding the tool: left | right
tool:
  inertia: 0.000057248      # I about the centre of mass, kg m^2
  mass: 0.024               # m, kg
  radius: 0.084             # r, pivot point to centre of mass, m
  d0: 0.0189                # finger distance at first contact (zero squeeze), m
  static_friction: 0.0      # gamma, holding torque gamma (d0 - d); 0 = equal to xi
# Friction the planner uses until the estimator publishes /pivot/friction, and the estimator's
# prior. The paper's pre-estimated values; the demo starts from its wrong guess (mu 0.1, xi 1).
initial_friction:
  mu: 0.00568               # viscous, N m s / rad
  xi: 11.976                # Coulomb x stiffness, N
