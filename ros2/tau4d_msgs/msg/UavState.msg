# One UAV's broadcast of one round (topic /tau4d/state): its state at the round's grid point, its
# plan, and the decision it made at the previous grid point. ENU, metres, seconds.

builtin_interfaces/Time stamp  # mission time of the state
uint64 mission                 # the fleet run it belongs to
uint32 uav                     # index in the scenario
uint32 round                   # grid point (0: "ready", at the start state)
float64 time                   # s, mission time of the state
float64[3] position            # m
float64[3] velocity            # m/s
float64[3] acceleration        # m/s^2
float64[3] k                   # executed coupling coefficients
float64 plan_start_time        # the plan: I-tau-G from this state ...
float64[3] plan_start_position
float64[3] plan_start_velocity
float64 plan_goal_time         # ... to this waypoint ...
float64[3] plan_goal_position
float64[3] plan_goal_velocity
float64[3] plan_k              # ... with these coefficients (as asked for)
bool decided                   # a decision at the previous grid point (the fields below)
float64 decision_time
float64[3] decision_k
int32 group_size
float64 decision_seconds       # wall time of the decision
int32 fallback_axes
int32 evaluations
float64 constraint_violation
bool feasible
uint8 stop
