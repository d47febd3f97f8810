#!/usr/bin/env python3
"""Golden outputs: every scenario in scenarios/ run for a few frames, every
file of its run directory compared with what tests/golden/<scenario>/ holds.

  golden.py check  --slamvp BUILD/slamvp SCENARIO   # exit 1 and say what differs
  golden.py update --slamvp BUILD/slamvp [SCENARIO ...]  # regenerate (all: none given)

What is compared: the exit code, whether the run ended as DIR or DIR.failed,
the list of files, and each file's bytes -- except metrics.json's `host`
object (wall time, real-time factor), the one host-dependent part. Small text
files are kept verbatim (a mismatch shows a diff); large or binary ones
(trace.json, depth PNGs, symbol dumps) by SHA-256, large text ones also per
block of lines so a mismatch names the lines where it starts.
"""
import argparse
import difflib
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GOLDEN = os.path.join(ROOT, "tests", "golden")
MAX_FRAMES = 3                # "a few frames": longer frame-bounded scenarios are cut here
VERBATIM_BYTES = 256 * 1024   # text files up to this size are kept whole
BLOCK_LINES = 2000            # large text files: a digest per block of lines


def scenario_frames(path):
    """run.frames as the scenario file writes it (None: not written)."""
    in_run = False
    with open(path) as f:
        for line in f:
            if line.startswith("run:"):
                in_run = True
            elif line[:1] not in (" ", "\n", "#"):
                in_run = False
            elif in_run and line.strip().startswith("frames:"):
                return int(line.split(":", 1)[1].split("#")[0])
    return None


def run_scenario(slamvp, name, workdir):
    """Runs the scenario as the golden files have it; returns (exit code, run directory)."""
    scenario = os.path.join("scenarios", name + ".yaml")
    argv = [slamvp, "run", scenario, "--out", os.path.join(workdir, "run"), "-q"]
    frames = scenario_frames(os.path.join(ROOT, scenario))
    if frames is None or frames > MAX_FRAMES:
        argv += ["--set", "run.frames=%d" % MAX_FRAMES]
    env = dict(os.environ, SYSTEMC_DISABLE_COPYRIGHT_MESSAGE="1")
    proc = subprocess.run(argv, cwd=ROOT, env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
    for candidate in ("run", "run.failed"):
        d = os.path.join(workdir, candidate)
        if os.path.isdir(d):
            return proc.returncode, d
    return proc.returncode, None


def normalized(path, rel):
    with open(path, "rb") as f:
        data = f.read()
    if rel == "metrics.json":
        metrics = json.loads(data)
        metrics.pop("host", None)
        data = (json.dumps(metrics, indent=2) + "\n").encode()
    return data


def is_text(data):
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return b"\0" not in data


def describe(slamvp, name):
    """The run as a dict: status, and per file its kind, digest and content or blocks."""
    with tempfile.TemporaryDirectory(prefix="golden-%s-" % name) as work:
        code, run_dir = run_scenario(slamvp, name, work)
        result = {"exit_code": code,
                  "directory": os.path.basename(run_dir) if run_dir else None,
                  "files": {}}
        if run_dir is None:
            return result
        for base, _, files in os.walk(run_dir):
            for f in files:
                path = os.path.join(base, f)
                rel = os.path.relpath(path, run_dir)
                data = normalized(path, rel)
                entry = {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}
                if is_text(data):
                    if len(data) <= VERBATIM_BYTES:
                        entry["text"] = data.decode()
                    else:
                        lines = data.decode().splitlines(keepends=True)
                        entry["blocks"] = [
                            hashlib.sha256("".join(lines[i:i + BLOCK_LINES]).encode()).hexdigest()
                            for i in range(0, len(lines), BLOCK_LINES)]
                result["files"][rel] = entry
        return result


def golden_dir(name):
    return os.path.join(GOLDEN, name)


def save(name, result):
    d = golden_dir(name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    manifest = {"exit_code": result["exit_code"], "directory": result["directory"], "files": {}}
    for rel, entry in sorted(result["files"].items()):
        record = {"size": entry["size"], "sha256": entry["sha256"]}
        if "text" in entry:
            record["verbatim"] = True
            target = os.path.join(d, "files", rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target, "w", newline="") as f:
                f.write(entry["text"])
        if "blocks" in entry:
            record["blocks"] = entry["blocks"]
        manifest["files"][rel] = record
    with open(os.path.join(d, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
        f.write("\n")


def load(name):
    path = os.path.join(golden_dir(name), "manifest.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def compare(name, result, golden):
    problems = []
    for key in ("exit_code", "directory"):
        if result[key] != golden[key]:
            problems.append("%s: %r, golden %r" % (key, result[key], golden[key]))
    have, want = set(result["files"]), set(golden["files"])
    for rel in sorted(want - have):
        problems.append("%s: missing (the golden run wrote it)" % rel)
    for rel in sorted(have - want):
        problems.append("%s: new (the golden run did not write it)" % rel)
    for rel in sorted(have & want):
        got, exp = result["files"][rel], golden["files"][rel]
        if got["sha256"] == exp["sha256"]:
            continue
        what = "%s: differs (%d bytes, golden %d)" % (rel, got["size"], exp["size"])
        if exp.get("verbatim") and "text" in got:
            with open(os.path.join(golden_dir(name), "files", rel), newline="") as f:
                old = f.read()
            diff = list(difflib.unified_diff(old.splitlines(), got["text"].splitlines(),
                                             "golden/" + rel, "run/" + rel, lineterm="", n=1))
            what += "\n" + "\n".join(diff[:40]) + ("\n..." if len(diff) > 40 else "")
        elif "blocks" in exp and "blocks" in got:
            for i, (a, b) in enumerate(zip(exp["blocks"], got["blocks"])):
                if a != b:
                    what += "; first difference in lines %d-%d" % (
                        i * BLOCK_LINES + 1, (i + 1) * BLOCK_LINES)
                    break
            else:
                what += "; the first %d blocks agree" % min(len(exp["blocks"]), len(got["blocks"]))
        problems.append(what)
    return problems


SKIPPED = 77  # ctest's SKIP_RETURN_CODE


def needs_shared_data(name):
    """The ../shared/data folder the scenario's camera reads, if it reads one."""
    with open(os.path.join(ROOT, "scenarios", name + ".yaml")) as f:
        for line in f:
            if line.strip().startswith("path:") and "shared/data" in line:
                rel = line.split(":", 1)[1].split("#")[0].strip()
                return os.path.normpath(os.path.join(ROOT, "scenarios", rel))
    return None


def all_scenarios():
    return sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "scenarios")) if f.endswith(".yaml"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["check", "update"])
    parser.add_argument("--slamvp", required=True, help="the slamvp binary")
    parser.add_argument("scenarios", nargs="*", help="scenario names (default: all)")
    args = parser.parse_intermixed_args()
    slamvp = os.path.abspath(args.slamvp)
    names = args.scenarios or all_scenarios()
    failed = 0
    for name in names:
        if not os.path.exists(os.path.join(ROOT, "scenarios", name + ".yaml")):
            print("golden: no scenario scenarios/%s.yaml" % name, file=sys.stderr)
            return 2
        data = needs_shared_data(name)
        if data and not os.path.isdir(data):
            if os.environ.get("SLAMVP_REQUIRE_DATA") == "1":
                print("golden: %s: it reads %s, which is absent, and SLAMVP_REQUIRE_DATA=1"
                      % (name, data), file=sys.stderr)
                return 1
            print("golden: %s: skipped, it reads %s, which is absent" % (name, data))
            if len(names) == 1 and args.command == "check":
                return SKIPPED
            continue
        result = describe(slamvp, name)
        if args.command == "update":
            save(name, result)
            print("golden: %s: %d files, exit %d" % (name, len(result["files"]), result["exit_code"]))
            continue
        golden = load(name)
        if golden is None:
            print("golden: %s: no golden files (tests/golden/%s/manifest.json); make them with "
                  "tests/golden/golden.py update --slamvp BUILD/slamvp %s" % (name, name, name))
            failed += 1
            continue
        problems = compare(name, result, golden)
        if problems:
            failed += 1
            print("golden: %s: %d differences from tests/golden/%s" % (name, len(problems), name))
            for p in problems:
                print("  " + p)
        else:
            print("golden: %s: %d files identical" % (name, len(result["files"])))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
