#!/usr/bin/env python3
"""slamvp-trace: read a run directory's trace.json, frames.csv and metrics.json.

  slamvp-trace summary RUN                  per-track busy time, slice counts, counters
  slamvp-trace latency RUN                  per-frame stage times and a latency histogram
  slamvp-trace critical-path RUN --frame N  the slices that set frame N's done time
  slamvp-trace compare RUN_A RUN_B          every metric side by side, per-frame latency
  slamvp-trace plot RUN|SWEEP [--out DIR]   PNG plots (matplotlib)

The trace is read one event at a time (slamvp writes one event per line, see
traces/README.md), so memory grows with the tracks and the frame asked about,
not with the file. `trace.json.gz` is read the same way.
"""

import argparse
import csv
import gzip
import json
import math
import os
import sys


BINS = 2000  # time bins of a plotted counter (the figure is 800 pixels wide)


class CounterBins:
    """A counter track over [0, span) us in `bins` bins, filled one sample at a
    time in any order: each bin shows the mean of its samples; a bin without
    one shows what the counter holds there, the latest sample before it."""

    def __init__(self, span, bins):
        self.span, self.bins = span, bins
        self.sums, self.counts = [0.0] * bins, [0] * bins
        self.latest = [(-1.0, 0.0)] * bins

    def add(self, ts, v):
        b = min(self.bins - 1, max(0, int(ts / self.span * self.bins))) if self.span > 0 else 0
        self.sums[b] += v
        self.counts[b] += 1
        if ts >= self.latest[b][0]:
            self.latest[b] = (ts, v)

    def values(self):
        out, held = [], 0.0
        for total, n, (_, last) in zip(self.sums, self.counts, self.latest):
            out.append(total / n if n else held)
            held = last if n else held
        return out


class TraceError(Exception):
    """Bad input: the message names the file (and line)."""


# ---------------------------------------------------------------- reading


def trace_path(run):
    for name in ("trace.json", "trace.json.gz"):
        path = os.path.join(run, name)
        if os.path.exists(path):
            return path
    raise TraceError(f"{run}: no trace.json (or trace.json.gz) in the run directory")


def events(path):
    """Yields (line number, event) for every event of a slamvp trace, streaming."""
    opener = gzip.open if path.endswith(".gz") else open
    try:
        with opener(path, "rt", encoding="utf-8") as f:
            header = f.readline()
            if not header.startswith('{"displayTimeUnit"'):
                raise TraceError(f"{path}:1: not a slamvp trace (no displayTimeUnit header)")
            number = 1
            closed = False
            for line in f:
                number += 1
                text = line.strip()
                if text in ('"traceEvents":[', ""):
                    continue
                if text in ("]}", "]"):
                    closed = True
                    continue
                if text.endswith(","):
                    text = text[:-1]
                try:
                    event = json.loads(text)
                except json.JSONDecodeError as e:
                    raise TraceError(f"{path}:{number}: not a trace event ({e.msg})") from None
                if not isinstance(event, dict) or "ph" not in event:
                    raise TraceError(f"{path}:{number}: not a trace event (no \"ph\")")
                yield number, event
            if not closed:
                raise TraceError(f"{path}:{number}: the trace ends without its closing ']}}' "
                                 "(a run that did not finish?)")
    except OSError as e:
        raise TraceError(f"{path}: {e.strerror}") from None
    except EOFError:
        raise TraceError(f"{path}: truncated gzip stream") from None


class Tracks:
    """Track names from the metadata events, as they stream past."""

    def __init__(self):
        self.process = {}
        self.thread = {}

    def see(self, e):
        if e["ph"] != "M":
            return False
        name = e.get("args", {}).get("name")
        if name is None:
            return True
        if e["name"] == "process_name":
            self.process[e["pid"]] = name
        elif e["name"] == "thread_name":
            self.thread[(e["pid"], e["tid"])] = name
        return True

    def name(self, e):
        process = self.process.get(e["pid"], f"pid {e['pid']}")
        if "tid" not in e:
            return process
        return process + "/" + self.thread.get((e["pid"], e["tid"]), f"tid {e['tid']}")


def read_frames(run):
    path = os.path.join(run, "frames.csv")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise TraceError(f"{path}: {e.strerror}") from None
    for i, row in enumerate(rows, start=2):
        for key in ("frame", "t_start_ns"):
            if key not in row or row[key] in (None, ""):
                raise TraceError(f"{path}:{i}: no {key}")
    return rows


def read_metrics(run):
    path = os.path.join(run, "metrics.json")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise TraceError(f"{path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise TraceError(f"{path}:{e.lineno}: not JSON ({e.msg})") from None


def number(text):
    """A frames.csv cell as float, None when empty."""
    return None if text in (None, "") else float(text)


def us(ts):
    """Microseconds as printed in the trace: three decimals."""
    return f"{ts:.3f}"


def table(rows, header, align=None):
    """Aligned columns: text left, the rest right."""
    cells = [header] + rows
    widths = [max(len(str(r[i])) for r in cells) for i in range(len(header))]
    align = align or ["<"] + [">"] * (len(header) - 1)
    lines = []
    for r in cells:
        parts = [f"{str(c):{a}{w}}" for c, a, w in zip(r, align, widths)]
        lines.append("  ".join(parts).rstrip())
    return "\n".join(lines)


# ---------------------------------------------------------------- summary


def summary(run, out):
    path = trace_path(run)
    tracks = Tracks()
    slices = {}  # track -> [count, busy, first start, last end]
    instants = {}  # track -> count
    counters = {}  # (process, counter, series) -> [samples, max, weighted sum, span, last t, last v]
    end = 0.0
    for _, e in events(path):
        if tracks.see(e):
            continue
        ph = e["ph"]
        if ph == "X":
            t = tracks.name(e)
            s = slices.setdefault(t, [0, 0.0, e["ts"], e["ts"]])
            s[0] += 1
            s[1] += e["dur"]
            s[2] = min(s[2], e["ts"])
            s[3] = max(s[3], e["ts"] + e["dur"])
            end = max(end, e["ts"] + e["dur"])
        elif ph == "i":
            t = tracks.name(e)
            instants[t] = instants.get(t, 0) + 1
            end = max(end, e["ts"])
        elif ph == "C":
            process = tracks.process.get(e["pid"], f"pid {e['pid']}")
            for series, value in e.get("args", {}).items():
                key = (process, e["name"], series)
                c = counters.get(key)
                if c is None:
                    counters[key] = [1, value, 0.0, 0.0, e["ts"], value]
                    continue
                # A counter holds its value until the next sample: time-weighted.
                dt = e["ts"] - c[4]
                c[2] += c[5] * dt
                c[3] += dt
                c[0] += 1
                c[1] = max(c[1], value)
                c[4], c[5] = e["ts"], value
            end = max(end, e["ts"])
    out.write(f"trace {path}: {us(end)} us of simulated time\n\n")
    rows = []
    for t in sorted(slices):
        count, busy, first, last = slices[t]
        share = 100.0 * busy / end if end > 0 else 0.0
        rows.append([t, count, us(busy), f"{share:.2f}", us(first), us(last)])
    out.write(table(rows, ["track", "slices", "busy_us", "busy_%", "first_us", "last_end_us"]))
    out.write("\n")
    if instants:
        out.write("\n")
        out.write(table([[t, instants[t]] for t in sorted(instants)], ["track", "instants"]))
        out.write("\n")
    if counters:
        out.write("\n")
        rows = []
        for key in sorted(counters):
            samples, peak, weighted, span, _, last = counters[key]
            mean = weighted / span if span > 0 else last
            rows.append([f"{key[0]}/{key[1]}", key[2], samples, f"{mean:.6g}", f"{peak:.6g}"])
        out.write(table(rows, ["counter", "series", "samples", "mean", "max"],
                        ["<", "<", ">", ">", ">"]))
        out.write("\n")


# ---------------------------------------------------------------- latency


def ip_frame_ends(run, frames):
    """For each IP track, each frame's end (us): the IPs' "frame N" slices."""
    wanted = {int(r["frame"]) for r in frames}
    tracks = Tracks()
    ends = {}
    for _, e in events(trace_path(run)):
        if tracks.see(e):
            continue
        if e["ph"] != "X" or e.get("cat") != "ip" or not e["name"].startswith("frame "):
            continue
        frame = e.get("args", {}).get("frame")
        if frame is None:
            frame = int(e["name"][6:])
        if frame in wanted:
            ends.setdefault(tracks.process.get(e["pid"], "ip"), {})[frame] = e["ts"] + e["dur"]
    return ends


def histogram(values, bins, out, unit):
    lo, hi = min(values), max(values)
    width = (hi - lo) / bins if hi > lo else 1.0
    counts = [0] * bins
    for v in values:
        counts[min(bins - 1, int((v - lo) / width))] += 1
    top = max(counts)
    # Enough decimals that neighbouring edges differ.
    digits = max(3, 1 - math.floor(math.log10(width)))
    rows = []
    for i, c in enumerate(counts):
        a, b = lo + i * width, lo + (i + 1) * width
        bar = "#" * (0 if top == 0 else round(40 * c / top))
        close = ")" if i + 1 < bins else "]"
        rows.append([f"[{a:.{digits}f}, {b:.{digits}f}{close}", c, bar])
    out.write(table(rows, [f"latency {unit}", "frames", ""], ["<", ">", "<"]))
    out.write("\n")


def latency(run, out, bins):
    frames = read_frames(run)
    if not frames:
        raise TraceError(f"{os.path.join(run, 'frames.csv')}: no frames")
    stages = [k for k in frames[0] if k.startswith("t_") and k not in ("t_start_ns", "t_done_ns")]
    ips = ip_frame_ends(run, frames)
    header = ["frame"] + [k[2:-3] + "_ms" for k in stages] + [n + "_ms" for n in sorted(ips)]
    header += ["done_ms"]
    rows, lat = [], []
    for r in frames:
        start = float(r["t_start_ns"])
        row = [r["frame"]]
        for k in stages:
            t = number(r[k])
            row.append("-" if t is None else f"{(t - start) * 1e-6:.3f}")
        for n in sorted(ips):
            t = ips[n].get(int(r["frame"]))
            row.append("-" if t is None else f"{(t * 1e3 - start) * 1e-6:.3f}")
        done = number(r.get("t_done_ns"))
        row.append("-" if done is None else f"{(done - start) * 1e-6:.3f}")
        if done is not None:
            lat.append((done - start) * 1e-6)
        rows.append(row)
    out.write("each stage in ms after the frame's first pixel (t_start_ns)\n")
    out.write(table(rows, header, [">"] * len(header)))
    out.write("\n\n")
    if lat:
        mean = sum(lat) / len(lat)
        out.write(f"latency: {len(lat)} frames, mean {mean:.3f} ms, min {min(lat):.3f} ms, "
                  f"max {max(lat):.3f} ms\n")
        histogram(lat, bins, out, "ms")
    else:
        out.write("latency: no frame was done\n")


# ---------------------------------------------------------------- critical path


class Slice:
    __slots__ = ("track", "process", "cat", "name", "start", "end", "args")

    def __init__(self, track, process, e):
        self.track, self.process = track, process
        self.cat, self.name = e.get("cat", ""), e["name"]
        self.start, self.end = e["ts"], e["ts"] + e["dur"]
        self.args = e.get("args", {})


def frame_done(path, row):
    """(first pixel, done, done key) of a frames.csv row, in trace microseconds."""
    done_key = "t_pose_ns" if number(row.get("t_pose_ns")) is not None else "t_done_ns"
    done_ns = number(row.get(done_key))
    if done_ns is None:
        raise TraceError(f"{path}: frame {row['frame']} was never done")
    return float(row["t_start_ns"]) * 1e-3, done_ns * 1e-3, done_key


def is_stage(s):
    return s.cat in ("fw", "ip", "mem") or (s.cat == "camera" and s.name.startswith("frame "))


def walk(frame, start, done, stages):
    """The chain of stage slices that set the frame's done time, first to last.
    `stages` are the stage slices that overlap [start, done]."""
    named = f"frame {frame}"
    # The source: the frame's readout (the camera's, or a stored frame's stream).
    source = next((s for s in stages if s.cat == "camera" and s.name == named), None)
    fw = sorted((s for s in stages if s.cat == "fw"), key=lambda s: s.start)
    others = [s for s in stages if s.cat != "fw"]
    # The end: the firmware phase the pose (or done) write happened in — a slice
    # still open when the run stopped counts as open until then — cut there;
    # without firmware, the stage that ended last by the done time.
    cur = next((s for s in fw if s.start <= done and (s.end + 5e-4 >= done or
                                                       s.args.get("unclosed"))), None)
    if cur is None:
        cur = latest_done(others, done, None)
    chain = []
    while cur is not None:
        chain.append(cur)
        if cur is source:
            break
        if cur.cat == "fw" and "wait" not in cur.name:
            # A phase starts when the one before it ends, or when a stage it
            # needs is done, whichever came last.
            nxt = latest_done(fw + others, cur.start, cur)
        elif cur.name == named and cur.cat != "fw" and source is not None:
            nxt = source  # an IP's, the VDMA's frame: fed by the readout
        else:
            # A wait, or a transfer, ends when what it waits for is done: the
            # stage that ended last by its end (an interrupt woke the CPU, the
            # stream's last beat arrived).
            nxt = latest_done(others, cur.end, cur)
        if nxt is None or nxt in chain or nxt.end < start:
            break
        cur = nxt
    chain.reverse()
    return chain


def critical_path(run, frame, out):
    path = os.path.join(run, "frames.csv")
    frames = read_frames(run)
    row = next((r for r in frames if int(r["frame"]) == frame), None)
    if row is None:
        raise TraceError(f"{path}: no frame {frame} (frames {frames[0]['frame']}.."
                         f"{frames[-1]['frame']})" if frames else f"{path}: no frames")
    start, done, done_key = frame_done(path, row)
    start_ns, done_ns = float(row["t_start_ns"]), float(row[done_key])
    # Keep the slices that overlap the frame's life: bounded memory.
    tracks = Tracks()
    stages, bus = [], []
    for _, e in events(trace_path(run)):
        if tracks.see(e) or e["ph"] != "X":
            continue
        if e["ts"] > done or e["ts"] + e["dur"] < start:
            continue
        s = Slice(tracks.name(e), tracks.process.get(e["pid"], ""), e)
        if s.cat == "bus":
            bus.append(s)
        elif is_stage(s):
            stages.append(s)
    chain = walk(frame, start, done, stages)
    out.write(f"frame {frame}: first pixel {start_ns:.3f} ns, done {done_ns:.3f} ns ({done_key}),"
              f" latency {(done_ns - start_ns) * 1e-6:.6f} ms\n")
    rows = []
    prev_end = None
    for s in chain:
        end = done if s is chain[-1] else s.end
        mine = [b for b in bus if b.process == s.process and b.start < end and b.end > s.start]
        wait = sum(b.args.get("wait_ns", 0.0) for b in mine)
        last = max(mine, key=lambda b: b.end, default=None)
        # What this slice added to the chain: from the previous one's end (the
        # first pixel for the first) to its own. The column sums to the latency.
        adds = end - (start if prev_end is None else prev_end)
        cut = s is chain[-1] and end != s.end
        rows.append([s.track, s.name + (f" (to {done_key})" if cut else ""),
                     us(s.start), us(end), us(end - s.start), us(adds), len(mine),
                     f"{wait:.3f}", "-" if last is None else f"{last.name} {us(last.end)}"])
        prev_end = end
    out.write(table(rows, ["track", "slice", "start_us", "end_us", "dur_us", "adds_us",
                           "bus_txns", "bus_wait_ns", "last_bus_txn"],
                    ["<", "<", ">", ">", ">", ">", ">", ">", "<"]))
    out.write("\n")
    if chain:
        out.write(f"the chain ends at {done_key} {us(done)} us, in {chain[-1].track} "
                  f"'{chain[-1].name}'\n")


def latest_done(stages, t, exclude):
    """The stage that ended last by t; of those ending together, the one that
    started first: it was the one waiting (a DMA transfer for its stream)."""
    cands = [s for s in stages if s.end <= t + 5e-4 and s is not exclude]
    if not cands:
        return None
    last = max(s.end for s in cands)
    return min((s for s in cands if s.end >= last - 5e-4), key=lambda s: s.start)


# ---------------------------------------------------------------- compare


def flatten(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from flatten(v, f"{prefix}[{i}]")
    else:
        yield prefix, node


def show(v):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def compare(run_a, run_b, out):
    a = dict(flatten(read_metrics(run_a)))
    b = dict(flatten(read_metrics(run_b)))
    keys = list(a) + [k for k in b if k not in a]
    rows = []
    for k in keys:
        va, vb = a.get(k), b.get(k)
        ratio = "-"
        numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (va, vb))
        if numeric and va != 0:
            ratio = f"{vb / va:.4f}"
        elif numeric and va == vb:
            ratio = "1.0000"
        rows.append([k, show(va), show(vb), ratio])
    out.write(f"A = {run_a}\nB = {run_b}\n")
    out.write(table(rows, ["metric", "A", "B", "B/A"]))
    out.write("\n\n")
    fa = {r["frame"]: r for r in read_frames(run_a)}
    fb = {r["frame"]: r for r in read_frames(run_b)}
    rows = []
    for f in sorted(set(fa) | set(fb), key=int):
        la = number(fa[f]["latency_ns"]) if f in fa else None
        lb = number(fb[f]["latency_ns"]) if f in fb else None
        diff = "-" if la is None or lb is None else f"{(lb - la) * 1e-6:+.6f}"
        rows.append([f, "-" if la is None else f"{la * 1e-6:.6f}",
                     "-" if lb is None else f"{lb * 1e-6:.6f}", diff])
    out.write(table(rows, ["frame", "latency_A_ms", "latency_B_ms", "B-A_ms"], [">"] * 4))
    out.write("\n")


# ---------------------------------------------------------------- plot


def pyplot():
    try:
        import matplotlib
    except ImportError:
        raise TraceError("plot needs matplotlib: apt-get install python3-matplotlib "
                         "(scripts/setup.sh installs it)") from None
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "slamvp"
    import matplotlib.pyplot as plt
    return plt


def save(plt, fig, path, out):
    # No date or software version in the file: the same run gives the same bytes.
    fig.savefig(path, dpi=100, metadata={"Software": None})
    plt.close(fig)
    out.write(f"wrote {path}\n")


def plot_run(run, dest, out):
    plt = pyplot()
    frames = read_frames(run)
    done = [r for r in frames if number(r.get("latency_ns")) is not None]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.plot([int(r["frame"]) for r in done], [float(r["latency_ns"]) * 1e-6 for r in done],
             marker=".")
    ax1.set_ylabel("latency (ms)")
    starts = [(int(r["frame"]), float(r["t_start_ns"])) for r in frames]
    ax2.plot([f for f, _ in starts[1:]],
             [(b - a) * 1e-6 for (_, a), (_, b) in zip(starts, starts[1:])], marker=".")
    ax2.set_ylabel("period (ms)")
    ax2.set_xlabel("frame")
    ax2.xaxis.get_major_locator().set_params(integer=True)
    fig.suptitle(f"{os.path.basename(os.path.normpath(run))}: per-frame latency and period")
    save(plt, fig, os.path.join(dest, "latency_period.png"), out)

    tracks = Tracks()
    # Counters are binned as they stream past (BINS over the run's simulated
    # time, each bin the mean of its samples; a bin without one shows what the
    # counter holds: the latest sample before it), so memory does not grow
    # with the trace.
    span = float(read_metrics(run).get("sim_time_s") or 0.0) * 1e6
    util, ddr = {}, {}
    stages = []

    def add(series_map, name, ts, v):
        series_map.setdefault(name, CounterBins(span, BINS)).add(ts, v)

    for _, e in events(trace_path(run)):
        if tracks.see(e):
            continue
        if e["ph"] == "C" and e["name"].endswith("utilization") and e.get("cat") == "bus":
            for v in e["args"].values():
                add(util, e["name"].replace(" utilization", ""), e["ts"], v)
        elif e["ph"] == "C" and e.get("cat") == "mem" and e["name"] == "ddr bandwidth":
            for series, v in e["args"].items():
                add(ddr, series, e["ts"], v)
        elif e["ph"] == "X":
            s = Slice(tracks.name(e), tracks.process.get(e["pid"], ""), e)
            if is_stage(s):
                stages.append(s)
    # Each frame's critical path: what each stage added to its latency.
    phases = {}
    for r in done:
        start, end, _ = frame_done(os.path.join(run, "frames.csv"), r)
        mine = [s for s in stages if s.start <= end and s.end >= start]
        prev = start
        stack = phases.setdefault(int(r["frame"]), {})
        for s in walk(int(r["frame"]), start, end, mine):
            label = f"{s.track} {'frame' if s.name.startswith('frame ') else s.name}"
            stop = min(s.end, end)
            stack[label] = stack.get(label, 0.0) + max(0.0, stop - prev)
            prev = stop
    for name, data, ylabel, file in (("bus utilisation per port", util, "utilisation", "bus_utilization.png"),
                                     ("DDR bandwidth", ddr, "MB/s", "ddr_bandwidth.png")):
        fig, ax = plt.subplots(figsize=(8, 4))
        for series in sorted(data):
            values = data[series].values()
            times = [i * span / BINS * 1e-3 for i in range(BINS)]
            ax.step(times, values, where="post", label=series)
        if data:
            ax.legend(fontsize="small")
        else:
            ax.text(0.5, 0.5, "not in the trace (run.trace.categories)", ha="center",
                    transform=ax.transAxes)
        ax.set_xlabel("simulated time (ms)")
        ax.set_ylabel(ylabel)
        ax.set_title(name)
        save(plt, fig, os.path.join(dest, file), out)
    fig, ax = plt.subplots(figsize=(8, 4))
    names = sorted({n for p in phases.values() for n in p})
    ax.xaxis.get_major_locator().set_params(integer=True)
    order = sorted(phases)
    bottom = [0.0] * len(order)
    for n in names:
        h = [phases[f].get(n, 0.0) * 1e-3 for f in order]
        ax.bar(order, h, bottom=bottom, label=n)
        bottom = [a + b for a, b in zip(bottom, h)]
    if names:
        ax.legend(fontsize="small")
    ax.set_xlabel("frame")
    ax.set_ylabel("latency (ms)")
    ax.set_title("the frame's phase stack: what each stage of its critical path added")
    save(plt, fig, os.path.join(dest, "phases.png"), out)


def plot_sweep(sweep, dest, metrics, out):
    plt = pyplot()
    path = os.path.join(sweep, "sweep.csv")
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    meta = os.path.join(sweep, "sweep.json")
    with open(meta, encoding="utf-8") as f:
        keys = json.load(f)["keys"]
    if not metrics:
        metrics = [c for c in rows[0] if c not in keys and c not in ("point", "status", "error")]
    ok = [r for r in rows if r["status"] == "ok"]
    x_key = keys[0]
    groups = {}
    for r in ok:
        label = ", ".join(f"{k}={r[k]}" for k in keys[1:])
        groups.setdefault(label, []).append(r)
    x_numeric = all(as_float(r[x_key]) is not None for r in ok)

    def group_order(label):
        # Numbers in numeric order (5 before 10), the rest as text.
        values = [as_float(v.split("=", 1)[-1]) for v in label.split(", ")] if label else []
        return ([(0, v, "") if v is not None else (1, 0.0, t)
                 for v, t in zip(values, label.split(", "))])

    for m in metrics:
        fig, ax = plt.subplots(figsize=(7, 4))
        for label in sorted(groups, key=group_order):
            pts = [(r[x_key], float(r[m])) for r in groups[label] if r.get(m) not in (None, "")]
            if x_numeric:
                pts = sorted((float(x), y) for x, y in pts)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=label or None)
        if len(groups) > 1 or any(groups):
            ax.legend(fontsize="small")
        ax.set_xlabel(x_key)
        ax.set_ylabel(m)
        ax.set_title(f"{m} against {x_key}")
        safe = "".join(c if c.isalnum() or c in "._-" else "_" for c in m)
        save(plt, fig, os.path.join(dest, f"sweep_{safe}.png"), out)


def as_float(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def plot(target, dest, metrics, out):
    dest = dest or target
    os.makedirs(dest, exist_ok=True)
    if os.path.exists(os.path.join(target, "sweep.csv")):
        plot_sweep(target, dest, metrics, out)
    else:
        plot_run(target, dest, out)


# ---------------------------------------------------------------- main


def main(argv=None):
    p = argparse.ArgumentParser(prog="slamvp-trace", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("summary", help="per-track busy time, slice counts, counters' mean/max")
    s.add_argument("run")
    s = sub.add_parser("latency", help="per-frame breakdown and a latency histogram")
    s.add_argument("run")
    s.add_argument("--bins", type=int, default=10)
    s = sub.add_parser("critical-path", help="the slices that set a frame's done time")
    s.add_argument("run")
    s.add_argument("--frame", type=int, required=True)
    s = sub.add_parser("compare", help="two runs' metrics side by side")
    s.add_argument("run_a")
    s.add_argument("run_b")
    s = sub.add_parser("plot", help="PNG plots of a run or a sweep")
    s.add_argument("target")
    s.add_argument("--out", help="where the PNGs go (default: the run or sweep directory)")
    s.add_argument("--metric", action="append", default=[],
                   help="a sweep.csv column to plot (default: every metric column)")
    a = p.parse_args(argv)
    out = sys.stdout
    try:
        if a.command == "summary":
            summary(a.run, out)
        elif a.command == "latency":
            if a.bins < 1:
                raise TraceError(f"--bins {a.bins}: must be at least 1")
            latency(a.run, out, a.bins)
        elif a.command == "critical-path":
            critical_path(a.run, a.frame, out)
        elif a.command == "compare":
            compare(a.run_a, a.run_b, out)
        elif a.command == "plot":
            plot(a.target, a.out, a.metric, out)
    except TraceError as e:
        sys.stderr.write(f"slamvp-trace: {e}\n")
        return 1
    except BrokenPipeError:
        return 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
