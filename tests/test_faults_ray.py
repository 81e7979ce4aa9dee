"""A local Ray cluster that the project starts listens on loopback only: every listening TCP
socket of its processes (gcs_server, raylet, the agents, the workers, the driver) is bound to
127.0.0.1 / ::1, not to every interface."""

from __future__ import annotations

import ipaddress
import os
import time

import pytest

ray = pytest.importorskip("ray")
psutil = pytest.importorskip("psutil")

from nmp_sumo.parallel import init_ray  # noqa: E402

# command-line marks of the processes a local cluster runs
RAY_MARKS = ("gcs_server", "raylet", "ray::", "dashboard", "runtime_env", "default_worker", "log_monitor",
             "monitor.py")


def _is_loopback(ip: str) -> bool:
    a = ipaddress.ip_address(ip.split("%")[0])
    if isinstance(a, ipaddress.IPv6Address) and a.ipv4_mapped is not None:
        a = a.ipv4_mapped
    return a.is_loopback


def _ray_processes(session_dir: str) -> list:
    """The test process, its descendants, and every process whose command line names a Ray
    component of this session."""
    me = psutil.Process()
    procs = {p.pid: p for p in [me] + me.children(recursive=True)}
    for p in psutil.process_iter(["cmdline"]):
        cmd = " ".join(p.info["cmdline"] or [])
        if any(m in cmd for m in RAY_MARKS) and (session_dir in cmd or p.pid in procs or "ray::" in cmd):
            procs.setdefault(p.pid, p)
    return list(procs.values())


def _listeners(procs) -> list[tuple[int, str, str, int]]:
    out = []
    for p in procs:
        try:
            name = " ".join(p.cmdline())[:100]
            for c in p.net_connections("tcp"):
                if c.status == psutil.CONN_LISTEN:
                    out.append((p.pid, name, c.laddr.ip, c.laddr.port))
        except (psutil.NoSuchProcess, psutil.ZombieProcess):
            continue
    return out


def test_is_loopback_tells_the_addresses_apart():
    """Guards the check below: the wildcard and the outward addresses are not loopback."""
    assert _is_loopback("127.0.0.1") and _is_loopback("::1") and _is_loopback("::ffff:127.0.0.1")
    assert not _is_loopback("0.0.0.0") and not _is_loopback("::") and not _is_loopback("192.0.2.2")


def test_a_local_ray_cluster_listens_on_loopback_only():
    if ray.is_initialized():
        ray.shutdown()
    r = init_ray("local")
    try:
        @r.remote(num_cpus=1)
        def pid() -> int:
            return os.getpid()

        workers = set(r.get([pid.remote() for _ in range(2)]))  # start workers: they listen too
        assert workers and os.getpid() not in workers
        time.sleep(1.0)  # the agents bind their ports shortly after init returns
        session = r._private.worker.global_worker.node.get_session_dir_path()
        procs = _ray_processes(session)
        names = " ".join(" ".join(p.cmdline()) for p in procs if p.is_running())
        for component in ("gcs_server", "raylet", "dashboard_agent" if "dashboard_agent" in names else "ray::"):
            assert component in names, f"no {component} process found"
        found = _listeners(procs)
        assert len(found) >= 4, found  # gcs_server, raylet, the agents, workers: the check saw them
        assert {p for p, *_ in found} >= workers, "a worker's gRPC port was not seen"
        bad = [f"{pid} {ip}:{port} {name}" for pid, name, ip, port in found if not _is_loopback(ip)]
        assert not bad, "listening beyond loopback:\n" + "\n".join(bad)
        assert r.util.get_node_ip_address() == "127.0.0.1"
    finally:
        r.shutdown()
