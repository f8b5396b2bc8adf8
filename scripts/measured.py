#!/usr/bin/python3
"""docs/measured.json, the one source of every figure of time or speed in README.md, ARTIFACT.md and
docs/: reading and writing it, and what each entry records besides its value (the command that
produced it, the commit, the machine, the date, the load on the cores while it ran).

Written only by the measuring scripts (scripts/measure_time for a whole command,
scripts/collect_measured.py for the runs' own summary.json files); read by
scripts/check_measured_figures.py, which fails when a document states a figure that is not here.
"""
import datetime
import json
import os
import platform
import subprocess

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DEFAULT_FILE = os.path.join(ROOT, "docs", "measured.json")
UNITS = ("s", "ms/step", "MiB", "steps", "threads", "particle-steps/s", "runs", "x")


def load(path=DEFAULT_FILE):
    if not os.path.exists(path):
        return {"about": ABOUT, "figures": {}}
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    if not isinstance(data.get("figures"), dict):
        raise ValueError(f"{path}: no 'figures' object")
    return data


def save(data, path=DEFAULT_FILE):
    data["about"] = ABOUT
    data["figures"] = dict(sorted(data["figures"].items()))
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1, sort_keys=False)
        f.write("\n")
    os.replace(tmp, path)


ABOUT = ("Every figure of time or speed that README.md, ARTIFACT.md and docs/ state, with how it was "
         "measured. Written by scripts/measure_time and scripts/collect_measured.py, never by hand; "
         "scripts/check_measured_figures.py checks the documents against it.")


def commit(root=ROOT):
    """HEAD's commit, with '-dirty' when tracked files differ from it."""
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("-dirty" if dirty else "")


def machine():
    """Cores, CPU model, memory and OS of this machine (from /proc and /etc/os-release)."""
    model = "unknown"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem_gib = None
    try:
        with open("/proc/meminfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem_gib = round(int(line.split()[1]) / 1024 ** 2, 1)
    except OSError:
        pass
    os_name = platform.system()
    try:
        with open("/etc/os-release", encoding="utf-8") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    os_name = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return {"cores": os.cpu_count(), "cpu": model, "memory_gib": mem_gib, "os": os_name}


def load_average():
    try:
        return round(os.getloadavg()[0], 2)
    except OSError:
        return None


def now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def entry(value, unit, command, *, date=None, machine_info=None, commit_id=None, load=None, note=None):
    if unit not in UNITS:
        raise ValueError(f"unit {unit!r}: expected one of {', '.join(UNITS)}")
    e = {"value": value, "unit": unit, "command": command, "commit": commit_id or commit(),
         "machine": machine_info or machine(), "date": date or now()}
    if load is not None:
        e["load_average"] = load
    if note:
        e["note"] = note
    return e
