"""Tests of slamvp-trace on the golden runs in traces/golden (README there).

Each subcommand's output is compared with traces/golden/expected/ byte for
byte, and the figures it prints are checked against frames.csv and
metrics.json independently of the tool's own arithmetic. CriticalPathLive
runs track_hw_corr through build/slamvp and checks every frame's chain ends
at its t_pose_ns. Run by ctest (traces/CMakeLists.txt) with SLAMVP_TRACE and
SLAMVP_BINARY set.
"""

import csv
import gzip
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
GOLDEN = os.path.join(os.path.dirname(HERE), "golden")
TOOL = os.environ.get("SLAMVP_TRACE", os.path.join(os.path.dirname(HERE), "slamvp_trace.py"))


def run_tool(*args, cwd=GOLDEN):
    return subprocess.run([TOOL, *args], cwd=cwd, capture_output=True, text=True, check=False)


def expected(name):
    with open(os.path.join(GOLDEN, "expected", name), encoding="utf-8") as f:
        return f.read()


def frames(run):
    with open(os.path.join(GOLDEN, run, "frames.csv"), newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def rows_of(text, header_start):
    """The whitespace-split rows of the table whose header starts with header_start."""
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith(header_start))
    out = []
    for line in lines[first + 1:]:
        if not line.strip() or line.startswith("the chain ends"):
            break
        out.append(line)
    return lines[first], out


class Summary(unittest.TestCase):
    def test_output_is_the_expected_one(self):
        r = run_tool("summary", "track_hw_corr")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, expected("summary.txt"))

    def test_busy_times_agree_with_frames_csv(self):
        out = run_tool("summary", "track_hw_corr").stdout
        _, rows = rows_of(out, "track ")
        table = {r.split()[0]: r.split()[1:] for r in rows}
        fr = frames("track_hw_corr")
        readout_us = sum(float(f["t_end_ns"]) - float(f["t_start_ns"]) for f in fr) * 1e-3
        latency_us = sum(float(f["latency_ns"]) for f in fr) * 1e-3
        # The trace prints each endpoint truncated to the nanosecond.
        self.assertAlmostEqual(float(table["camera/frames"][1]), readout_us, delta=2e-3 * len(fr))
        self.assertAlmostEqual(float(table["frames/pipeline"][1]), latency_us,
                               delta=2e-3 * len(fr))
        self.assertEqual(int(table["camera/frames"][0]), len(fr))
        self.assertEqual(int(table["camera/lines"][0]), 480 * len(fr))  # VGA
        metrics = json.load(open(os.path.join(GOLDEN, "track_hw_corr", "metrics.json")))
        self.assertEqual(int(table["vdma/vdma"][0]),
                         metrics["bus"]["masters"]["vdma"]["transactions"])


class Latency(unittest.TestCase):
    def test_output_is_the_expected_one(self):
        r = run_tool("latency", "track_hw_corr")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, expected("latency.txt"))

    def test_stages_are_frames_csv_times_after_the_first_pixel(self):
        out = run_tool("latency", "track_hw_corr").stdout
        header, rows = rows_of(out, "frame ")
        names = header.split()
        for f, row in zip(frames("track_hw_corr"), rows):
            cells = dict(zip(names, row.split()))
            start = float(f["t_start_ns"])
            for key in ("t_end_ns", "t_features_ns", "t_pose_ns"):
                self.assertEqual(cells[key[2:-3] + "_ms"],
                                 f"{(float(f[key]) - start) * 1e-6:.3f}")
            self.assertEqual(cells["done_ms"], f"{float(f['latency_ns']) * 1e-6:.3f}")

    def test_histogram_counts_every_done_frame(self):
        out = run_tool("latency", "track_hw_corr", "--bins", "3").stdout
        _, rows = rows_of(out, "latency ms")
        self.assertEqual(len(rows), 3)
        self.assertEqual(sum(int(r.split()[2]) for r in rows), len(frames("track_hw_corr")))


class CriticalPath(unittest.TestCase):
    def test_output_is_the_expected_one(self):
        for frame in (0, 1):
            r = run_tool("critical-path", "track_hw_corr", "--frame", str(frame))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout, expected(f"critical_path_{frame}.txt"))

    def test_chain_runs_from_the_first_pixel_to_the_pose(self):
        check_chains(self, os.path.join(GOLDEN, "track_hw_corr"))

    def test_frame_not_in_the_run_is_an_error(self):
        r = run_tool("critical-path", "track_hw_corr", "--frame", "7")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stdout, "")
        self.assertEqual(r.stderr, "slamvp-trace: track_hw_corr/frames.csv: no frame 7 "
                                   "(frames 0..1)\n")


def check_chains(test, run):
    """Every done frame's chain: the camera's readout of that frame first, the
    firmware phase holding the pose write last, ending at t_pose_ns; the added
    times sum to the latency."""
    with open(os.path.join(run, "frames.csv"), newline="", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r["t_pose_ns"]]
    test.assertGreater(len(rows), 0)
    for f in rows:
        with test.subTest(frame=f["frame"]):
            r = run_tool("critical-path", run, "--frame", f["frame"], cwd=None)
            test.assertEqual(r.returncode, 0, r.stderr)
            header, chain = rows_of(r.stdout, "track ")
            # Columns are two spaces apart at least; cells hold single spaces.
            cols = header.split()
            cells = [dict(zip(cols, re.split(r"\s{2,}", line.strip()))) for line in chain]
            test.assertEqual(cells[0]["track"], "camera/frames")
            test.assertEqual(cells[0]["slice"], f"frame {f['frame']}")
            # The trace's timestamps are the nanosecond truncated (traces/README.md).
            ns = int(float(f["t_start_ns"]))
            test.assertEqual(cells[0]["start_us"], f"{ns // 1000}.{ns % 1000:03d}")
            test.assertEqual(cells[-1]["track"], "cpu/firmware")
            t_pose_us = f"{float(f['t_pose_ns']) * 1e-3:.3f}"
            test.assertEqual(cells[-1]["end_us"], t_pose_us)
            test.assertIn(f"the chain ends at t_pose_ns {t_pose_us} us", r.stdout)
            total = sum(float(c["adds_us"]) for c in cells)
            test.assertAlmostEqual(total, float(f["latency_ns"]) * 1e-3, delta=1e-3 * len(cells))
            # Each slice ends no earlier than the one before it.
            ends = [float(c["end_us"]) for c in cells]
            test.assertEqual(ends, sorted(ends))


class Compare(unittest.TestCase):
    def test_output_is_the_expected_one(self):
        r = run_tool("compare", "track_hw_corr", "track_sw_corr")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, expected("compare.txt"))

    def test_ratios_and_latency_differences(self):
        out = run_tool("compare", "track_hw_corr", "track_sw_corr").stdout
        _, rows = rows_of(out, "metric ")
        table = {r.split()[0]: r.split()[1:] for r in rows}
        a = json.load(open(os.path.join(GOLDEN, "track_hw_corr", "metrics.json")))
        b = json.load(open(os.path.join(GOLDEN, "track_sw_corr", "metrics.json")))
        for path in (("bus", "masters", "vdma", "bytes"), ("cpu", "instructions"),
                     ("frames", "count")):
            va, vb = a, b
            for k in path:
                va, vb = va[k], vb[k]
            self.assertEqual(table[".".join(path)][2], f"{vb / va:.4f}")
        fa, fb = frames("track_hw_corr"), frames("track_sw_corr")
        _, rows = rows_of(out, "frame ")
        for ra, rb, row in zip(fa, fb, rows):
            diff = (float(rb["latency_ns"]) - float(ra["latency_ns"])) * 1e-6
            self.assertEqual(row.split()[3], f"{diff:+.6f}")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


class Plot(unittest.TestCase):
    def test_run_plots(self):
        with tempfile.TemporaryDirectory() as d:
            r = run_tool("plot", "track_hw_corr", "--out", d)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.replace(d, "OUT"), expected("plot_run.txt"))
            sizes = {n: png_size(os.path.join(d, n)) for n in sorted(os.listdir(d))}
            self.assertEqual(sizes, {"bus_utilization.png": (800, 400),
                                     "ddr_bandwidth.png": (800, 400),
                                     "latency_period.png": (800, 600),
                                     "phases.png": (800, 400)})
            # The same run gives the same bytes.
            again = os.path.join(d, "again")
            run_tool("plot", "track_hw_corr", "--out", again)
            for n in sizes:
                with open(os.path.join(d, n), "rb") as x, open(os.path.join(again, n), "rb") as y:
                    self.assertEqual(x.read(), y.read(), n)


    def test_sweep_plots(self):
        with tempfile.TemporaryDirectory() as d:
            r = run_tool("plot", "sweep", "--out", d)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.replace(d, "OUT"), expected("plot_sweep.txt"))
            self.assertEqual(sorted(os.listdir(d)), ["sweep_frames.fps.png",
                                                     "sweep_frames.latency_ms.p50.png"])
            for n in os.listdir(d):
                self.assertEqual(png_size(os.path.join(d, n)), (700, 400), n)


    def test_counter_bins_hold_the_latest_sample_across_a_gap(self):
        sys.path.insert(0, os.path.dirname(HERE))
        from slamvp_trace import CounterBins
        bins = CounterBins(span=100.0, bins=10)
        # Out of order, as the trace writes counters: busy 0.5 and 0.3 in the
        # first bin, 0.6 then the zero that opens an idle gap in the second,
        # busy again at 75 us. The gap shows the zero, not the second bin's mean.
        for ts, v in ((75.0, 0.8), (15.0, 0.0), (0.0, 0.5), (12.0, 0.6), (5.0, 0.3)):
            bins.add(ts, v)
        self.assertEqual(bins.values(), [0.4, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.8, 0.8])


class BadInput(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.dir)
        src = os.path.join(GOLDEN, "track_hw_corr")
        for n in ("frames.csv", "metrics.json"):
            shutil.copy(os.path.join(src, n), self.dir)
        with gzip.open(os.path.join(src, "trace.json.gz"), "rt") as f:
            self.lines = f.read().splitlines(True)

    def write_trace(self, lines):
        with open(os.path.join(self.dir, "trace.json"), "w") as f:
            f.writelines(lines)

    def test_missing_run_directory(self):
        r = run_tool("summary", os.path.join(self.dir, "nope"))
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, f"slamvp-trace: {self.dir}/nope: no trace.json (or "
                                   "trace.json.gz) in the run directory\n")

    def test_corrupt_event_names_its_line(self):
        lines = list(self.lines)
        lines[40] = lines[40][:20] + "\n"
        self.write_trace(lines)
        r = run_tool("summary", self.dir)
        self.assertEqual(r.returncode, 1)
        self.assertTrue(r.stderr.startswith(f"slamvp-trace: {self.dir}/trace.json:41: "
                                            "not a trace event"), r.stderr)
        self.assertEqual(r.stdout, "", "nothing half-written")

    def test_truncated_trace(self):
        self.write_trace(self.lines[:1000])
        r = run_tool("critical-path", self.dir, "--frame", "0")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, f"slamvp-trace: {self.dir}/trace.json:1000: the trace ends "
                                   "without its closing ']}' (a run that did not finish?)\n")


@unittest.skipUnless(os.environ.get("SLAMVP_BINARY"), "needs SLAMVP_BINARY (run by ctest)")
class CriticalPathLive(unittest.TestCase):
    def test_track_hw_corr_every_frame_ends_at_its_pose(self):
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "run")
            r = subprocess.run([os.environ["SLAMVP_BINARY"], "run",
                                os.path.join(os.path.dirname(GOLDEN), "..", "scenarios",
                                             "track_hw_corr.yaml"),
                                "--out", run, "-q", "--set", "run.frames=4",
                                "--set", "run.trace.categories=[all]",
                                "--set", "run.dump_depth=false"],
                               capture_output=True, text=True, check=False)
            self.assertEqual(r.returncode, 0, r.stderr)
            check_chains(self, run)


if __name__ == "__main__":
    unittest.main()
