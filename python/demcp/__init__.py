# SPDX-License-Identifier: MIT
"""demcp: bonded-particle DEM for the deformation and failure of metals, as a Python module.

The same library as the `demcp` command line: a config loaded here and run here gives the same bits
as `demcp run` of that config. See docs/python.md.
"""


class ConfigError(ValueError):
    """Bad input: a config key or value, a file, a --set override or a run folder that demcp refuses.

    The message is the command line's; the attributes say where the input was written as far as it
    is known: key (the config key or None), file (the file, "--set KEY=VALUE" or None), line and
    column (1-based, or None where the source has no position).
    """

    def __init__(self, message, key=None, file=None, line=None, column=None):
        super().__init__(message)
        self.key = key
        self.file = file
        self.line = line
        self.column = column


class NumericalError(RuntimeError):
    """A run blew up or produced a non-finite state (the command line's exit code 3)."""


from ._core import (  # noqa: E402  (the exceptions above are what _core raises)
    Config,
    Simulation,
    bench,
    default_config,
    elastic,
    fit,
    load_config,
    version,
)

__version__ = version()
__all__ = ["Config", "ConfigError", "NumericalError", "Simulation", "bench", "default_config", "elastic", "fit",
           "load_config", "__version__"]
