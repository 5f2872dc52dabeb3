# The Pioneer's bumper switches, as RosAria's rosaria/BumperState: element i
# is bumper i of the front or rear ring (from the SIP's STALL_AND_BUMPERS word).
Header header
bool[] front_bumpers
bool[] rear_bumpers
