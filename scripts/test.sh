#!/usr/bin/env bash
# Set up (with test dependencies) and run the whole test suite.
# Real data in ../shared (or $SARBOT_SHARED) is used when present; tests that need
# it skip with the reason otherwise. Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --test
export MUJOCO_GL=${MUJOCO_GL:-egl}
set +e
.venv/bin/python -m pytest "$@"
rc=$?
set -e
if [ "$rc" = 5 ]; then
  echo "sarbot tests: pytest collected no tests — that is a failure, not a pass" >&2
  exit 1
fi
exit "$rc"
