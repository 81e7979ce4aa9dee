"""Worker processes and Ray, the one way the project starts them.

:func:`init_ray` starts or joins the Ray cluster that ``--ray ADDRESS`` names; a local cluster
(``local``) listens on loopback only.  :func:`worker_process` makes a worker process that ends
when the process that started it dies, even by SIGKILL, so a killed ``generate`` or ``drive``
leaves no orphans behind.
"""

from __future__ import annotations

import ctypes
import ipaddress
import os
import pickle
import signal
import sys
import threading
import time

LOOPBACK = "127.0.0.1"

# Ray replaces a loopback node address with the machine's outward IP (``resolve_ip_for_localhost``)
# unless clusters are switched off, in which case every node address is loopback; its gRPC
# servers (gcs_server, raylet, core workers) and the agents then bind to that address.
_LOCAL_ONLY_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


def init_ray(address: str):
    """Start (``address == "local"``) or join (``auto`` or ``HOST:PORT``) a Ray cluster and return
    the ``ray`` module.  A local cluster binds every listening socket to 127.0.0.1 and runs no
    dashboard.  Joining an already initialised Ray in this process reuses it.

    Raises :class:`nmp_sumo.errors.UserError` when Ray is not installed."""
    from nmp_sumo.errors import UserError

    if address != "local":
        ray = _import_ray(UserError)
        if not ray.is_initialized():
            ray.init(address=address, log_to_driver=False)
        return ray
    old = os.environ.get(_LOCAL_ONLY_ENV)
    os.environ[_LOCAL_ONLY_ENV] = "0"  # read by Ray at import, here and in every process it starts
    try:
        ray = _import_ray(UserError)
        if ray.is_initialized():
            return ray
        from ray._private import ray_constants

        ray_constants.ENABLE_RAY_CLUSTER = False  # when ray was imported before the variable was set
        ray.init(include_dashboard=False, log_to_driver=False, _node_ip_address=LOOPBACK)
    finally:
        if old is None:
            os.environ.pop(_LOCAL_ONLY_ENV, None)
        else:
            os.environ[_LOCAL_ONLY_ENV] = old
    node_ip = ray.util.get_node_ip_address()
    if not ipaddress.ip_address(node_ip).is_loopback:
        ray.shutdown()
        raise RuntimeError(f"ray: the local cluster came up on {node_ip}, not on loopback")
    return ray


def _import_ray(UserError):
    try:
        import ray
    except ImportError:
        raise UserError("--ray: Ray is not installed (pip install 'nmp-sumo[ray]')") from None
    return ray


# --- workers that die with their parent -------------------------------------------------------

def worker_process(ctx, target, args: tuple, extra: tuple = ()):
    """A daemon ``ctx.Process`` that runs ``target(*args, *extra)`` and dies with this process.

    ``target`` and ``args`` travel pickled as bytes and are unpickled only after
    :func:`die_with_parent` has run: importing their modules takes seconds, and a parent killed in
    that time must not leave the child running.  ``extra`` are objects that multiprocessing itself
    must hand over (a ``Pipe`` end)."""
    payload = pickle.dumps((target, tuple(args)))
    return ctx.Process(target=_run_worker, args=(os.getpid(), payload, *extra), daemon=True)


def _run_worker(parent_pid: int, payload: bytes, *extra) -> None:
    die_with_parent(parent_pid)
    target, args = pickle.loads(payload)
    target(*args, *extra)


_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent(parent_pid: int) -> None:
    """In a worker process: end this process when ``parent_pid`` (the process that started it)
    dies.  On Linux the kernel sends SIGKILL at the parent's death (``PR_SET_PDEATHSIG``);
    elsewhere a daemon thread checks the parent every 0.5 [s]."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0:
            if os.getppid() != parent_pid:  # the parent died before the call took effect
                os._exit(1)
            return
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True).start()


def _watch_parent(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(0.5)
    os._exit(1)
