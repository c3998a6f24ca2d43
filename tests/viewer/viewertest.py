"""Helpers for the viewer's end-to-end tests: an Xvfb display of our own, runs of
the skinlab binary, a live viewer to drive (what it prints, the frames it has
drawn), the one reading of the viewer's script output (its stdout lines), and PNG
files read back without third-party modules.

Nothing here waits a fixed time for the viewer: on a loaded machine a frame can take
seconds. A test waits for what it needs (a line, a frame that read the input just
sent, the process's exit), up to WAIT seconds, and says what it was waiting for when
it gives up."""
import bisect
import collections
import os
import queue
import re
import struct
import subprocess
import sys
import threading
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tests/: scratch.py
from scratch import scratch_dir  # noqa: E402

BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/bin")
VIEWER = os.path.join(BIN, "skinlab")
WAIT = 300  # seconds: the longest any one wait lasts (a loaded machine is slow, not stuck)


# The viewer's script output (app/viewer/script_output.hpp, which gives each line's
# format): one line on stdout per event, "skinlab: EVENT ...". The tests read the
# lines through these functions only, so a change of format is made here once.
PREFIX = "skinlab: "
# The events, longest first where one begins another ("cancelled loading" / "loading").
EVENTS = ("selected joint", "selected vertex", "selected nothing", "cancelled loading", "loading", "loaded",
          "opened", "saved", "centres of rotation ready", "computing weights", "weights progress", "weights ready",
          "lesson step", "left the lesson", "closed the popup", "inspector", "cut off", "showed the help",
          "closed the help",
          "closed the Open window", "text field active", "text field inactive", "view", "frame", "first frame after",
          "lab built", "lab build failed", "lab fault", "lab worker", "lab error", "lab graded", "lab grade failed",
          "lab shader ready", "lab shader failed", "lab inspected joint", "lab inspected vertex")
SELECTION_EVENTS = ("selected joint", "selected vertex", "selected nothing")
# The events whose line ends in one PATH (a model or file as given) or model LABEL.
PATH_EVENTS = ("cancelled loading", "loading", "loaded", "opened", "saved", "centres of rotation ready")

Selection = collections.namedtuple("Selection", "kind index name position")  # kind: joint, vertex, nothing
LessonStep = collections.namedtuple("LessonStep", "step count name title")
Weights = collections.namedtuple("Weights", "method path")  # a "computing weights" or "weights ready" line
WeightsProgress = collections.namedtuple("WeightsProgress", "method percent phase path")  # a "weights progress" line
Allocations = collections.namedtuple("Allocations", "frames since_start last_frames_total last_frames")


def event_of(line):
    """The event a script output line reports (one of EVENTS; "frames" for the allocation
    summary), or None for another line."""
    if not line.startswith(PREFIX):
        return None
    rest = line[len(PREFIX):].rstrip("\n")
    for event in EVENTS:
        if rest == event or rest.startswith(event + " ") or rest.startswith(event + ":"):
            return event
    return "frames" if re.match(r"\d+ frames; ", rest) else None


def path_of(line, event):
    """PATH of a `skinlab: EVENT PATH` line, event one of PATH_EVENTS ("saved", "opened", ...)."""
    check(event in PATH_EVENTS, f"{event!r} lines carry no path")
    start = f"{PREFIX}{event} "
    check(line.startswith(start), f"not a {event!r} line: {line!r}")
    return line[len(start):].strip()


def parse_selected(line):
    """`skinlab: selected joint INDEX NAME`, `... vertex INDEX at X Y Z` or `... nothing` as a
    Selection (name for a joint, position for a vertex, else None)."""
    event = event_of(line)
    if event == "selected nothing":
        return Selection("nothing", None, None, None)
    if event == "selected joint":
        words = line.strip().split(" ", 4)  # the name may hold spaces
        check(len(words) == 5, f"selection line {line!r}")
        return Selection("joint", int(words[3]), words[4], None)
    words = line.split()
    check(event == "selected vertex" and len(words) == 8 and words[4] == "at", f"selection line {line!r}")
    return Selection("vertex", int(words[3]), None, tuple(map(float, words[5:8])))


def parse_view(line):
    """The 4x4 view matrix of a `skinlab: view` line (printed column by column), as rows."""
    check(event_of(line) == "view", f"not a view line: {line!r}")
    v = [float(t) for t in line.split()[2:]]
    check(len(v) == 16, f"view line {line!r}")
    return [[v[c * 4 + r] for c in range(4)] for r in range(4)]


FRAME = re.compile(r"skinlab: frame (\d+) at ([0-9.]+)$")


def parse_inspector(line):
    """(x, y, w, h) of a `skinlab: inspector X Y W H` line: the inspector's window as drawn."""
    check(event_of(line) == "inspector", f"not an inspector line: {line!r}")
    v = [float(t) for t in line.split()[2:]]
    check(len(v) == 4, f"inspector line {line!r}")
    return tuple(v)


def cut_off(out):
    """The WHATs of a run's `skinlab: cut off WHAT` lines: texts that did not fit where drawn."""
    return [l.strip()[len(PREFIX + "cut off "):] for l in out.splitlines() if event_of(l) == "cut off"]


def parse_frame(line):
    """(N, T) of a `skinlab: frame N at T` line (T: CLOCK_MONOTONIC seconds, as time.monotonic),
    or None for another line."""
    m = FRAME.match(line.strip())
    return (int(m.group(1)), float(m.group(2))) if m else None


LabError = collections.namedtuple("LabError", "key alpha max above vertices")


def parse_lab_error(line):
    """A `lab error at key K alpha A: max E on N of V vertices` line, as a LabError."""
    m = re.match(r"skinlab: lab error at key (-?\d+) alpha (\S+): max (\S+) on (\d+) of (\d+) vertices$", line.strip())
    if not m:
        raise AssertionError(f"not a lab error line: {line!r}")
    return LabError(int(m[1]), float(m[2]), float(m[3]), int(m[4]), int(m[5]))


def lab_lines(out):
    """A --lab run's stdout lines of the lab's events, by event: {"lab error": [line, ...], ...}."""
    lines = {}
    for line in out.splitlines():
        event = event_of(line)
        if event and event.startswith("lab"):
            lines.setdefault(event, []).append(line)
    return lines


def halves(image):
    """The picture's left and right halves (the split view's) as two images of the same size."""
    w, h, rows = image
    half = w // 2
    return (half, h, [r[:half] for r in rows]), (half, h, [r[half:2 * half] for r in rows])


def off_zero(image):
    """Pixels of the lab's error view (the picture's left half) that are not the heat
    ramp's zero (gpu/palette.cpp: (0.05, 0.08, 0.40), dark blue, however lit). Lit, a
    ramp colour is scaled and a highlight adds grey, neither of which changes green minus
    red against blue: 0.07 of blue at zero, 0.39 at the ramp's first quarter (light blue),
    more towards green; yellow and red have red above blue."""
    w, h, rows = image

    def off(p):
        r, g, b = p[:3]
        return g - r > 0.15 * b + 12 or r > b + 12

    return sum(1 for y in range(h) for x in range(w // 2) if off(rows[y][x]))


def parse_lesson_step(line):
    """A `skinlab: lesson step N of M NAME: TITLE` line as a LessonStep."""
    m = re.match(r"skinlab: lesson step (\d+) of (\d+) ([a-z0-9-]+): (.*)$", line.strip())
    check(m is not None, f"not a lesson step line: {line!r}")
    return LessonStep(int(m.group(1)), int(m.group(2)), m.group(3), m.group(4))


def parse_weights(line):
    """`skinlab: computing weights METHOD PATH` or `skinlab: weights ready METHOD PATH` as Weights."""
    event = event_of(line)
    check(event in ("computing weights", "weights ready"), f"not a weights line: {line!r}")
    method, _, path = line.strip()[len(PREFIX) + len(event) + 1:].partition(" ")
    return Weights(method, path)


def parse_weights_progress(line):
    """`skinlab: weights progress METHOD P% PHASE PATH` as WeightsProgress (percent an int)."""
    m = re.match(r"skinlab: weights progress ([a-z]+) (\d+)% ([a-z]+) (.*)$", line.strip())
    check(m is not None, f"not a weights progress line: {line!r}")
    return WeightsProgress(m.group(1), int(m.group(2)), m.group(3), m.group(4))


def lesson_steps(out):
    """Every lesson step line in a run's stdout, as LessonSteps."""
    return [parse_lesson_step(l) for l in out.splitlines() if event_of(l) == "lesson step"]


def allocations(out):
    """The summary of a --frames run's stdout, `skinlab: N frames; C++ heap allocations: A since
    start, B in the last K frames`, as Allocations (the only such line)."""
    found = [m for m in (re.match(r"skinlab: (\d+) frames; C\+\+ heap allocations: (\d+) since start, (\d+) in "
                                  r"the last (\d+) frames$", l.strip()) for l in out.splitlines()) if m]
    check(len(found) == 1, f"no single allocation summary in {out!r}")
    return Allocations(*map(int, found[0].groups()))


def steady_allocations(out):
    """The heap allocations of the last frames, from the viewer's --frames summary line."""
    return allocations(out).last_frames_total


class Xvfb:
    """An X server on a free display number (Xvfb picks it: -displayfd)."""

    def __enter__(self):
        read_fd, write_fd = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
            pass_fds=[write_fd], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        number = b""
        with os.fdopen(read_fd, "rb") as r:
            while not number.endswith(b"\n"):
                chunk = r.read(1)
                if not chunk:
                    raise AssertionError("Xvfb exited before giving its display number")
                number += chunk
        self.display = ":" + number.decode().strip()
        return self

    def __exit__(self, *exc):
        self.process.terminate()
        self.process.wait(timeout=WAIT)

    def env(self):
        """The environment for a viewer on this display. $XDG_CONFIG_HOME is a scratch
        folder of the test's (empty unless the test writes there), so the recent files
        and user-dirs.dirs (S's pictures folder: there is none, S saves in the working
        directory) are the test's, never the user's."""
        e = dict(os.environ)
        e["DISPLAY"] = self.display
        e.pop("WAYLAND_DISPLAY", None)
        if not hasattr(self, "config"):
            self.config = tmpdir()
        e["XDG_CONFIG_HOME"] = self.config
        return e


def run(args, env, expect=0, cwd=None):
    """Runs the viewer; checks its exit status; returns (stdout, stderr)."""
    try:
        p = subprocess.run([VIEWER, *map(str, args)], capture_output=True, text=True, timeout=WAIT, env=env, cwd=cwd)
    except subprocess.TimeoutExpired as e:
        raise AssertionError(f"skinlab {' '.join(map(str, args))}: still running after {WAIT} s, waiting for it "
                             f"to exit\nstdout: {e.stdout}\nstderr: {e.stderr}") from None
    if p.returncode != expect:
        raise AssertionError(f"skinlab {' '.join(map(str, args))}: exit {p.returncode}, expected {expect}\n"
                             f"stdout: {p.stdout}\nstderr: {p.stderr}")
    return p.stdout, p.stderr


class Viewer:
    """A viewer started with --print-frames on a display, driven by a test. Its other
    stdout lines are echoed and queued for next_line; its frame lines tell when the
    input sent so far has been seen (settle). Use it as a context manager: the viewer
    is killed on the way out if it is still running."""

    def __init__(self, args, env, cwd):
        self.args = list(map(str, args))
        self.stderr_path = os.path.join(cwd, "viewer-stderr.txt")
        with open(self.stderr_path, "w") as stderr:
            self.proc = subprocess.Popen([VIEWER, *self.args, "--print-frames"], cwd=cwd, env=env,
                                         stdout=subprocess.PIPE, stderr=stderr, text=True)
        self.lines = queue.Queue()
        self.printed = []  # (frames drawn before it, line) for every line other than frame lines, in order
        self.frame_times = []  # when each frame drawn so far read its input (CLOCK_MONOTONIC)
        self.frames_changed = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            frame = parse_frame(line)
            if frame:
                with self.frames_changed:
                    self.frame_times.append(frame[1])
                    self.frames_changed.notify_all()
                continue
            print("viewer:", line.rstrip(), flush=True)
            with self.frames_changed:
                self.printed.append((len(self.frame_times), line.strip()))
            self.lines.put(line)
        with self.frames_changed:
            self.frames_changed.notify_all()  # the end of the output: the viewer exited

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()

    def _gone(self, waiting_for):
        return AssertionError(f"skinlab {' '.join(self.args)}: exited with status {self.proc.returncode} while "
                              f"waiting for {waiting_for}\nstderr: {self.stderr_text()}")

    def settle(self, what="the input sent", frames=2, exit_ok=False):
        """Waits until `frames` frames that read their input after this call have been
        drawn: the X events sent (and synced) before it have then been seen. exit_ok:
        the viewer's exit ends the wait too (the input may have quit it)."""
        sent = time.monotonic()
        end = sent + WAIT
        waiting_for = f"{frames} frames drawn after {what}"
        with self.frames_changed:
            while len(self.frame_times) - bisect.bisect_right(self.frame_times, sent) < frames:
                if self.proc.poll() is not None:
                    if exit_ok:
                        return
                    raise self._gone(waiting_for)
                if time.monotonic() > end:
                    raise AssertionError(f"no {waiting_for} within {WAIT} s ({len(self.frame_times)} frames in all)")
                self.frames_changed.wait(timeout=1)

    def let_time_pass(self, seconds):
        """The animation's clock runs on the wall clock: lets `seconds` of it pass, over
        at least two frames drawn after this call."""
        end = time.monotonic() + seconds
        self.settle(f"the start of {seconds} s of playing")
        while time.monotonic() < end:
            self.settle(f"{seconds} s of playing", frames=1)

    def frames_before(self, line):
        """How many frames the viewer had drawn when it printed `line` (as next_line and the
        others return it; the first such line): its stdout is read in order, frame lines too."""
        with self.frames_changed:
            for frames, printed in self.printed:
                if printed == line:
                    return frames
        raise AssertionError(f"the viewer did not print {line!r}")

    def next_line(self, prefix, what=None):
        """The next line (other than frame lines) that starts with prefix."""
        return self._next(lambda line: line.startswith(prefix), what or f"a line starting {prefix!r}")

    def next_event(self, events, what=None):
        """The next line that reports one of `events` (of EVENTS: a name or a tuple of them),
        skipping the others."""
        events = (events,) if isinstance(events, str) else tuple(events)
        return self._next(lambda line: event_of(line) in events, what or f"a {' or '.join(events)!r} line")

    def next_path(self, event, what=None):
        """PATH of the next `skinlab: EVENT PATH` line (event one of PATH_EVENTS)."""
        return path_of(self.next_event(event, what), event)

    def next_selection(self, what=None):
        """The next selection line, as a Selection."""
        return parse_selected(self.next_event(SELECTION_EVENTS, what))

    def next_weights(self, event, what=None):
        """The next "computing weights" or "weights ready" line (`event`), as Weights."""
        return parse_weights(self.next_event(event, what))

    def next_lesson_step(self, what=None):
        """The next lesson step line, as a LessonStep."""
        return parse_lesson_step(self.next_event("lesson step", what))

    def _next(self, match, waiting_for):
        end = time.monotonic() + WAIT
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=1)
            except queue.Empty:
                if self.proc.poll() is not None and self.lines.empty():
                    raise self._gone(waiting_for)
                continue
            if match(line):
                return line.strip()
        raise AssertionError(f"no {waiting_for} within {WAIT} s")

    def lines_until(self, event, what, skip=("view",)):
        """The script output lines up to and including the next one reporting `event`, without
        those reporting an event of `skip` (the view matrices)."""
        lines = []
        while not lines or event_of(lines[-1]) != event:
            line = self.next_line(PREFIX, what)
            if event_of(line) not in skip:
                lines.append(line)
        return lines

    def lines_so_far(self):
        """The lines (other than frame lines) printed so far and not read yet, without waiting:
        after settle(), every line the viewer printed in the frames waited for."""
        found = []
        while True:
            try:
                found.append(self.lines.get_nowait().strip())
            except queue.Empty:
                return found

    def events_within(self, what, frames=3, ignore=("view",)):
        """The events (of EVENTS) printed since the lines were last read, up to `frames` frames
        drawn after this call, in order, without those in `ignore`: after lines_so_far() and
        some input, what that input did, however long the frames took."""
        self.settle(what, frames=frames)
        return [e for e in map(event_of, self.lines_so_far()) if e is not None and e not in ignore]

    def wait(self, what="it to exit"):
        """The viewer's exit status."""
        try:
            return self.proc.wait(timeout=WAIT)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"skinlab {' '.join(self.args)}: still running after {WAIT} s waiting for "
                                 f"{what}") from None

    def stderr_text(self):
        with open(self.stderr_path) as f:
            return f.read()


def read_png(path):
    """(width, height, rows): rows of (r, g, b) tuples, top row first. 8-bit RGB/RGBA only."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path}: not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise AssertionError(f"{path}: depth {depth} colour type {colour} not handled")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        filt, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def differ(p, q, threshold=8):
    return max(abs(p[0] - q[0]), abs(p[1] - q[1]), abs(p[2] - q[2])) > threshold


def count_differing(a, b, threshold=8):
    """Pixels of two same-sized images whose largest channel difference exceeds threshold."""
    assert a[0] == b[0] and a[1] == b[1], "images of different sizes"
    return sum(differ(p, q, threshold) for ra, rb in zip(a[2], b[2]) for p, q in zip(ra, rb))


def differing_pixels(image, x0, y0, x1, y1, colour):
    """Pixels of the box [x0, x1) x [y0, y1) whose largest channel differs from colour by over 24."""
    return sum(1 for row in image[2][y0:y1] for p in row[x0:x1] if max(abs(a - b) for a, b in zip(p, colour)) > 24)


def child_processes(pid):
    """The process's child processes (the viewer's importer, say)."""
    found = []
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/children") as f:
                found += f.read().split()
        except FileNotFoundError:  # a thread that ended since the listing (Mesa's, the loader's)
            pass
    return found


def open_from_file_menu(viewer, display):
    """File → Open…, the first entry the Open window lists, "open": the panel docked at
    (0, 0), its menu bar's "File" and the menu's first item; the Open window at ImGui's
    first place, (60, 60), 520 x 420, "open" at its bottom left."""
    display.click(25, 28)
    viewer.settle("the File menu opening")
    display.click(50, 48)
    viewer.settle("the Open window appearing")
    display.click(130, 125)
    viewer.settle("the entry selected")
    display.click(85, 463)


def tmpdir():
    """A new empty folder in the build tree (see tests/scratch.py)."""
    return scratch_dir(BIN)


def check(condition, message):
    if not condition:
        raise AssertionError(message)
