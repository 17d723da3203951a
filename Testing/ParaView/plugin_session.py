"""What the pvbatch tests share: the plugin loaded into the test's namespace,
and the densecorr Python package, whose classes the client-side objects
then are (GetLastError, GetStage); a test without it is skipped (77)."""
import os
import sys

from paraview.simple import LoadPlugin


def require_package():
    try:
        import densecorr  # noqa: F401
    except ImportError:
        print("skipped: the densecorr Python package is not on PYTHONPATH")
        sys.exit(77)


def load_plugin(namespace):
    LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=namespace)
    require_package()
