"""sarbot: a semi-autonomous search-and-rescue ground robot stack.

Frames and units follow REP 103 / REP 105: SI units, radians, x forward / y left /
z up, map → odom → base_link; image coordinates have their origin top-left.
"""

__version__ = "0.1.0"
