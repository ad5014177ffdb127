"""The operator's station: victim reports kept in SQLite, the robot's live state over the bus, the console.

``store`` (SQLite, survives restarts: reports, the operator's decisions, the mission's state and
switches), ``bridge`` (bus → latest state and store; asks the robot for every report, its waypoint
list and mission state at start and again periodically; the operator's commands → the robot's
typed messages), ``commands`` (what the console may send, checked before anything goes on the bus),
``server`` (FastAPI on uvicorn, token required: the console page, its WebSocket, the camera image,
the exports), ``background`` (the site's top-down picture under the map, with its bounds in the map
frame). The page's files are in ``web/``; its libraries (Leaflet, uPlot) are vendored from npm in
``web/vendor/`` (``scripts/vendor-web.sh``).
"""
