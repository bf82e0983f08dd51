# The current estimate of the pivot's friction (paper Eq. 4): published latched on /pivot/friction.
Header header
float64 mu                   # viscous coefficient, N m s/rad
float64 xi                   # Coulomb coefficient times stiffness, N/rad (torque per metre of squeeze)
float64[4] covariance        # covariance of (mu, xi), row-major 2x2
float64 rms                  # residual RMS of the fit, rad
uint32 observations_used
uint32 observations_rejected
bool converged
bool identified              # the observations alone fix both mu and xi (else the prior decides one
                             # direction, named in message): worth varying the finger distance
string message               # e.g. which direction is unconstrained by the data
float64 xi_coulomb_only      # N: the xi that explains the observations best with mu at its lower bound (the
                             # prior's xi without any): the planner bounds a not identified estimate's first
                             # steps by it (docs/model.md, "The MuJoCo world"); 0 = unknown, the estimate's xi
