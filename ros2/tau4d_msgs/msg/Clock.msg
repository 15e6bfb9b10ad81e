# The fleet's lockstep clock (topic /tau4d/clock): every live agent's broadcast of `round` is out;
# `gone` lists the UAVs whose agents are not (killed), predicted from now on.

builtin_interfaces/Time stamp  # mission time of the round
uint64 mission
uint32 round
float64 time                   # s
uint32[] gone
