# What the installed tsun offers, read once from `tsun styles --json`: the styles with their
# declared parameters (so the panel is never a hand-copied list), and the paper and brush presets.
import json
import subprocess

_state = {"data": {"styles": [], "papers": [], "brushes": []}, "error": ""}


def load(binary):
    try:
        done = subprocess.run([binary, "styles", "--json"], capture_output=True, text=True, timeout=60)
        if done.returncode != 0:
            raise RuntimeError(done.stderr.strip() or "tsun styles --json failed")
        _state["data"] = json.loads(done.stdout)
        _state["error"] = ""
    except Exception as e:  # no tsun: the panel says so
        _state["data"] = {"styles": [], "papers": [], "brushes": []}
        _state["error"] = "cannot run tsun (%s): %s" % (binary, e)


def error():
    return _state["error"]


def styles():
    return _state["data"]["styles"]


def preset_items(kind):
    items = [(p["name"], p["name"], p["summary"]) for p in _state["data"][kind]]
    return items or [("none", "none", "tsun not found")]


def default_preset(kind, wanted):
    names = [p["name"] for p in _state["data"][kind]]
    return wanted if wanted in names else (names[0] if names else "none")
