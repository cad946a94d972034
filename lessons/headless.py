"""Settings that let pyvista render with no screen (CI, Binder, a server), set before it loads.

On Linux with no X display, VTK would first try X, print "bad X server connection" on stderr and
then fall back to EGL; asking for EGL directly removes that noise (and nbval mismatches). Every
value is a default: anything already set in the environment wins.
"""

import os
import sys


def configure():
    """Set the environment for off-screen rendering (idempotent; returns the settings used)."""
    settings = {"PYVISTA_OFF_SCREEN": "true", "PYVISTA_JUPYTER_BACKEND": "static"}
    if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        settings["VTK_DEFAULT_OPENGL_WINDOW"] = "vtkEGLRenderWindow"
    for key, value in settings.items():
        os.environ.setdefault(key, value)
    return {key: os.environ[key] for key in settings}
