"""Rendering on the kernel's main thread, whatever thread a widget callback arrives on.

JupyterLab 4.6 with ipykernel 7 delivers widget comm messages, and so every ``observe`` and ipyevents
callback, on a *subshell thread* (Lab's ``commsOverSubshells = perCommTarget``). VTK's OpenGL context belongs
to the thread that created it; rendering from another thread gives black or striped frames and no error.
nbval and nbconvert set widget values on the main thread, so CI never sees the problem.

The rule here: the thread that builds a view (the kernel's main thread in a notebook) and the asyncio loop
running on it are captured once. Work that arrives on that thread runs at once (so a test that assigns
``slider.value`` sees the new frame right after the assignment); work that arrives on any other thread is
handed to the loop with ``call_soon_threadsafe`` and runs on the main thread when the loop next gets control.
Requests that pile up before then are coalesced: one render however many changes came in.
"""

from __future__ import annotations

import asyncio
import contextlib
import threading
import warnings
from typing import Callable, Iterator


def _capture_loop() -> asyncio.AbstractEventLoop:
    """The asyncio loop of the calling thread: the running one (a kernel cell, ``asyncio.run``) or its current one."""
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        pass
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            return asyncio.get_event_loop()
        except RuntimeError:  # a thread without a loop (or Python >= 3.14 with none set)
            return asyncio.new_event_loop()


class MainThread:
    """The thread and event loop that own the GL context; ``call`` runs a function there."""

    def __init__(self, loop: asyncio.AbstractEventLoop | None = None) -> None:
        self.thread = threading.current_thread()
        self.loop = loop if loop is not None else _capture_loop()

    def is_current(self) -> bool:
        return threading.current_thread() is self.thread

    def call_later_on_main(self, fn: Callable[[], None]) -> bool:
        """Queue ``fn`` on the main loop (from any thread); False if the loop is closed."""
        try:
            self.loop.call_soon_threadsafe(fn)
        except RuntimeError:  # loop closed: nothing will ever run it
            return False
        return True

    def call(self, fn: Callable[[], None]) -> None:
        """Run ``fn`` now if this is the main thread, else queue it on the main loop."""
        if self.is_current():
            fn()
        else:
            self.call_later_on_main(fn)


class Renderable:
    """Coalesced, main-thread-only rendering, shared by the 3D :class:`View` and :class:`PlotView`.

    Subclasses implement ``_render_now()`` (called on the main thread only) and ``_closed``.

    * ``invalidate()`` (what pieces call when they change): mark dirty and queue ONE render on the main loop.
    * ``request_render()``: on the main thread render now; elsewhere ``invalidate()``.
    * ``hold()``: a context in which requests on the main thread only mark dirty; one render at the end.
    * ``render_count``: how many frames were actually rendered (tests check coalescing with it).
    """

    def __init__(self, loop: asyncio.AbstractEventLoop | None = None) -> None:
        self._main = MainThread(loop)
        self._lock = threading.Lock()
        self._dirty = True
        self._scheduled = False
        self._hold_depth = 0
        self._closed = False
        self.render_count = 0

    # -- scheduling ---------------------------------------------------------------------------------------
    def invalidate(self) -> None:
        """Something changed: render once, soon, on the main thread (several calls before then: one render)."""
        with self._lock:
            self._dirty = True
            if self._scheduled or self._closed:
                return
            self._scheduled = True
        if not self._main.call_later_on_main(self._deferred_render):
            with self._lock:
                self._scheduled = False

    def _deferred_render(self) -> None:
        with self._lock:
            self._scheduled = False
        if self._dirty and not self._hold_depth and not self._closed:
            self._render_now()

    def request_render(self) -> None:
        """Render the current state: now on the main thread, else queued (coalesced) to the main thread."""
        if self._closed:
            return
        if not self._main.is_current():
            self.invalidate()
        elif self._hold_depth:
            self._dirty = True
        else:
            self._render_now()

    update = request_render  # ``view.update()`` reads well in a notebook

    @contextlib.contextmanager
    def hold(self) -> Iterator[None]:
        """Batch changes: inside, requests on the main thread only mark the view dirty; one render at the end."""
        self._hold_depth += 1
        try:
            yield
        finally:
            self._hold_depth -= 1
            if not self._hold_depth and self._dirty and self._main.is_current() and not self._closed:
                self._render_now()

    def call_on_main(self, fn: Callable[[], None]) -> None:
        """Run ``fn`` on the main thread: now if this is it, else when the main loop next runs."""
        self._main.call(fn)

    @property
    def on_main_thread(self) -> bool:
        """Whether the caller runs on the thread that owns this view's GL context."""
        return self._main.is_current()

    def _render_now(self) -> None:  # pragma: no cover - abstract
        raise NotImplementedError
