# The pivot planner (private parameters of node /pivot/planner; launch/planner.launch).
# Defaults: both directions up to the paper's 21 rad/s (Figs. 7-9), within the arm's velocity envelope; the paper's
# first set-up (Sec. V-B, 36 states x 380 actions, 0..15 rad/s) is config/planner_v15.yaml. delta 0.1 rad.
# Its tool-angle and velocity grids are the shared /pivot/grid/* (config/tool.yaml).
method: dp                  # default solver: dp (exact dynamic programming) | q_learning (the paper's)
finger_distances: [0.0171, 0.0175, 0.0179, 0.0183, 0.0187]   # m, each < tool/d0
tolerance: 0.1              # delta of Eq. 9, rad: the goal is |theta - target| <= delta
integration:                # the dynamics core's RK4, used only with in-plane gravity (horizontal: closed form)
  max_step: 0.02            # s
  relative_step: 0.5        # fraction of J / mu
  max_time: 3.0             # s; a tool still moving then is a failure
q_learning:                 # PyBrain's Q(alpha, gamma) and EpsilonGreedyExplorer(epsilon, decay)
  alpha: 0.5
  gamma: 0.99
  epsilon: 0.3
  epsilon_decay: 0.9999     # epsilon is multiplied by this after every action
  iterations_per_episode: 50
  max_episodes: 1000        # episodes trained per (target, tolerance, start state)
  initial_value: 1.0        # Q table before learning (PyBrain's examples: initialize(1.), optimistic)
  seed: 1
noise:                      # actuation noise (Sec. III-D) for the robust choice and success_probability
  velocity_sigma: 0.05      # executed velocity = alpha x commanded, alpha ~ N(1, velocity_sigma)
                            # the finger error is the shared /pivot/finger_sigma (config/tool.yaml)
  samples: 5                # Gauss-Hermite nodes per dimension where the landing angle is evaluated
                            # (samples^2 pivots per action), integrated between them; the loss of
                            # contact (d + error >= d0) is counted exactly, not sampled
  keep_tool_first: true     # dp: a plan whose every grip stays within /pivot/max_contact_loss comes before a shorter
                            # one that does not, when it fits the request's max_steps (the executor: the
                            # attempts left). 0 -> 0.79 rad at the paper's friction then takes 2 steps at
                            # 18.3 mm, not 1 at 18.7 (a 2.3 % loss; > 50 % with fingers 0.2 mm wider than
                            # configured), unless the goal allows one attempt. false: the shortest plan first
gravity:                    # in-plane gravity used when a request's gravity is NaN
  g_p: 0.0                  # m/s^2 (0 = horizontal plane, as in the paper's first experiment)
  direction: 0.0            # rad, in the pivot frame (0 = Eq. 5)
coulomb_bound: false        # true: while the estimate is not identified, the first step lands inside the state grid
                            # under the Coulomb-only model too (mu -> 0, the estimate's xi): measurable whatever mu is.
                            # Off by default: in the analytic world it costs Fig. 9 an attempt and Fig. 6 from a known
                            # prior its one-shot goals; the MuJoCo world's Fig. 9 needs it (e2e_mujoco_fig9)
coulomb_bound_margin: 0.0   # rad beyond the state grid that landing may go (the estimator measures limits/angle_margin,
                            # 1 rad, beyond it); 0: inside the grid, where the next plan can start (at 0.75 the envelope
                            # could not bring the tool back from 2.1 rad in 2 of 10 Coulomb-only runs)
max_cached_models: 8        # transition tables kept at once (one per gravity in use)
