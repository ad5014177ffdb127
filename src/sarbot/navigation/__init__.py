"""Navigation (SPEC §4): WGS-84 ↔ ENU, NMEA 0183, waypoints, A* on an ENU occupancy grid."""
