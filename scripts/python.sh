# SPDX-License-Identifier: MIT
# Sourced by the shell scripts that run Python: sets $python to the interpreter for the plotting and
# helper scripts, chosen as demcp chooses its own: $DEMCP_PYTHON when set, else /usr/bin/python3
# (Debian's numpy and matplotlib are installed for it; CMake prefers it too, cmake/install.cmake),
# else the python3 first in PATH.
if [[ -n "${DEMCP_PYTHON:-}" ]]; then
  python=$DEMCP_PYTHON
elif [[ -x /usr/bin/python3 ]]; then
  python=/usr/bin/python3
else
  python=python3
fi
