# How the tool is held, as the executor believes it (published latched on /pivot/grasp): the grasp
# offset r (pivot point to centre of mass) from the tag's place on the tool, and the tool's thickness
# at the grasp d0 from where the fingers' force rises; each from the measurement once it is trusted
# and differs from the configuration by more than its noise, else the configuration
# (config/tool.yaml). The planner and the envelope plan with it; each observation carries it.
Header header
float64 radius               # m, r in use
float64 radius_sigma         # m, its standard uncertainty (0 when configured)
string radius_source         # "measured" | "configured"
float64 d0                   # m, finger distance at first contact in use
float64 d0_sigma             # m (0 when configured)
string d0_source             # "measured" | "configured"
float64 measured_radius      # m, the last trusted measurement (NaN: none yet)
float64 measured_d0          # m (NaN: none yet)
float64 finger_sigma         # m, the finger error per go the gripper's rests show when it refutes the
                             # configured /pivot/finger_sigma (0: as configured); the friction
                             # estimator weighs its observations with the larger of the two
string message               # why a measurement is not used, or what changed
