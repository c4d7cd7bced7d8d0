"""A multi-node Ray cluster on this machine's loopback, for tests, benchmarks and demos.

``with LocalCluster(nodes=2, cpus_per_node=1) as address: run_batch(..., backend="ray",
address=address)`` starts ``ray start --head --block`` and ``nodes - 1`` more
``ray start --address ... --block`` processes, each in its own process group, and ends
exactly those (never ``ray stop``, which would end every Ray instance of the user).

Loopback only: Ray swaps the literal ``127.0.0.1`` for the machine's outward address
(``resolve_ip_for_localhost``), so the nodes use another loopback address, ``127.0.0.2``
by default (Linux routes all of 127.0.0.0/8 to ``lo``). Ray >= 2.5x starts clusters with
token authentication: without ``RAY_AUTH_TOKEN`` in the environment a random token is
made and exported to the nodes and to this process (so the driver connects).

On a real cluster use Ray's own tools instead (``ray up cluster.yaml``, KubeRay) and
pass the head's address to ``lexsumo batch --backend ray --address HOST:PORT``.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

LOOPBACK = "127.0.0.2"


def _free_port(host: str) -> int:
    with socket.socket() as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def _ray_bin() -> str:
    exe = Path(sys.executable).with_name("ray")
    return str(exe) if exe.exists() else "ray"


class LocalCluster:
    """``nodes`` Ray nodes with ``cpus_per_node`` CPUs each on ``host`` (a loopback address).

    Entering returns the head's ``HOST:PORT``; leaving ends every process it started.
    Raises RuntimeError if a node does not come up within ``timeout`` s.
    """

    def __init__(self, nodes: int = 2, cpus_per_node: int = 1, host: str = LOOPBACK,
                 timeout: float = 90.0) -> None:
        if nodes < 1 or cpus_per_node < 1:
            raise ValueError(f"LocalCluster: expected nodes >= 1 and cpus_per_node >= 1, "
                             f"got {nodes}, {cpus_per_node}")
        if not host.startswith("127."):
            raise ValueError(f"LocalCluster: host must be a loopback address, got {host!r}")
        self.nodes, self.cpus, self.host, self.timeout = nodes, cpus_per_node, host, timeout
        self.procs: list[subprocess.Popen] = []
        self.address = ""
        self._temp = ""

    def env(self) -> dict[str, str]:
        """The environment of every node (and of a driver subprocess)."""
        env = dict(os.environ)
        env.setdefault("RAY_AUTH_TOKEN", secrets.token_hex(32))
        env["RAY_USAGE_STATS_ENABLED"] = "0"
        return env

    def __enter__(self) -> str:
        os.environ.setdefault("RAY_AUTH_TOKEN", secrets.token_hex(32))
        env = self.env()
        port = _free_port(self.host)
        self._temp = tempfile.mkdtemp(prefix="lxray")
        common = ["--block", f"--node-ip-address={self.host}", f"--num-cpus={self.cpus}",
                  "--disable-usage-stats"]
        head = [_ray_bin(), "start", "--head", f"--port={port}", "--include-dashboard=false",
                f"--temp-dir={self._temp}",
                f"--ray-client-server-port={_free_port(self.host)}", *common]
        self.address = f"{self.host}:{port}"
        try:
            self._spawn(head, env)
            self._wait(lambda: self._listening(port))
            for _ in range(self.nodes - 1):
                self._spawn([_ray_bin(), "start", f"--address={self.address}", *common], env)
            self._wait(self._all_nodes_alive)
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self.address

    def _spawn(self, cmd: list[str], env: dict[str, str]) -> None:
        self.procs.append(subprocess.Popen(cmd, env=env, start_new_session=True,
                                           stdout=subprocess.DEVNULL,
                                           stderr=subprocess.DEVNULL))

    def _listening(self, port: int) -> bool:
        with socket.socket() as s:
            return s.connect_ex((self.host, port)) == 0

    def _all_nodes_alive(self) -> bool:
        code = ("import ray,sys; ray.init(address=sys.argv[1], logging_level='ERROR');"
                "print(sum(n['Alive'] for n in ray.nodes()))")
        r = subprocess.run([sys.executable, "-c", code, self.address], env=self.env(),
                           capture_output=True, text=True, timeout=self.timeout)
        return r.returncode == 0 and r.stdout.strip().splitlines()[-1:] == [str(self.nodes)]

    def _wait(self, ready) -> None:  # noqa: ANN001 - a predicate
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            dead = [p for p in self.procs if p.poll() is not None]
            if dead:
                raise RuntimeError(f"ray start exited with {dead[0].returncode} "
                                   f"(cluster {self.address})")
            if ready():
                return
            time.sleep(0.5)
        raise RuntimeError(f"Ray cluster {self.address} not up with {self.nodes} node(s) "
                           f"within {self.timeout:g} s")

    def __exit__(self, *exc: object) -> None:
        for p in reversed(self.procs):  # workers first, the head last
            with contextlib.suppress(ProcessLookupError):
                p.send_signal(signal.SIGTERM)  # `ray start --block` stops its processes
            with contextlib.suppress(subprocess.TimeoutExpired):
                p.wait(timeout=30)
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(p.pid, signal.SIGKILL)  # anything of its group left behind
            p.wait()
        self.procs.clear()
