"""Shared helpers of the Python tests (run by ctest: PYTHONPATH, UAVPLAN_CLI, UAVPLAN_SOURCE_DIR)."""

import os
import subprocess
import unittest

SOURCE_DIR = os.environ.get("UAVPLAN_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("UAVPLAN_CLI", os.path.join(SOURCE_DIR, "build", "app", "uavplan"))


def data(*parts):
    """A path under the repository's data/ folder."""
    return os.path.join(SOURCE_DIR, "data", *parts)


#: A 4 x 4 mission whose full plan (fine level included) takes well under a second.
SMALL_MISSION = os.path.join(SOURCE_DIR, "tests", "install", "consumer", "small-mission.json")


def run_cli(*args):
    """Runs the uavplan CLI: (exit code, stdout bytes, stderr text)."""
    p = subprocess.run([CLI, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    return p.returncode, p.stdout, p.stderr.decode()


def mission_text(path, **uav):
    """The mission file's text with uav fields replaced (JSON edit, for variants of data/)."""
    import json
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    doc.setdefault("uav", {}).update(uav)
    return json.dumps(doc)


class TestCase(unittest.TestCase):
    maxDiff = None
