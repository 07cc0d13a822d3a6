"""Progress and messages of the VTK algorithms a command runs.

A `Monitor` watches algorithms: their ProgressEvent drives one progress bar
per stage (tqdm, when it is installed and the stream is a terminal) or
plain lines such as ``factorizing: 40%`` (when the stream is a file or a
pipe, or tqdm is missing), flushed as they are written so that ``| tee``
shows them live. Errors that a watched algorithm or its executive reports
are collected instead of printed, and `Monitor.check` raises them as one
`StageError` whose message is the algorithm's own (without VTK's file and
line prefix); warnings are printed as one line each.
"""

import contextlib
import os
import sys
import time
import weakref

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

try:
    import tqdm as _tqdm
except ImportError:  # python3-tqdm is optional: plain lines instead
    _tqdm = None

MODES = ("auto", "bar", "lines", "off")

# Seconds between two progress lines of one stage.
LINE_INTERVAL = 0.5


class StageError(RuntimeError):
    """A VTK algorithm failed; the message is what it reported."""


def vtk_message(text):
    """The message of a VTK error or warning text, without the "ERROR: In
    file, line n" line and the "vtkClass (0x...): " prefix."""
    lines = [line for line in text.splitlines() if line.strip()]
    if lines and lines[0].startswith(("ERROR: In ", "Warning: In ", "WARNING: In ")):
        lines = lines[1:]
    if not lines:
        return text.strip()
    first = lines[0]
    marker = "): "
    if first.startswith("vtk") and marker in first:
        first = first.split(marker, 1)[1]
    return first.strip()


class _Bar:
    """One stage's progress: a tqdm bar, or lines at every 10%."""

    def __init__(self, label, mode, stream):
        self.label = label
        self.mode = mode
        self.stream = stream
        self.start = time.perf_counter()
        self.last = self.start
        self.shown = -1
        self.bar = None
        if mode == "bar":
            self.bar = _tqdm.tqdm(total=100, desc=label, file=stream, leave=True,
                                  bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}")

    def update(self, fraction):
        percent = int(round(100.0 * min(1.0, max(0.0, fraction))))
        if self.bar is not None:
            if percent > self.bar.n:
                self.bar.update(percent - self.bar.n)
            return
        # Lines at 10% steps, at most one per LINE_INTERVAL seconds: a quick
        # stage shows only its closing line.
        step = percent // 10 * 10
        now = time.perf_counter()
        if step > self.shown and percent < 100 and now - self.last >= LINE_INTERVAL:
            self.shown, self.last = step, now
            self.stream.write(f"{self.label}: {step}%\n")
            self.stream.flush()

    def close(self, failed):
        seconds = time.perf_counter() - self.start
        if self.bar is not None:
            if not failed:
                self.update(1.0)
            self.bar.close()
        else:
            state = "failed" if failed else "100%"
            self.stream.write(f"{self.label}: {state} ({seconds:.1f} s)\n")
        self.stream.flush()


class Monitor:
    """Watches algorithms for progress, errors and warnings.

    mode: "auto" (a bar on a terminal with tqdm, else lines), "bar",
    "lines" or "off" (errors are still collected).
    """

    def __init__(self, mode="auto", stream=None):
        self.stream = stream if stream is not None else sys.stderr
        if mode == "auto":
            terminal = hasattr(self.stream, "isatty") and self.stream.isatty()
            mode = "bar" if terminal else "lines"
        if mode == "bar" and _tqdm is None:
            mode = "lines"
        self.mode = mode
        self.errors = []
        self.executive_errors = []
        self._watched = weakref.WeakKeyDictionary()  # algorithm: its progress label
        self._bars = {}

    def watch(self, algorithm, label=None):
        """Observe algorithm (and its executive) for errors and warnings,
        and show its progress as `label` when given. Watching it again adds
        nothing, except a label if it had none. Returns the algorithm."""
        if algorithm not in self._watched:
            self._watched[algorithm] = None
            self._observe_messages(algorithm)
        if label is not None and self._watched[algorithm] is None and self.mode != "off":
            self._watched[algorithm] = label
            self._observe_progress(algorithm, label)
        return algorithm

    def _observe_messages(self, algorithm):
        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self.errors.append(vtk_message(text))

        @calldata_type(VTK_STRING)
        def on_executive_error(caller, event, text):
            self.executive_errors.append(vtk_message(text))

        @calldata_type(VTK_STRING)
        def on_warning(caller, event, text):
            self.stream.write(f"warning: {vtk_message(text)}\n")
            self.stream.flush()

        algorithm.AddObserver("ErrorEvent", on_error)
        algorithm.AddObserver("WarningEvent", on_warning)
        algorithm.GetExecutive().AddObserver("ErrorEvent", on_executive_error)

    def _observe_progress(self, algorithm, label):
        key = id(algorithm)

        def on_start(caller, event):
            self._bars[key] = _Bar(label, self.mode, self.stream)

        def on_progress(caller, event):
            bar = self._bars.get(key)
            if bar is not None:
                bar.update(caller.GetProgress())

        def on_end(caller, event):
            bar = self._bars.pop(key, None)
            if bar is not None:
                bar.close(failed=bool(self.errors or self.executive_errors))

        algorithm.AddObserver("StartEvent", on_start)
        algorithm.AddObserver("ProgressEvent", on_progress)
        algorithm.AddObserver("EndEvent", on_end)

    @contextlib.contextmanager
    def stage(self, label):
        """A stage without VTK progress events (rendering a frame): shown
        at its start and its end."""
        bar = _Bar(label, self.mode, self.stream) if self.mode != "off" else None
        if bar is not None:
            bar.update(0.0)
        failed = True
        try:
            yield
            failed = False
        finally:
            if bar is not None:
                bar.close(failed)

    def check(self, what):
        """Raise StageError if a watched algorithm reported an error; the
        message starts with `what` (e.g. "reading x.exr")."""
        if self.errors or self.executive_errors:
            message = (self.errors or self.executive_errors)[0]
            self.errors, self.executive_errors = [], []
            raise StageError(f"{what}: {message}")

    def update(self, algorithm, what, label=None):
        """Watch, update, and check."""
        self.watch(algorithm, label)
        algorithm.Update()
        self.check(what)
        return algorithm.GetOutputDataObject(0)

    def read(self, reader, path):
        """Update a reader of `path`: "reading PATH" in errors, the file's
        name in the progress."""
        return self.update(reader, f"reading {path}", f"reading {os.path.basename(path)}")

    def write(self, writer, what, label=None):
        """Watch, Write() and check."""
        self.watch(writer, label)
        ok = writer.Write()
        self.check(what)
        if not ok:
            raise StageError(f"{what}: the writer failed")
