"""Running the grader's notebook: an :class:`nbclient.NotebookClient` that keeps no output.

The grader's cells send their results with the reply to their execute request (a user
expression, on the shell channel); of the outputs the client keeps only the exercise ids that
other cells print as ``Exercise NN.k: correct`` or as the checks say it in another language
(``练习 NN.k：正确``; a claim the grader compares with its own verdict) and each cell's error,
so a notebook printing gigabytes costs the grader no memory.
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..exercises._language import catalogue, languages
from .grade_cells import RESULT_EXPRESSION, GradingRun
from .grade_folder import Workspace, notebook_environment
from .grade_sandbox import Sandbox, hand_over, sandbox_uid, sandboxed
from .grade_types import Job

#: The checks' line of a correct answer, whose start is what a notebook claims it got.
CORRECT_LINE = "Exercise {id}: correct - {verified}"


def claim_pattern() -> re.Pattern:
    """A line "Exercise NN.k: correct" in an output, in every language the checks speak
    (``练习 NN.k：正确``): the start of :data:`CORRECT_LINE` and of each of its translations,
    with any spaces, and an ASCII or a full-width colon. Group 1 is the exercise id."""
    forms = []
    for lang in languages():
        line = CORRECT_LINE if lang == "en" else catalogue(lang).get(CORRECT_LINE, CORRECT_LINE)
        head = line.split("{verified}")[0].rstrip(" -")
        before, _, after = head.partition("{id}")
        words = [re.escape(w) for w in (before.strip(), after.strip(" :："))]
        forms.append(rf"{words[0]}\s*(?P<id{len(forms)}>\d+\.\d+)\s*[:：]\s*{words[1]}\b")
    return re.compile("|".join(dict.fromkeys(forms)))


def claims_in(text: str) -> dict[str, str]:
    """The exercise ids that ``text`` claims correct (see :func:`claim_pattern`), each with the
    claim as printed (``练习 03.1：正确``)."""
    return {
        next(i for i in match.groups() if i): " ".join(match[0].split())
        for match in CLAIM.finditer(text)
    }


CLAIM = claim_pattern()
CLAIM_TAIL = 80  # characters of a stream kept to find a claim split across two messages
START_TIMEOUT = 60  # seconds a notebook's process may take to start, within its timeout
#: The grader's memory for outputs is bounded: the notebook's process cuts large outputs (see
#: :mod:`~slamcourse.course.grade_inside`), and, should a notebook undo that, the grader queues
#: at most IOPUB_QUEUE messages (beyond, the process drops output) and drops a message over
#: MAX_MESSAGE bytes (with the connection for outputs: each later cell then waits nbclient's
#: ``iopub_timeout``). No grade depends on outputs, only on results of the shell channel.
IOPUB_QUEUE = 32
MAX_MESSAGE = 64 * 2**20


@dataclass
class Outcome:
    """What a run left: each grader cell's results (by cell index), the hints asked for per
    exercise (as the last grader cell that answered counted them), the exercises other cells
    claimed correct, each cell's first error, the cell running last, and why the run stopped
    early (``"timeout"``, ``"died"``, ``"failed: ..."``; ``None`` if it ran to the end)."""

    results: dict[int, list[dict]] = field(default_factory=dict)
    hints: dict[str, int] = field(default_factory=dict)
    claims: dict[str, str] = field(default_factory=dict)
    errors: dict[int, str] = field(default_factory=dict)
    running: int | None = None
    stop: str | None = None
    #: Where the time went (for ``benchmarks/bench_grade.py``): seconds from the start of the
    #: run to its first cell (the kernel's start), and each cell's seconds by its index.
    start_seconds: float = 0.0
    cell_seconds: dict[int, float] = field(default_factory=dict)


def _kernel_manager(space: Workspace, sandbox: Sandbox | None):
    """A kernel manager that talks to the notebook's process over Unix sockets in
    ``space.channel`` (Jupyter's ``ipc`` transport) and, with ``sandbox``, starts it there.

    Unix sockets need no network, which the sandbox has not, and no TCP port. jupyter_client
    picks a kernel's TCP ports by binding and releasing them, so processes that start kernels at
    the same moment (the grader's jobs, a JupyterLab or a test run beside it) can be handed the
    same port; the kernel then never answers its client and the notebook would be graded
    "Kernel didn't respond". The socket files live in the workspace, one per kernel.
    """
    from jupyter_client.manager import AsyncKernelManager

    class ChannelKernelManager(AsyncKernelManager):
        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.transport = "ipc"
            self.ip = str(space.channel / "kernel")
            self.connection_file = str(space.channel / "connection.json")

        def write_connection_file(self, **kwargs):
            super().write_connection_file(**kwargs)
            if sandbox is not None and os.geteuid() == 0:  # the sandbox's uid must read it
                uid = sandbox_uid()
                os.chown(self.connection_file, uid, uid)

        def format_kernel_cmd(self, extra_arguments=None):
            command = super().format_kernel_cmd(extra_arguments)
            return command if sandbox is None else sandboxed(command, sandbox, space)

    return ChannelKernelManager


def _client_class():
    """The :class:`nbclient.NotebookClient` subclass that fills an :class:`Outcome`."""
    import zmq.asyncio
    from jupyter_client.asynchronous import AsyncKernelClient
    from nbclient import NotebookClient

    class BoundedClient(AsyncKernelClient):
        """A kernel client whose sockets queue at most :data:`IOPUB_QUEUE` messages of at most
        :data:`MAX_MESSAGE` bytes."""

        def _context_default(self):
            self._created_context = True
            context = zmq.asyncio.Context()
            context.setsockopt(zmq.RCVHWM, IOPUB_QUEUE)
            context.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE)
            return context

    class GradingClient(NotebookClient):
        """Runs the cells, asks each grader cell for its results, and of the outputs keeps
        only the claims and errors."""

        def __init__(self, nb, grader_cells: frozenset[int], outcome: Outcome, **kwargs):
            super().__init__(nb, **kwargs)
            self.grader_cells = grader_cells
            self.outcome = outcome
            self._tails: dict[int, str] = {}
            self.began = self._cell_began = time.monotonic()
            self.on_cell_execute, self.on_cell_executed = self._executing, self._executed

        def create_kernel_manager(self):
            km = super().create_kernel_manager()
            km.client_factory = BoundedClient
            return km

        def _executing(self, cell, cell_index):
            now = time.monotonic()
            if not self.outcome.cell_seconds and self.outcome.running is None:
                self.outcome.start_seconds = now - self.began
            self.outcome.running, self._cell_began = cell_index, now
            execute = self.kc.execute
            if cell_index in self.grader_cells and not hasattr(execute, "grading"):

                def with_result(code, **kwargs):
                    if self.outcome.running in self.grader_cells:
                        kwargs["user_expressions"] = {"result": RESULT_EXPRESSION}
                    return execute(code, **kwargs)

                with_result.grading = True
                self.kc.execute = with_result

        def _executed(self, cell, cell_index, execute_reply):
            self.outcome.cell_seconds[cell_index] = time.monotonic() - self._cell_began
            found = execute_reply["content"].get("user_expressions", {}).get("result", {})
            if cell_index in self.grader_cells and found.get("status") == "ok":
                sent = json.loads(ast.literal_eval(found["data"]["text/plain"]))
                self.outcome.results[cell_index] = sent["grades"]
                self.outcome.hints = sent["hints"]

        def output(self, outs, msg, display_id, cell_index):
            content, kind = msg["content"], msg["msg_type"]
            if kind == "error":
                self.outcome.errors.setdefault(
                    cell_index,
                    f"{content.get('ename')}: {' '.join(str(content.get('evalue')).split())[:300]}",
                )
            elif cell_index not in self.grader_cells:
                if kind == "stream":
                    joined = self._tails.pop(cell_index, "") + content.get("text", "")
                    self._tails[cell_index] = joined[-CLAIM_TAIL:]
                    self.outcome.claims.update(claims_in(joined))
                for t in ("text/plain", "text/markdown", "text/html"):
                    text = content.get("data", {}).get(t)
                    self.outcome.claims.update(claims_in(text) if isinstance(text, str) else {})
            return None

    return GradingClient


def run_notebook(
    run: GradingRun, job: Job, space: Workspace, sandbox: Sandbox | None = None, exam: bool = False
) -> Outcome:
    """Run the grader's notebook in a fresh Jupyter kernel in ``space.work``, within
    ``job.timeout`` seconds, in ``sandbox`` if given, in exam mode if ``exam``."""
    from nbclient.exceptions import CellTimeoutError, DeadKernelError

    deadline = time.monotonic() + job.timeout
    outcome = Outcome()
    options = {}
    if sandbox is not None:
        hand_over(space)
    # Unix sockets where the sandbox's are proved: Linux. (Windows has none for ZeroMQ; macOS
    # limits a socket's path to 104 bytes and puts temporary folders deep: TCP there.)
    if sandbox is not None or sys.platform == "linux":
        options["kernel_manager_class"] = _kernel_manager(space, sandbox)
    client = _client_class()(
        run.notebook,
        run.grader_cells,
        outcome,
        kernel_name="python3",
        allow_errors=True,
        record_timing=False,
        store_widget_state=False,
        startup_timeout=int(min(START_TIMEOUT, job.timeout)) + 1,
        timeout_func=lambda cell: max(0.01, deadline - time.monotonic()),
        resources={"metadata": {"path": str(space.work)}},
        **options,
    )
    tmp = Path("/tmp") if sandbox is not None else None  # the sandbox's own /tmp
    try:
        client.execute(
            env=notebook_environment(space, tmp, exam),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    except CellTimeoutError:
        outcome.stop = "timeout"
    except DeadKernelError:
        outcome.stop = "died"
    except Exception as exc:  # a kernel that cannot start is graded as an error
        outcome.stop = f"failed: {type(exc).__name__}: {' '.join(str(exc).split())[:300]}"
    else:
        if time.monotonic() > deadline:
            outcome.stop = "timeout"
    return outcome
